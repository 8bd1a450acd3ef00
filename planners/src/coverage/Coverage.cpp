#include "swarmplan/planners/coverage/Coverage.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "Boustrophedon.hpp"
#include "CoverageCertificate.hpp"
#include "InsetSkeleton.hpp"
#include "Spiral.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/WorkLimits.hpp"

namespace swarmplan {

namespace {

// Sizes relative to the part's extent: predicates accept points this close to a boundary, and
// the path is always kept at least kMinInsetRelative inside so that it never grazes a wall.
constexpr double kToleranceRelative = 1e-10;
constexpr double kMinInsetRelative = 1e-7;
// Below this share of the reachable area covered, the lawnmower gets a headland pass.
constexpr double kHeadlandBelow = 0.99;
// A direction change above this counts as a turn.
constexpr double kTurnThreshold = 30.0 * kPi / 180.0;

std::string describe(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void requireFinite(const Vec2& p, const std::string& what) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
    throw InputError("coverage: " + what + " has a non-finite coordinate (" + describe(p.x()) +
                     ", " + describe(p.y()) + ")");
}

/// Drops repeated and collinear vertices and orients the ring (counter-clockwise or not).
Ring cleanRing(const Ring& ring, bool counterClockwise, double tolerance, const std::string& what) {
  for (const Vec2& p : ring) requireFinite(p, what);
  Ring out;
  for (const Vec2& p : ring)
    if (out.empty() || (p - out.back()).norm() > tolerance) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= tolerance) out.pop_back();
  bool changed = true;
  while (changed && out.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < out.size() && out.size() >= 3; ++i) {
      const Vec2& p = out[(i + out.size() - 1) % out.size()];
      const Vec2& q = out[(i + 1) % out.size()];
      const Vec2& v = out[i];
      if (std::abs(cross(v - p, q - v)) <= tolerance * ((v - p).norm() + (q - v).norm())) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  if (out.size() < 3 || std::abs(signedArea(out)) <= tolerance * perimeter(out))
    throw InputError("coverage: " + what +
                     " is degenerate (fewer than 3 distinct vertices or no area)");
  if ((signedArea(out) > 0.0) != counterClockwise) std::reverse(out.begin(), out.end());
  return out;
}

/// The straight skeleton needs simple rings, holes inside the outer ring and apart from each other.
void requireValid(const PolygonWithHoles& piece, const std::string& name) {
  if (!isSimple(piece.outer)) throw InputError("coverage: " + name + " outer ring is not simple");
  for (std::size_t h = 0; h < piece.holes.size(); ++h) {
    const Ring& hole = piece.holes[h];
    const std::string holeName = name + " hole " + std::to_string(h);
    if (!isSimple(hole)) throw InputError("coverage: " + holeName + " is not simple");
    if (ringsIntersect(piece.outer, hole) || !contains(piece.outer, hole.front()))
      throw InputError("coverage: " + holeName + " is not strictly inside the outer ring");
    for (std::size_t g = 0; g < h; ++g)
      if (ringsIntersect(piece.holes[g], hole) || contains(piece.holes[g], hole.front()) ||
          contains(hole, piece.holes[g].front()))
        throw InputError("coverage: " + holeName + " overlaps hole " + std::to_string(g));
  }
}

std::vector<double> turnAngles(const std::vector<Vec2>& path) {
  std::vector<double> angles;
  Vec2 previous(0.0, 0.0);
  bool havePrevious = false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    if (d.squaredNorm() <= 0.0) continue;
    if (havePrevious) angles.push_back(std::abs(std::atan2(cross(previous, d), previous.dot(d))));
    previous = d;
    havePrevious = true;
  }
  return angles;
}

std::string percent(double fraction) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << 100.0 * fraction << " %";
  return out.str();
}

/// The certificate's one line on what is left: what no path can reach (and why), then what
/// the path misses of the rest.
std::string describeLeft(const CoverageCertificate& c, const std::vector<PolygonWithHoles>& part,
                         double inset, double swath, CoveragePattern pattern) {
  double area = 0.0;
  for (const PolygonWithHoles& p : part) area += swarmplan::area(p);
  std::string out;
  const double unreachable = 1.0 - c.reachableFraction;
  if (unreachable > 1e-3) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(2);
    s << unreachable * area << " m2 (" << percent(unreachable) << ") out of reach: ";
    if (inset > 0.5 * swath)
      s << "the " << inset << " m inset from walls and rocks is wider than half the " << swath
        << " m swath";
    else
      s << "corners and necks the " << inset << " m inset from walls and rocks closes";
    out = s.str();
  }
  const double missed = c.reachableFraction - c.coveredFraction;
  if (missed > 1e-3) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(2);
    s << (out.empty() ? "" : "; ") << missed * area << " m2 (" << percent(missed)
      << ") reachable but missed: "
      << (pattern == CoveragePattern::Lawnmower
              ? "swath ends at slanted edges"
              : "blunt corners and splits between rings, where no closing pass goes");
    out += s.str();
  }
  return out;
}

}  // namespace

double coveredOfReachable(const CoverageCertificate& c) {
  if (!(c.reachableFraction > 0.0)) return 1.0;
  return std::min(1.0, c.coveredFraction / c.reachableFraction);
}

CoveragePath planCoverage(const std::vector<PolygonWithHoles>& part, const CoverageOptions& options,
                          std::optional<Vec2> start) {
  if (!std::isfinite(options.swathWidth) || options.swathWidth <= 0.0)
    throw InputError("coverage: swathWidth must be a positive number of metres, got " +
                     describe(options.swathWidth));
  if (!std::isfinite(options.inset) || options.inset < 0.0)
    throw InputError("coverage: inset must be a non-negative number of metres, got " +
                     describe(options.inset));
  if (options.heading && !std::isfinite(*options.heading))
    throw InputError("coverage: heading must be finite, got " + describe(*options.heading));
  if (start) requireFinite(*start, "start");

  CoveragePath result;
  if (part.empty()) return result;

  // Scale of the part, for tolerances.
  double extent = 0.0;
  {
    bool first = true;
    Box2 box;
    for (std::size_t i = 0; i < part.size(); ++i) {
      requireFinite(part[i].outer.empty() ? Vec2(0, 0) : part[i].outer.front(),
                    "part piece " + std::to_string(i));
      for (const Vec2& p : part[i].outer) {
        requireFinite(p, "part piece " + std::to_string(i) + " outer ring");
        if (first) box.min = box.max = p;
        first = false;
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
      }
    }
    extent = std::max(1.0, box.size().norm());
    const double lines = box.size().maxCoeff() / options.swathWidth;
    if (lines > limits::kMaxSweepLines)
      throw InputError("coverage: swathWidth " + describe(options.swathWidth) +
                       " m is too small for a part " + describe(box.size().maxCoeff()) +
                       " m across (over " + describe(limits::kMaxSweepLines) + " swaths)");
  }
  const double tolerance = kToleranceRelative * extent;
  const double minInset = kMinInsetRelative * extent;

  std::vector<PolygonWithHoles> pieces;
  for (std::size_t i = 0; i < part.size(); ++i) {
    const std::string name = "part piece " + std::to_string(i);
    PolygonWithHoles piece;
    piece.outer = cleanRing(part[i].outer, true, tolerance, name + " outer ring");
    for (std::size_t h = 0; h < part[i].holes.size(); ++h)
      piece.holes.push_back(
          cleanRing(part[i].holes[h], false, tolerance, name + " hole " + std::to_string(h)));
    requireValid(piece, name);
    pieces.push_back(std::move(piece));
  }

  const coverage::InsetSkeleton skeleton(pieces);
  const double inset = std::max(options.inset, minInset);
  const std::vector<PolygonWithHoles> insetPart = skeleton.offset(inset);
  const std::vector<PolygonWithHoles> transit =
      inset > minInset ? skeleton.offset(minInset) : insetPart;

  double sweepHeading = 0.0;
  if (options.pattern == CoveragePattern::Lawnmower) {
    if (options.heading) {
      sweepHeading = std::fmod(*options.heading, kPi);
      if (sweepHeading < 0.0) sweepHeading += kPi;
    } else {
      sweepHeading = insetPart.empty() ? 0.0 : coverage::fewestTurnsHeading(insetPart);
    }
    result.waypoints = coverage::planBoustrophedon(insetPart, transit, options.swathWidth,
                                                   sweepHeading, start, tolerance, inset);
  } else {
    result.waypoints =
        coverage::planSpiral(skeleton, inset, insetPart, transit, options.swathWidth, start,
                             tolerance, options.pattern == CoveragePattern::SpiralOut);
  }
  result.heading = sweepHeading;

  result.certificate = coverage::certifyCoverage(pieces, insetPart, result.waypoints,
                                                 options.swathWidth, sweepHeading, tolerance);
  // Swath ends round off the bands along walls and rocks that run across the sweep; when that
  // leaves more than 1 % of what can be reached, a headland pass round the inset rings closes it.
  if (options.pattern == CoveragePattern::Lawnmower && !result.waypoints.empty() &&
      coveredOfReachable(result.certificate) < kHeadlandBelow) {
    coverage::appendBoundaryPasses(result.waypoints, insetPart, transit, tolerance);
    result.certificate = coverage::certifyCoverage(pieces, insetPart, result.waypoints,
                                                   options.swathWidth, sweepHeading, tolerance);
  }
  for (std::size_t i = 0; i + 1 < result.waypoints.size(); ++i)
    result.length += (result.waypoints[i + 1] - result.waypoints[i]).norm();
  for (double a : turnAngles(result.waypoints))
    if (a > kTurnThreshold) ++result.turns;
  result.certificate.left =
      describeLeft(result.certificate, pieces, inset, options.swathWidth, options.pattern);
  return result;
}

}  // namespace swarmplan
