#include "swarmplan/render/CoveragePicture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/render/NumberText.hpp"

namespace swarmplan {

namespace {

const Colour kBackground{1.0, 1.0, 1.0, 1};
const Colour kGround{0.93, 0.91, 0.86, 1};  // unseen free ground
const Colour kWall{0.25, 0.25, 0.25, 1};
const Colour kRock{0.45, 0.42, 0.40, 1};
const Colour kZone{0.70, 0.85, 0.95, 0.55};  // translucent: the heat map shows through
const Colour kZoneEdge{0.05, 0.15, 0.35, 1};
const Colour kVisited{1.0, 0.35, 0.70, 0.95};
const Colour kVisitedEdge{0.35, 0.0, 0.15, 0.9};
const Colour kObstacle{0.85, 0.10, 0.05, 1};
const Colour kText{0.1, 0.1, 0.1, 1};

constexpr int kLegendColumns = 6;
constexpr int kLegendFirstLine = 1;
// The colour bar, as fractions of the field box's width, right of the field.
constexpr double kBarGap = 0.04;
constexpr double kBarWidth = 0.035;
constexpr double kBarRoom = 0.16;
constexpr int kBarSteps = 128;

/// The field drawn: the scene's own, else the grid's.
const Field* sceneField(const CoverageScene& s) {
  if (s.field) return &*s.field;
  return s.grid != nullptr ? &s.grid->field() : nullptr;
}

/// The box of everything but the colour bar.
Box2 contentBox(const CoverageScene& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec2 lo(inf, inf), hi(-inf, -inf);
  auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  if (const Field* f = sceneField(s)) {
    grow(f->bounds().min);
    grow(f->bounds().max);
  }
  if (s.grid != nullptr) {
    grow(s.grid->origin());
    grow(s.grid->origin() + s.grid->resolution() * Vec2(s.grid->cols(), s.grid->rows()));
  }
  const Vec2 half(0.5 * s.mapResolution, 0.5 * s.mapResolution);
  for (const Vec2& p : s.visited) {
    grow(p - half);
    grow(p + half);
  }
  for (const Vec2& p : s.obstacles) {
    grow(p - half);
    grow(p + half);
  }
  if (!(lo.x() <= hi.x() && lo.y() <= hi.y()))
    throw InputError("coverage picture: nothing to draw (no field, no coverage grid, empty map)");
  // A map of one cell still gets a readable box.
  const Vec2 centre = 0.5 * (lo + hi);
  const Vec2 size = (hi - lo).cwiseMax(Vec2(1.0, 1.0));
  return {centre - 0.5 * size, centre + 0.5 * size};
}

/// Colour-bar ticks: 1, 2, 5, 10, 20, 50, ... up to `maxCount`, and `maxCount` itself.
std::vector<std::uint32_t> barTicks(std::uint32_t maxCount) {
  std::vector<std::uint32_t> ticks;
  for (double decade = 1.0; decade <= maxCount; decade *= 10.0)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * decade;
      if (v <= maxCount) ticks.push_back(static_cast<std::uint32_t>(v));
    }
  // Drop a tick that would crowd the top label.
  if (!ticks.empty() && ticks.back() != maxCount &&
      std::log(static_cast<double>(maxCount) / ticks.back()) < 0.25 * std::log(2.0) + 1e-12)
    ticks.pop_back();
  if (ticks.empty() || ticks.back() != maxCount) ticks.push_back(maxCount);
  return ticks;
}

double barPosition(std::uint32_t count, std::uint32_t maxCount) {
  if (maxCount <= 1) return 1.0;
  return std::log(static_cast<double>(count)) / std::log(static_cast<double>(maxCount));
}

}  // namespace

CoverageScene CoverageScene::ofRun(const RunResult& run) {
  CoverageScene s;
  if (run.coverageGrid) s.grid = &*run.coverageGrid;
  s.field = run.field;
  if (run.map) {
    run.map->visited(s.visited);
    run.map->obstacles(s.obstacles);
    s.mapResolution = run.map->resolution();
  }
  s.label = run.scenario + " | strategy " + run.strategy + " | " + run.distribution +
            " cubes | seed " + std::to_string(run.seed) + " | " + std::to_string(run.rovers) +
            " rovers | " + fixedText(run.simSeconds / 60.0, 1) + " min";
  return s;
}

CoverageScene CoverageScene::ofMap(const SharedMap& map, std::optional<Field> field) {
  CoverageScene s;
  s.field = std::move(field);
  map.visited(s.visited);
  map.obstacles(s.obstacles);
  s.mapResolution = map.resolution();
  return s;
}

CoveragePicture::CoveragePicture(CoveragePictureOptions options) : options_(options) {}

Colour CoveragePicture::countColour(std::uint32_t count, std::uint32_t maxCount) {
  if (count == 0) return {0, 0, 0, 0};
  return heatColour(barPosition(count, std::max(count, maxCount)));
}

std::vector<std::string> CoveragePicture::captionLines(const CoverageScene& s) const {
  std::vector<std::string> lines;
  if (s.grid != nullptr)
    lines.push_back("camera coverage " + fixedText(100.0 * s.grid->fraction(), 1) +
                    "% of the free area (" + std::to_string(s.grid->seenFreeCells()) + " of " +
                    std::to_string(s.grid->freeCells()) + " cells of " +
                    fixedText(s.grid->resolution(), 2) +
                    " m; the most seen cell: " + std::to_string(s.grid->maxCount()) + " frames)");
  lines.push_back("shared map: " + std::to_string(s.visited.size()) + " visited, " +
                  std::to_string(s.obstacles.size()) + " obstacle cells of " +
                  fixedText(s.mapResolution, 2) + " m");
  if (!s.label.empty()) lines.push_back(s.label);
  return lines;
}

Box2 CoveragePicture::worldBox(const CoverageScene& s) const {
  const Box2 content = contentBox(s);
  const double w = content.size().x(), h = content.size().y();
  const double margin = std::max(0.25, 0.02 * std::max(w, h));
  Box2 box{content.min - Vec2(margin, margin), content.max + Vec2(margin, margin)};
  if (s.grid != nullptr) box.max.x() += kBarRoom * w;
  return box;
}

void CoveragePicture::save(const CoverageScene& s, const std::string& path) const {
  const std::vector<std::string> lines = captionLines(s);
  std::vector<std::pair<std::string, Colour>> legend;
  if (s.grid != nullptr) {
    legend.emplace_back("not seen", kGround);
    legend.emplace_back("seen once", heatColour(0.0));
    legend.emplace_back("seen most", heatColour(1.0));
  }
  legend.emplace_back("visited point", kVisited);
  legend.emplace_back("obstacle cell", kObstacle);
  if (const Field* f = sceneField(s)) {
    if (!f->holes().empty()) legend.emplace_back("rock", kRock);
    legend.emplace_back("collection zone", kZone);
  }
  const int legendRows = (static_cast<int>(legend.size()) + kLegendColumns - 1) / kLegendColumns;
  const int extraLines = std::max(0, static_cast<int>(lines.size()) - kLegendFirstLine);
  const int legendPx = 20 + 18 * (kLegendFirstLine + extraLines + legendRows);
  const Box2 content = contentBox(s);
  Canvas canvas(path, worldBox(s), options_.widthPx, legendPx);
  canvas.fillBackground(kBackground);

  const Field* field = sceneField(s);
  if (field != nullptr) canvas.fillPolygon(field->region(), kGround);

  if (s.grid != nullptr) {
    const CoverageGrid& g = *s.grid;
    const std::uint32_t maxCount = g.maxCount();
    std::vector<Colour> pixels(
        static_cast<std::size_t>(g.cols()) * static_cast<std::size_t>(g.rows()),
        Colour{0, 0, 0, 0});
    for (int row = 0; row < g.rows(); ++row)
      for (int col = 0; col < g.cols(); ++col) {
        if (!g.isFree(col, row)) continue;  // walls and rocks are drawn as such
        // Image row 0 is the north.
        pixels[static_cast<std::size_t>(g.rows() - 1 - row) * static_cast<std::size_t>(g.cols()) +
               static_cast<std::size_t>(col)] = countColour(g.count(col, row), maxCount);
      }
    const Vec2 extent = g.resolution() * Vec2(g.cols(), g.rows());
    canvas.image({g.origin(), g.origin() + extent}, g.cols(), g.rows(), pixels);

    // The colour bar, right of the field: log scale from 1 frame to the most seen cell.
    const double w = content.size().x(), h = content.size().y();
    const double x0 = content.max.x() + kBarGap * w, x1 = x0 + kBarWidth * w;
    const double y0 = content.min.y() + 0.15 * h, y1 = content.max.y() - 0.15 * h;
    for (int k = 0; k < kBarSteps; ++k) {
      const double a = static_cast<double>(k) / kBarSteps,
                   b = static_cast<double>(k + 1) / kBarSteps;
      canvas.rect({x0, y0 + a * (y1 - y0)}, {x1, y0 + b * (y1 - y0)}, heatColour((a + b) / 2));
    }
    canvas.strokeRing({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, kText, 1.0);
    if (maxCount > 0) {
      for (std::uint32_t tick : barTicks(maxCount)) {
        const double y = y0 + barPosition(tick, maxCount) * (y1 - y0);
        canvas.polyline({{x1, y}, {x1 + 0.2 * (x1 - x0), y}}, kText, 1.0);
        canvas.text({x1 + 0.35 * (x1 - x0), y - 0.012 * h}, std::to_string(tick), 12.0, kText);
      }
    }
    canvas.text({x0, y1 + 0.06 * h}, "frames", 13.0, kText);
    canvas.text({x0, y1 + 0.03 * h}, "per cell", 13.0, kText);
  }

  if (field != nullptr) {
    for (const Ring& rock : field->holes()) {
      canvas.fillRing(rock, kRock);
      canvas.strokeRing(rock, kWall, 1.0);
    }
    canvas.fillRing(field->zone().ring(), kZone);
    canvas.strokeRing(field->zone().ring(), kZoneEdge, 1.5);
    canvas.strokeRing(field->outer(), kWall, 3.0);
  }

  const Vec2 half(0.5 * s.mapResolution, 0.5 * s.mapResolution);
  for (const Vec2& p : s.obstacles) canvas.rect(p - half, p + half, kObstacle);
  const double dotPx = std::max(options_.visitedDotPx, canvas.metresToPx(0.25 * s.mapResolution));
  for (const Vec2& p : s.visited) {
    canvas.dot(p, dotPx + 0.8, kVisitedEdge);
    canvas.dot(p, dotPx, kVisited);
  }

  for (std::size_t i = 0; i < lines.size(); ++i) canvas.caption(static_cast<int>(i), lines[i]);
  int slot = kLegendColumns * extraLines;
  for (const auto& [label, colour] : legend) canvas.legendItem(slot++, colour, label);
  canvas.save();
}

}  // namespace swarmplan
