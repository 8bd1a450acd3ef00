#include "swarmplan/render/RunPicture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "FieldPalette.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/render/Canvas.hpp"
#include "swarmplan/render/NumberText.hpp"

namespace swarmplan {

namespace {

using namespace palette;
const Colour kCubeCollected{0.10, 0.60, 0.20, 1};

// Slots in the legend strip per row (Canvas::legendItem lays out six per row).
constexpr int kLegendColumns = 6;
// Canvas::legendItem puts its first row right under caption line 0.
constexpr int kLegendFirstLine = 1;

}  // namespace

Colour RunPicture::roverColour(int rover, double alpha) {
  // distinctColour's ten hues minus green (2, like collected cubes), brown (5, like cubes in
  // the field) and grey (7, like rocks); each further cycle is drawn darker, as there.
  static const int kHues[] = {0, 1, 3, 4, 6, 8, 9};
  constexpr int kCount = static_cast<int>(sizeof kHues / sizeof kHues[0]);
  const int i = std::max(0, rover);
  return distinctColour(kHues[i % kCount] + 10 * (i / kCount), alpha);
}

std::vector<std::pair<std::string, Colour>> RunPicture::legend(const RunResult& run) const {
  std::vector<std::pair<std::string, Colour>> out = {{"cube in field", kCubeLeft},
                                                     {"cube collected", kCubeCollected},
                                                     {"rock", kRock},
                                                     {"collection zone", kZone}};
  const int rovers = static_cast<int>(run.tracks.size());
  const int named = std::min(rovers, options_.maxLegendRovers);
  for (int i = 0; i < named; ++i) out.emplace_back("rover " + std::to_string(i), roverColour(i));
  if (rovers > named) {
    // snprintf rather than "+" + std::string: GCC 12 warns falsely (-Wrestrict) on the latter.
    char label[48];
    std::snprintf(label, sizeof label, "+%d more rovers", rovers - named);
    out.emplace_back(label, roverColour(named));
  }
  return out;
}

RunPicture::RunPicture(RunPictureOptions options) : options_(std::move(options)) {}

Box2 RunPicture::worldBox(const RunResult& run) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec2 lo(inf, inf);
  Vec2 hi(-inf, -inf);
  auto grow = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  if (run.field) {
    grow(run.field->bounds().min);
    grow(run.field->bounds().max);
  }
  // Tracks and cubes are included too: a rover or cube outside the field must still show.
  for (const auto& track : run.tracks)
    for (const Vec2& p : track) grow(p);
  for (const Vec2& c : run.initialCubes) grow(c);
  for (const CubeTruth& c : run.finalCubes) grow(c.position);
  for (const Pose2& s : options_.startPoses) grow(s.position);
  if (!(lo.x() <= hi.x() && lo.y() <= hi.y()))
    throw InputError("run picture: the run has no field, tracks or cubes to draw");
  const double margin = std::max(0.25, 0.02 * (hi - lo).maxCoeff());
  return {lo - Vec2(margin, margin), hi + Vec2(margin, margin)};
}

std::vector<std::string> RunPicture::captionLines(const RunResult& run) const {
  std::string line0 = run.scenario + " | strategy " + run.strategy + " | " + run.distribution +
                      " cubes | profile " + run.noise + " | seed " + std::to_string(run.seed) +
                      " | " + std::to_string(run.rovers) + " rovers | " +
                      fixedText(run.simSeconds / 60.0, 1) + " min";
  std::string line1 =
      "collected " + std::to_string(run.collected) + "/" + std::to_string(run.cubesTotal) +
      " | contacts: wall " + std::to_string(run.contacts.wall) + ", rover " +
      std::to_string(run.contacts.rover) + ", rock " + std::to_string(run.contacts.rock);
  std::vector<std::string> lines = {line0, line1};
  // Where the swarm's time went (summary.json's time_use), largest share first.
  std::vector<StateTime> use = swarmTimeUse(run.roverStats);
  double total = 0.0;
  for (const StateTime& st : use) total += st.seconds;
  if (total > 0.0) {
    std::stable_sort(use.begin(), use.end(),
                     [](const StateTime& a, const StateTime& b) { return a.seconds > b.seconds; });
    std::string line2 = "time use:";
    for (std::size_t k = 0; k < use.size(); ++k)
      line2 += (k == 0 ? " " : ", ") + use[k].state + " " +
               fixedText(100.0 * use[k].seconds / total, 0) + " %";
    lines.push_back(line2);
  }
  return lines;
}

void RunPicture::save(const RunResult& run, const std::string& path) const {
  const std::vector<std::string> lines = captionLines(run);
  const std::vector<std::pair<std::string, Colour>> legendItems = legend(run);
  const int slots = static_cast<int>(legendItems.size());
  const int legendRows = (slots + kLegendColumns - 1) / kLegendColumns;
  // Caption lines beyond the first push the legend down by whole rows (18 px each).
  const int extraLines = std::max(0, static_cast<int>(lines.size()) - kLegendFirstLine);
  const int legendPx = 20 + 18 * (kLegendFirstLine + extraLines + legendRows);
  Canvas canvas(path, worldBox(run), options_.widthPx, legendPx);
  canvas.fillBackground(kBackground);

  if (run.field) {
    const Field& field = *run.field;
    canvas.fillPolygon(field.region(), kGround);
    for (const Ring& rock : field.holes()) {
      canvas.fillRing(rock, kRock);
      canvas.strokeRing(rock, kWall, 1.0);
    }
    canvas.fillRing(field.zone().ring(), kZone);
    canvas.strokeRing(field.zone().ring(), kZoneEdge, 1.5);
    canvas.strokeRing(field.outer(), kWall, 3.0);
  }

  for (std::size_t i = 0; i < run.tracks.size(); ++i)
    canvas.polyline(run.tracks[i], roverColour(static_cast<int>(i), 0.85), options_.trackWidthPx);

  // The zone's edge again, over the tracks that converge on it, so that it stays visible.
  if (run.field) canvas.strokeRing(run.field->zone().ring(), kZoneEdge, 1.5);

  const double cubePx = std::max(options_.cubeRadiusPx, canvas.metresToPx(0.5 * options_.cubeSide));
  if (!run.finalCubes.empty()) {
    for (const CubeTruth& c : run.finalCubes) {
      switch (c.state) {
        case CubeState::Field:
          canvas.dot(c.position, cubePx, kCubeLeft);
          break;
        case CubeState::Collected:
          canvas.dot(c.position, cubePx, kCubeCollected);
          break;
        case CubeState::Carried:
          // A cube still held at the end is drawn in its carrier's colour.
          canvas.dot(c.position, cubePx * 1.5, roverColour(c.carrier));
          break;
      }
    }
  } else {
    for (const Vec2& c : run.initialCubes) canvas.dot(c, cubePx, kCubeLeft);
  }

  for (std::size_t i = 0; i < options_.startPoses.size(); ++i) {
    const Pose2& s = options_.startPoses[i];
    const Colour c = roverColour(static_cast<int>(i));
    const Vec2 tip =
        s.position + options_.startArrowLength * Vec2(std::cos(s.yaw), std::sin(s.yaw));
    canvas.arrow(s.position, tip, c, 2.0);
    canvas.dot(s.position, 4.0, c);
  }
  for (std::size_t i = 0; i < run.tracks.size(); ++i) {
    if (run.tracks[i].empty()) continue;
    const Colour c = roverColour(static_cast<int>(i));
    if (options_.startPoses.empty()) canvas.dot(run.tracks[i].front(), 4.0, c);
    // The final position: a dark ring around a coloured dot.
    canvas.dot(run.tracks[i].back(), 5.0, kWall);
    canvas.dot(run.tracks[i].back(), 3.5, c);
  }

  for (std::size_t i = 0; i < lines.size(); ++i) canvas.caption(static_cast<int>(i), lines[i]);
  int slot = kLegendColumns * extraLines;
  for (const auto& [label, colour] : legendItems) canvas.legendItem(slot++, colour, label);
  canvas.save();
}

}  // namespace swarmplan
