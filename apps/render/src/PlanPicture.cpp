#include "swarmplan/render/PlanPicture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/render/Canvas.hpp"
#include "swarmplan/render/NumberText.hpp"

namespace swarmplan {

namespace {

Colour darker(Colour c, double f) {
  return {c.r * f, c.g * f, c.b * f, c.a};
}

// Area centroid of a ring, or its first vertex when the ring is degenerate.
Vec2 centroid(const Ring& ring) {
  double a = 0.0;
  Vec2 c(0.0, 0.0);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    const double w = cross(p, q);
    a += w;
    c += w * (p + q);
  }
  if (std::abs(a) < 1e-12) return ring.empty() ? Vec2(0, 0) : ring.front();
  return c / (3.0 * a);
}

// The box that holds everything drawn, with a little room for the start markers.
Box2 worldBox(const Plan& plan, const std::vector<Pose2>& starts) {
  Box2 box = bounds(plan.fieldRegion.outer);
  for (const Pose2& s : starts) {
    box.min = box.min.cwiseMin(s.position);
    box.max = box.max.cwiseMax(s.position);
  }
  const double pad = 0.02 * std::max(box.size().x(), box.size().y());
  box.min -= Vec2(pad, pad);
  box.max += Vec2(pad, pad);
  return box;
}

}  // namespace

std::vector<std::string> planPictureCaption(const Plan& plan) {
  const PartitionCertificate& c = plan.partition.certificate;
  double minCovered = 1.0;
  double sumCovered = 0.0;
  for (const CoveragePath& p : plan.paths) {
    minCovered = std::min(minCovered, p.certificate.coveredFraction);
    sumCovered += p.certificate.coveredFraction;
  }
  const double meanCovered = plan.paths.empty() ? 0.0 : sumCovered / plan.paths.size();
  std::string line0 = plan.fieldName + ": method " + toString(plan.partition.method) +
                      ", N = " + std::to_string(plan.partition.parts.size()) + " rovers, " +
                      toString(plan.coverage.pattern) + " swath " +
                      fixedText(plan.coverage.swathWidth, 2) + " m, inset " +
                      fixedText(plan.coverage.inset, 2) + " m";
  std::string line1 =
      "imbalance area " + fixedText(c.areaImbalancePercent, 2) + " %, work " +
      fixedText(c.workImbalancePercent, 2) + " %; union error " + shortText(c.unionRelativeError) +
      (c.disjoint ? ", disjoint" : ", NOT disjoint") + "; coverage min " +
      fixedText(100.0 * minCovered, 1) + " %, mean " + fixedText(100.0 * meanCovered, 1) + " %";
  return {line0, line1};
}

void savePlanPicture(const Plan& plan, const std::string& path, const PlanPictureOptions& options) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".png" && ext != ".svg")
    throw InputError("picture '" + path + "': the name must end in .png or .svg");
  if (options.widthPx < 200 || options.widthPx > 20000)
    throw InputError("picture '" + path + "': width " + std::to_string(options.widthPx) +
                     " px is outside 200..20000");
  if (plan.fieldRegion.outer.size() < 3)
    throw InputError("picture '" + path + "': the plan has no field outline");

  const std::size_t parts = plan.partition.parts.size();
  const int legendRows = static_cast<int>((parts + 5) / 6);
  // Canvas puts legend row k just under caption line k + 1; starting the legend at row 1
  // (slot 6) keeps it clear of the second caption line.
  constexpr int kLegendFirstSlot = 6;
  const int legendPx = 18 * (3 + legendRows) + 22;
  Canvas canvas(path, worldBox(plan, options.starts), options.widthPx, legendPx);

  const Colour white{1, 1, 1, 1};
  const Colour ink{0.1, 0.1, 0.1, 1};
  const Colour rock{0.35, 0.33, 0.30, 1};
  canvas.fillBackground(white);
  canvas.fillPolygon(plan.fieldRegion, {0.93, 0.93, 0.93, 1});

  // Parts take their rover's colour so that paths and start markers match.
  for (const Part& part : plan.partition.parts) {
    const Colour c = distinctColour(part.rover, 0.35);
    for (const PolygonWithHoles& piece : part.pieces) canvas.fillPolygon(piece, c);
  }
  for (const Part& part : plan.partition.parts) {
    const Colour edge = darker(distinctColour(part.rover), 0.7);
    for (const PolygonWithHoles& piece : part.pieces) {
      canvas.strokeRing(piece.outer, edge, 1.0);
      for (const Ring& h : piece.holes) canvas.strokeRing(h, edge, 1.0);
    }
  }
  for (const Ring& h : plan.fieldRegion.holes) {
    canvas.fillRing(h, rock);
    canvas.strokeRing(h, ink, 1.0);
  }
  canvas.strokeRing(plan.fieldRegion.outer, ink, 2.5);

  if (options.drawPaths) {
    for (std::size_t i = 0; i < plan.paths.size() && i < parts; ++i) {
      const auto& w = plan.paths[i].waypoints;
      if (w.empty()) continue;
      const Colour c = darker(distinctColour(plan.partition.parts[i].rover), 0.8);
      canvas.polyline(w, c, 1.3);
      canvas.dot(w.front(), 3.5, c);  // where the sweep begins
    }
  }

  if (plan.zone) {
    canvas.fillRing(plan.zone->ring(), {0.15, 0.15, 0.15, 0.55});
    canvas.strokeRing(plan.zone->ring(), ink, 1.5);
  }

  for (std::size_t r = 0; r < options.starts.size(); ++r) {
    const Pose2& s = options.starts[r];
    const Colour c = darker(distinctColour(static_cast<int>(r)), 0.85);
    const double len = 0.4;  // m, heading arrow
    canvas.arrow(s.position, s.position + len * Vec2(std::cos(s.yaw), std::sin(s.yaw)), ink, 1.5);
    canvas.dot(s.position, 6.0, ink);
    canvas.dot(s.position, 4.5, c);
  }

  if (options.labelParts) {
    const double size = std::clamp(canvas.metresToPx(0.45), 10.0, 18.0);
    for (std::size_t i = 0; i < parts; ++i) {
      const Part& part = plan.partition.parts[i];
      if (part.pieces.empty()) continue;
      Vec2 at = centroid(part.pieces.front().outer);
      if (!contains(part.pieces.front(), at) && i < plan.paths.size() &&
          !plan.paths[i].waypoints.empty())
        at = plan.paths[i].waypoints[plan.paths[i].waypoints.size() / 2];
      // Appended piece by piece: GCC 12 at -O3 warns falsely (-Wrestrict) on "P" + std::string.
      std::string label = "P";
      label += std::to_string(i);
      label += " R";
      label += std::to_string(part.rover);
      canvas.text(at, label, size, ink);
    }
  }

  const std::vector<std::string> lines = planPictureCaption(plan);
  for (std::size_t i = 0; i < lines.size(); ++i) canvas.caption(static_cast<int>(i), lines[i]);
  // The legend lists rovers in order, whatever the part order.
  std::vector<const Part*> byRover;
  for (const Part& part : plan.partition.parts) byRover.push_back(&part);
  std::stable_sort(byRover.begin(), byRover.end(),
                   [](const Part* a, const Part* b) { return a->rover < b->rover; });
  for (std::size_t k = 0; k < byRover.size(); ++k) {
    const Part& part = *byRover[k];
    canvas.legendItem(
        kLegendFirstSlot + static_cast<int>(k), distinctColour(part.rover),
        "rover " + std::to_string(part.rover) + ": " + fixedText(part.area, 1) + " m2");
  }
  canvas.save();
}

}  // namespace swarmplan
