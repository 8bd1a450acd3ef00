#include "swarmplan/render/LayoutPicture.hpp"

#include <algorithm>
#include <limits>

#include "FieldPalette.hpp"
#include "swarmplan/render/Canvas.hpp"
#include "swarmplan/render/NumberText.hpp"
#include "swarmplan/scenario/LayoutClusters.hpp"

namespace swarmplan {

namespace {

using namespace palette;
// Cubes by the size of their pile: singles (as cubes in a run picture), small piles, big piles.
const Colour kSingle = kCubeLeft;
const Colour kSmallPile{0.85, 0.45, 0.05, 1};
const Colour kBigPile{0.75, 0.10, 0.15, 1};
constexpr int kBigPileSize = 16;  // piles of this many cubes or more are "big"

constexpr int kLegendColumns = 6;
constexpr int kLegendFirstLine = 1;

Colour pileColour(std::size_t size) {
  if (size <= 1) return kSingle;
  return static_cast<int>(size) >= kBigPileSize ? kBigPile : kSmallPile;
}

}  // namespace

LayoutPicture::LayoutPicture(LayoutPictureOptions options) : options_(options) {}

std::vector<std::string> LayoutPicture::captionLines(const LayoutScene& s) const {
  std::vector<std::string> lines;
  lines.push_back(s.layout.source + ": " + std::to_string(s.layout.cubes.size()) + " cubes, " +
                  std::to_string(s.layout.rocks.size()) + " rocks, " +
                  std::to_string(s.clusters.size()) + " piles (single linkage at " +
                  fixedText(s.linkDistance, 2) + " m)");
  std::string sizes;
  const std::map<int, int> counts = clusterSizeCounts(s.clusters);
  for (auto it = counts.rbegin(); it != counts.rend(); ++it)
    sizes += (sizes.empty() ? "piles by size: " : ", ") + std::to_string(it->second) + " x " +
             std::to_string(it->first);
  if (!sizes.empty()) lines.push_back(sizes);
  return lines;
}

Box2 LayoutPicture::worldBox(const LayoutScene& s) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec2 lo(inf, inf), hi(-inf, -inf);
  auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  if (s.field) {
    grow(s.field->bounds().min);
    grow(s.field->bounds().max);
  } else {
    const double half = 0.5 * options_.zoneSide;
    grow(Vec2(-half, -half));
    grow(Vec2(half, half));
    for (const LayoutObject& c : s.layout.cubes) grow(c.position);
    for (const LayoutObject& r : s.layout.rocks)
      for (const Vec2& p : rockFootprint(r, s.params)) grow(p);
  }
  const double margin = std::max(0.25, 0.02 * std::max(hi.x() - lo.x(), hi.y() - lo.y()));
  return {lo - Vec2(margin, margin), hi + Vec2(margin, margin)};
}

void LayoutPicture::save(const LayoutScene& s, const std::string& path) const {
  const std::vector<std::string> lines = captionLines(s);
  const std::vector<std::pair<std::string, Colour>> legend = {
      {"single cube", kSingle},
      {"pile of 2-" + std::to_string(kBigPileSize - 1), kSmallPile},
      {"pile of " + std::to_string(kBigPileSize) + "+", kBigPile},
      {"rock", kRock},
      {"collection zone", kZone}};
  const int legendRows = (static_cast<int>(legend.size()) + kLegendColumns - 1) / kLegendColumns;
  const int extraLines = std::max(0, static_cast<int>(lines.size()) - kLegendFirstLine);
  const int legendPx = 20 + 18 * (kLegendFirstLine + extraLines + legendRows);
  Canvas canvas(path, worldBox(s), options_.widthPx, legendPx);
  canvas.fillBackground(kBackground);

  const Ring zone = s.field && s.field->hasZone() ? s.field->zone().ring()
                                                  : squareRing(Vec2::Zero(), options_.zoneSide);
  if (s.field) canvas.fillPolygon(s.field->region(), kGround);
  for (const LayoutObject& r : s.layout.rocks) {
    const Ring footprint = rockFootprint(r, s.params);
    canvas.fillRing(footprint, kRock);
    canvas.strokeRing(footprint, kWall, 1.0);
  }
  canvas.fillRing(zone, kZone);
  canvas.strokeRing(zone, kZoneEdge, 1.5);
  if (s.field) canvas.strokeRing(s.field->outer(), kWall, 3.0);

  const double cubePx = std::max(options_.cubeRadiusPx, canvas.metresToPx(0.5 * options_.cubeSide));
  std::vector<Colour> colours(s.layout.cubes.size(), kSingle);
  for (const std::vector<int>& pile : s.clusters)
    for (int i : pile)
      if (i >= 0 && static_cast<std::size_t>(i) < colours.size())
        colours[static_cast<std::size_t>(i)] = pileColour(pile.size());
  for (std::size_t i = 0; i < s.layout.cubes.size(); ++i)
    canvas.dot(s.layout.cubes[i].position, cubePx, colours[i]);

  for (std::size_t i = 0; i < lines.size(); ++i) canvas.caption(static_cast<int>(i), lines[i]);
  int slot = kLegendColumns * extraLines;
  for (const auto& [label, colour] : legend) canvas.legendItem(slot++, colour, label);
  canvas.save();
}

}  // namespace swarmplan
