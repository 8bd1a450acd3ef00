#include "PartitionedSweep.hpp"

#include <algorithm>
#include <cmath>

#include "swarmplan/planners/coverage/Coverage.hpp"
#include "swarmplan/planners/strategies/SweepLegParams.hpp"

namespace swarmplan {

void SweepLegParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "swath", &swath, "m", "lawnmower swath width (default: the camera footprint)", 0.05,
        100);
  t.add(p + "inset", &inset, "m", "band along the walls and known rocks that is not swept", 0, 100);
  t.add(p + "max_leg", &maxLeg, "m", "path legs are split into steps no longer than this", 0.1,
        1e4);
  t.add(p + "reach_tolerance", &reachTolerance, "m",
        "a waypoint given up this close counts as reached", 0, 100);
  t.add(p + "max_retries", &maxRetries, "", "re-proposals of a waypoint given up farther away", 0,
        100);
}

}  // namespace swarmplan

namespace swarmplan::sweep {

namespace {

void addRingBand(const Ring& ring, double inset, std::vector<PolygonWithHoles>& out) {
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = ring[k];
    const Vec2& b = ring[(k + 1) % n];
    const Vec2 d = b - a;
    const double len = d.norm();
    if (!(len > 0.0)) continue;
    const Vec2 side = inset * Vec2(-d.y(), d.x()) / len;
    out.push_back(PolygonWithHoles{Ring{a - side, b - side, b + side, a + side}, {}});
    // Circumscribes the disc of radius inset, so concave corners keep the whole band.
    out.push_back(PolygonWithHoles{
        regularPolygon(a, inset / std::cos(kPi / 16.0), 16, std::atan2(d.y(), d.x()) + 0.5 * kPi),
        {}});
  }
}

}  // namespace

std::vector<PolygonWithHoles> keepOut(const Field& field, double inset, double zoneClearance) {
  std::vector<PolygonWithHoles> out;
  if (inset > 0.0) {
    addRingBand(field.outer(), inset, out);
    for (const Ring& h : field.holes()) addRingBand(h, inset, out);
  }
  const CollectionZone& zone = field.zone();
  out.push_back(PolygonWithHoles{squareRing(zone.centre, zone.side + 2.0 * zoneClearance), {}});
  return out;
}

std::vector<Vec2> sweepPath(const std::vector<PolygonWithHoles>& part, double swath, double maxLeg,
                            std::optional<Vec2> start) {
  CoverageOptions options;
  options.pattern = CoveragePattern::Lawnmower;
  options.swathWidth = swath;
  options.inset = 0.0;
  const CoveragePath planned = planCoverage(part, options, start);
  std::vector<Vec2> out;
  for (const Vec2& p : planned.waypoints) {
    if (!out.empty()) {
      const Vec2 from = out.back();
      const double len = (p - from).norm();
      if (len <= 1e-9) continue;
      const int steps = std::max(1, static_cast<int>(std::ceil(len / maxLeg - 1e-9)));
      for (int i = 1; i < steps; ++i) out.push_back(from + (p - from) * i / steps);
    }
    out.push_back(p);
  }
  return out;
}

void SweepCursor::reset(std::vector<Vec2> path) {
  path_ = std::move(path);
  next_ = 0;
  issued_ = false;
  resuming_ = false;
  retries_ = 0;
}

std::optional<Vec2> SweepCursor::propose(const Vec2& at) {
  if (issued_ && !done()) {
    if (resuming_) {
      resuming_ = false;
    } else if ((at - path_[static_cast<std::size_t>(next_)]).norm() <= reachTolerance_ ||
               retries_ >= maxRetries_) {
      ++next_;
      retries_ = 0;
    } else {
      ++retries_;
    }
  }
  if (done()) {
    issued_ = false;
    return std::nullopt;
  }
  issued_ = true;
  return path_[static_cast<std::size_t>(next_)];
}

std::optional<Vec2> SweepCursor::resumePoint(const Vec2& pickup) {
  if (!issued_ || done()) return std::nullopt;
  const Vec2& to = path_[static_cast<std::size_t>(next_)];
  const Vec2& from = next_ > 0 ? path_[static_cast<std::size_t>(next_ - 1)] : to;
  resuming_ = true;
  retries_ = 0;
  return closestPointOnSegment(pickup, from, to);
}

}  // namespace swarmplan::sweep
