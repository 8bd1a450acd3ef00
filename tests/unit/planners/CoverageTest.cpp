// Coverage paths: containment (checked here with an independent strict segment test), coverage
// (checked here with an independent Monte Carlo estimate), heading choice, determinism, input
// checks, and the inset that splits or removes a part.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/coverage/Coverage.hpp"

namespace swarmplan {
namespace {

// ---- an independent geometry kernel for the checks (no tolerance: the planner keeps the path
// strictly inside, so exact-sign tests are the strict reading of "inside") ----

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(b - a, c - a);
}

bool segmentsTouch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d);
  const double o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  auto within = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

bool inRing(const Ring& ring, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if ((ring[i].y() > p.y()) != (ring[j].y() > p.y()) &&
        p.x() < ring[i].x() + (p.y() - ring[i].y()) * (ring[j].x() - ring[i].x()) /
                                  (ring[j].y() - ring[i].y()))
      inside = !inside;
  return inside;
}

bool inPart(const std::vector<PolygonWithHoles>& part, const Vec2& p) {
  for (const PolygonWithHoles& piece : part) {
    if (!inRing(piece.outer, p)) continue;
    if (std::none_of(piece.holes.begin(), piece.holes.end(),
                     [&](const Ring& h) { return inRing(h, p); }))
      return true;
  }
  return false;
}

/// True when every path vertex is inside and no path segment touches any boundary edge.
bool pathStrictlyInside(const std::vector<PolygonWithHoles>& part, const std::vector<Vec2>& path,
                        std::size_t* firstBad = nullptr) {
  std::vector<std::pair<Vec2, Vec2>> edges;
  auto add = [&](const Ring& r) {
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) edges.emplace_back(r[j], r[i]);
  };
  for (const PolygonWithHoles& piece : part) {
    add(piece.outer);
    for (const Ring& h : piece.holes) add(h);
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    bool ok = inPart(part, path[i]);
    if (ok && i + 1 < path.size())
      for (const auto& [c, d] : edges)
        if (segmentsTouch(path[i], path[i + 1], c, d)) {
          ok = false;
          break;
        }
    if (!ok) {
      if (firstBad) *firstBad = i;
      return false;
    }
  }
  return true;
}

double distanceToPath(const std::vector<Vec2>& path, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  if (path.size() == 1) return (path[0] - p).norm();
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    best = std::min(best, distanceToSegment(p, path[i], path[i + 1]));
  return best;
}

/// Monte Carlo share of the part within `radius` of the path.
double monteCarloCoverage(const std::vector<PolygonWithHoles>& part, const std::vector<Vec2>& path,
                          double radius, std::uint64_t seed, int samples) {
  Box2 box = bounds(part.front().outer);
  for (const auto& piece : part) {
    const Box2 b = bounds(piece.outer);
    box.min = box.min.cwiseMin(b.min);
    box.max = box.max.cwiseMax(b.max);
  }
  Rng rng(seed, RngCategory::Layout, 99);
  int inside = 0, covered = 0;
  while (inside < samples) {
    const Vec2 p(rng.uniform(box.min.x(), box.max.x()), rng.uniform(box.min.y(), box.max.y()));
    if (!inPart(part, p)) continue;
    ++inside;
    if (distanceToPath(path, p) <= radius) ++covered;
  }
  return static_cast<double>(covered) / inside;
}

// ---- random fields: a star-shaped outer ring tens of metres across, with disjoint holes ----

Ring starRing(Rng& rng, const Vec2& centre, double radius, int vertices, double jitter) {
  // One vertex per angular sector: gaps stay below pi, so the centre sees every vertex and the
  // ring is simple.
  std::vector<double> angles;
  const double sector = 2.0 * kPi / vertices;
  for (int k = 0; k < vertices; ++k) angles.push_back(sector * (k + 0.8 * rng.uniform()));
  Ring ring;
  for (double a : angles) {
    const double r = radius * (1.0 - jitter * rng.uniform());
    ring.emplace_back(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a));
  }
  return ring;
}

PolygonWithHoles randomField(std::uint64_t seed) {
  Rng rng(seed, RngCategory::Layout, 0);
  PolygonWithHoles field;
  const double radius = rng.uniform(15.0, 30.0);
  field.outer = starRing(rng, Vec2(0, 0), radius, 8 + static_cast<int>(rng.below(25)), 0.45);
  const int holes = static_cast<int>(rng.below(5));
  std::vector<std::pair<Vec2, double>> placed;
  for (int attempt = 0; attempt < 200 && static_cast<int>(placed.size()) < holes; ++attempt) {
    const double r = rng.uniform(1.0, 4.0);
    const Vec2 c(rng.uniform(-radius, radius), rng.uniform(-radius, radius));
    // Keep a clear margin so holes stay disjoint from each other and from the outer ring.
    if (!inRing(field.outer, c) || distanceToBoundary(field.outer, c) < r + 2.0) continue;
    if (std::any_of(placed.begin(), placed.end(),
                    [&](const auto& h) { return (h.first - c).norm() < h.second + r + 2.0; }))
      continue;
    placed.emplace_back(c, r);
    Ring hole = starRing(rng, c, r, 5 + static_cast<int>(rng.below(8)), 0.4);
    std::reverse(hole.begin(), hole.end());
    field.holes.push_back(std::move(hole));
  }
  return field;
}

double perimeterOf(const PolygonWithHoles& p) {
  double total = perimeter(p.outer);
  for (const Ring& h : p.holes) total += perimeter(h);
  return total;
}

Ring rectangle(double w, double h, double angle = 0.0, Vec2 origin = Vec2(0, 0)) {
  Ring ring{Vec2(0, 0), Vec2(w, 0), Vec2(w, h), Vec2(0, h)};
  for (Vec2& p : ring)
    p = origin + Vec2(std::cos(angle) * p.x() - std::sin(angle) * p.y(),
                      std::sin(angle) * p.x() + std::cos(angle) * p.y());
  return ring;
}

constexpr int kFields = 24;

TEST(Coverage, LawnmowerStaysInsideAndCoversRandomFields) {
  double worstCoverage = 1.0;
  for (int seed = 1; seed <= kFields; ++seed) {
    const std::vector<PolygonWithHoles> part{randomField(static_cast<std::uint64_t>(seed))};
    CoverageOptions options;
    options.swathWidth = 1.0;
    options.inset = 0.0;
    const CoveragePath path = planCoverage(part, options);
    ASSERT_GE(path.waypoints.size(), 2u) << "seed " << seed;
    std::size_t bad = 0;
    EXPECT_TRUE(pathStrictlyInside(part, path.waypoints, &bad)) << "seed " << seed << " at " << bad;
    EXPECT_EQ(path.certificate.maxExcursion, 0.0) << "seed " << seed;
    EXPECT_GE(path.certificate.coveredFraction, 0.97) << "seed " << seed;
    const double monteCarlo =
        monteCarloCoverage(part, path.waypoints, 0.5, static_cast<std::uint64_t>(seed), 1500);
    EXPECT_GE(monteCarlo, 0.95) << "seed " << seed;
    // The certificate's raster and an independent random estimate agree.
    EXPECT_NEAR(monteCarlo, path.certificate.coveredFraction, 0.03) << "seed " << seed;
    worstCoverage = std::min(worstCoverage, path.certificate.coveredFraction);
    if (std::getenv("COVERAGE_STATS"))
      std::printf("STAT lawn0 cov %.4f mc %.4f\n", path.certificate.coveredFraction, monteCarlo);
  }
  RecordProperty("worstCoverage", std::to_string(worstCoverage));
}

TEST(Coverage, LawnmowerWithInsetStaysClearAndMissesOnlyTheBand) {
  for (int seed = 1; seed <= kFields; ++seed) {
    const std::vector<PolygonWithHoles> part{randomField(static_cast<std::uint64_t>(seed))};
    CoverageOptions options;
    options.swathWidth = 1.0;
    options.inset = 0.3;
    const CoveragePath path = planCoverage(part, options);
    ASSERT_GE(path.waypoints.size(), 2u) << "seed " << seed;
    EXPECT_TRUE(pathStrictlyInside(part, path.waypoints)) << "seed " << seed;
    EXPECT_EQ(path.certificate.maxExcursion, 0.0) << "seed " << seed;
    // Clearance: every waypoint keeps the inset from walls and holes (up to rounding).
    for (const Vec2& p : path.waypoints)
      ASSERT_GE(distanceToBoundary(part[0], p), options.inset - 1e-6) << "seed " << seed;
    // The band within `inset` of the boundary is not swept: the bound is the inset-0 bound less
    // that band's share of the area.
    const double band = options.inset * perimeterOf(part[0]) / area(part[0]);
    EXPECT_GE(path.certificate.coveredFraction, 0.97 - band) << "seed " << seed;
    // Of what the swath can reach (the band beyond the inset is mostly reachable at a 1 m
    // swath), at least 99 % is covered: end passes, gap passes and, when needed, a headland.
    EXPECT_GE(coveredOfReachable(path.certificate), 0.99)
        << "seed " << seed << ": " << path.certificate.left;
    if (std::getenv("COVERAGE_STATS"))
      std::printf("STAT lawn3 cov %.4f band %.4f\n", path.certificate.coveredFraction, band);
  }
}

TEST(Coverage, SpiralsStayInsideAndCover) {
  for (CoveragePattern pattern : {CoveragePattern::SpiralIn, CoveragePattern::SpiralOut}) {
    for (int seed = 1; seed <= kFields / 2; ++seed) {
      const std::vector<PolygonWithHoles> part{randomField(static_cast<std::uint64_t>(seed))};
      CoverageOptions options;
      options.pattern = pattern;
      options.swathWidth = 1.0;
      options.inset = seed % 2 == 0 ? 0.0 : 0.3;
      const CoveragePath path = planCoverage(part, options);
      ASSERT_GE(path.waypoints.size(), 2u) << "seed " << seed;
      EXPECT_TRUE(pathStrictlyInside(part, path.waypoints))
          << toString(pattern) << " seed " << seed;
      EXPECT_EQ(path.certificate.maxExcursion, 0.0) << "seed " << seed;
      // Mitred rings cut the tips of sharp convex corners, so spirals get a slightly lower bound.
      const double band = options.inset * perimeterOf(part[0]) / area(part[0]);
      EXPECT_GE(path.certificate.coveredFraction, 0.96 - band)
          << toString(pattern) << " seed " << seed;
      if (std::getenv("COVERAGE_STATS"))
        std::printf("STAT spiral inset %.1f cov %.4f band %.4f\n", options.inset,
                    path.certificate.coveredFraction, band);
    }
  }
}

TEST(Coverage, SpiralOutIsSpiralInReversed) {
  const std::vector<PolygonWithHoles> part{randomField(7)};
  CoverageOptions options;
  options.swathWidth = 1.0;
  options.pattern = CoveragePattern::SpiralIn;
  const CoveragePath in = planCoverage(part, options);
  options.pattern = CoveragePattern::SpiralOut;
  const CoveragePath out = planCoverage(part, options);
  ASSERT_EQ(in.waypoints.size(), out.waypoints.size());
  EXPECT_TRUE(std::equal(in.waypoints.begin(), in.waypoints.end(), out.waypoints.rbegin()));
  EXPECT_NEAR(in.length, out.length, 1e-9 * in.length);
  // The inward spiral starts on the outermost ring, so its first point is near the wall.
  EXPECT_LT(distanceToBoundary(part[0], in.waypoints.front()), 1.0);
}

TEST(Coverage, RectangleSwathsMatchTheGeometry) {
  // 20 m x 10 m, 1 m swaths along x: 10 swaths of 20 m joined by 9 links of 1 m, 18 turns.
  const std::vector<PolygonWithHoles> part{{rectangle(20, 10), {}}};
  CoverageOptions options;
  options.swathWidth = 1.0;
  options.inset = 0.0;
  options.heading = 0.0;
  const CoveragePath path = planCoverage(part, options);
  EXPECT_NEAR(path.length, 10 * 20.0 + 9 * 1.0, 1e-3);
  EXPECT_EQ(path.turns, 18);
  EXPECT_NEAR(path.certificate.coveredFraction, 1.0, 0.01);
  // The first and last swaths run half a swath from the walls.
  double ymin = 1e9, ymax = -1e9;
  for (const Vec2& p : path.waypoints) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  EXPECT_NEAR(ymin, 0.5, 1e-3);
  EXPECT_NEAR(ymax, 9.5, 1e-3);
}

TEST(Coverage, EndPassesReachTheFarEdgeAtAnySwath) {
  // 20 m x 10.37 m with 1 m swaths and a 0.2 m inset: the old spacing left a band along the
  // far edge. The end passes now lie at the inset plus whatever the swath needs to reach the
  // wall (0.5 m from it), and the passes between overlap.
  for (const double height : {10.37, 10.9, 7.2, 3.05}) {
    const std::vector<PolygonWithHoles> part{{rectangle(20, height), {}}};
    CoverageOptions options;
    options.swathWidth = 1.0;
    options.inset = 0.2;
    options.heading = 0.0;
    const CoveragePath path = planCoverage(part, options);
    double ymin = 1e9, ymax = -1e9;
    for (const Vec2& p : path.waypoints) {
      ymin = std::min(ymin, p.y());
      ymax = std::max(ymax, p.y());
    }
    EXPECT_NEAR(ymin, 0.5, 1e-6) << height;
    EXPECT_NEAR(ymax, height - 0.5, 1e-6) << height;
    // Every row is reached; only the corners the swath ends round off are missed.
    EXPECT_GT(path.certificate.reachableFraction, 0.99) << height;
    EXPECT_GE(coveredOfReachable(path.certificate), 0.99) << height;
    EXPECT_GE(path.certificate.coveredFraction, 1.0 - 4 * 0.2 * 0.2 / (20 * height) - 0.01);
  }
}

TEST(Coverage, GapsBesideHolesAndInInnerCornersAreClosed) {
  // An L (its inner corner at the top of the lower arm) with a rock whose bottom edge sits
  // between two sweep lines: each used to leave a band the next line did not reach.
  const Ring ell = {{0, 0}, {20, 0}, {20, 6.3}, {8, 6.3}, {8, 15}, {0, 15}};
  const Ring rock = {{12, 2.7}, {12, 4.1}, {15, 4.1}, {15, 2.7}};
  const std::vector<PolygonWithHoles> part{{ell, {rock}}};
  for (const double inset : {0.0, 0.2}) {
    CoverageOptions options;
    options.swathWidth = 1.0;
    options.inset = inset;
    options.heading = 0.0;
    const CoveragePath path = planCoverage(part, options);
    EXPECT_TRUE(pathStrictlyInside(part, path.waypoints)) << inset;
    EXPECT_GE(coveredOfReachable(path.certificate), 0.99) << inset << ": " << path.certificate.left;
    // An independent estimate agrees with the certificate.
    EXPECT_NEAR(monteCarloCoverage(part, path.waypoints, 0.5 * options.swathWidth, 7, 20000),
                path.certificate.coveredFraction, 0.01);
  }
}

TEST(Coverage, TheCertificateSaysWhatIsOutOfReach) {
  // An inset wider than half the swath leaves a band along the walls no path can cover.
  const std::vector<PolygonWithHoles> part{{rectangle(20, 10), {}}};
  CoverageOptions options;
  options.swathWidth = 1.0;
  options.inset = 0.8;
  options.heading = 0.0;
  const CoveragePath path = planCoverage(part, options);
  // The reachable area is the rectangle shrunk by 0.8 - 0.5 = 0.3 m (corners rounded).
  const double reachable = (20 - 0.6) * (10 - 0.6) / 200.0;
  EXPECT_NEAR(path.certificate.reachableFraction, reachable, 0.01);
  EXPECT_GE(coveredOfReachable(path.certificate), 0.99);
  EXPECT_NE(path.certificate.left.find("out of reach"), std::string::npos) << path.certificate.left;
  EXPECT_NE(path.certificate.left.find("wider than half"), std::string::npos);
}

TEST(Coverage, ThinRectangleGetsSwathsAlongItsLongSide) {
  for (double angle : {0.0, 0.4, 1.3, 2.5}) {
    const std::vector<PolygonWithHoles> part{{rectangle(60, 6, angle, Vec2(3, -2)), {}}};
    CoverageOptions options;
    options.swathWidth = 1.0;
    const CoveragePath chosen = planCoverage(part, options);
    const double alongLongSide = std::fmod(angle, kPi);
    const double diff = std::abs(wrapAngle(2.0 * (chosen.heading - alongLongSide))) / 2.0;
    EXPECT_LT(diff, 1e-6) << "angle " << angle << " heading " << chosen.heading;
    options.heading = alongLongSide + kPi / 2.0;
    const CoveragePath across = planCoverage(part, options);
    EXPECT_LT(chosen.turns, across.turns);
  }
}

TEST(Coverage, SameInputSamePath) {
  const std::vector<PolygonWithHoles> part{randomField(11)};
  CoverageOptions options;
  options.swathWidth = 0.8;
  const CoveragePath a = planCoverage(part, options, Vec2(3, 4));
  const CoveragePath b = planCoverage(part, options, Vec2(3, 4));
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  EXPECT_TRUE(std::equal(a.waypoints.begin(), a.waypoints.end(), b.waypoints.begin()));
  EXPECT_EQ(a.turns, b.turns);
  EXPECT_EQ(a.certificate.coveredFraction, b.certificate.coveredFraction);
}

TEST(Coverage, StartsNearTheGivenStart) {
  const std::vector<PolygonWithHoles> part{{rectangle(20, 10), {}}};
  CoverageOptions options;
  options.swathWidth = 1.0;
  options.inset = 0.0;
  for (const Vec2& corner : {Vec2(0, 0), Vec2(20, 0), Vec2(20, 10), Vec2(0, 10), Vec2(25, 12)}) {
    const CoveragePath path = planCoverage(part, options, corner);
    EXPECT_LT((path.waypoints.front() - corner.cwiseMax(Vec2(0, 0)).cwiseMin(Vec2(20, 10))).norm(),
              1.0)
        << corner.transpose();
  }
}

TEST(Coverage, InsetThatSplitsThePartCoversBothPieces) {
  // Two 10 m squares joined by a 0.4 m corridor: an inset of 0.3 m cuts the corridor.
  Ring dumbbell{Vec2(0, 0),    Vec2(10, 0),   Vec2(10, 4.8), Vec2(14, 4.8),
                Vec2(14, 0),   Vec2(24, 0),   Vec2(24, 10),  Vec2(14, 10),
                Vec2(14, 5.2), Vec2(10, 5.2), Vec2(10, 10),  Vec2(0, 10)};
  const std::vector<PolygonWithHoles> part{{dumbbell, {}}};
  for (CoveragePattern pattern : {CoveragePattern::Lawnmower, CoveragePattern::SpiralIn}) {
    CoverageOptions options;
    options.pattern = pattern;
    options.swathWidth = 1.0;
    options.inset = 0.3;
    const CoveragePath path = planCoverage(part, options, Vec2(1, 1));
    EXPECT_TRUE(pathStrictlyInside(part, path.waypoints)) << toString(pattern);
    EXPECT_EQ(path.certificate.maxExcursion, 0.0);
    bool left = false, right = false;
    for (const Vec2& p : path.waypoints) {
      left = left || p.x() < 9.0;
      right = right || p.x() > 15.0;
    }
    EXPECT_TRUE(left && right) << toString(pattern);
    EXPECT_GT(path.certificate.coveredFraction, 0.85) << toString(pattern);
  }
}

TEST(Coverage, InsetThatRemovesThePartGivesAnEmptyPath) {
  const std::vector<PolygonWithHoles> part{{rectangle(1, 1), {}}};
  CoverageOptions options;
  options.inset = 0.6;
  const CoveragePath path = planCoverage(part, options);
  EXPECT_TRUE(path.waypoints.empty());
  EXPECT_EQ(path.length, 0.0);
  EXPECT_EQ(path.certificate.coveredFraction, 0.0);
}

TEST(Coverage, DisconnectedPiecesAreCoveredAndTheTransitIsReported) {
  const std::vector<PolygonWithHoles> part{{rectangle(10, 10), {}},
                                           {rectangle(10, 10, 0.0, Vec2(20, 0)), {}}};
  CoverageOptions options;
  options.swathWidth = 1.0;
  options.inset = 0.0;
  const CoveragePath path = planCoverage(part, options);
  EXPECT_GT(path.certificate.coveredFraction, 0.97);
  // The rover must cross the 10 m gap; the certificate says so rather than hiding it.
  EXPECT_GT(path.certificate.maxExcursion, 4.0);
  EXPECT_LE(path.certificate.maxExcursion, 5.0 + 1e-6);
}

TEST(Coverage, ClockwiseInputIsAccepted) {
  Ring outer = rectangle(12, 8);
  std::reverse(outer.begin(), outer.end());
  Ring hole = rectangle(2, 2, 0.0, Vec2(5, 3));  // counter-clockwise hole: repaired
  const std::vector<PolygonWithHoles> part{{outer, {hole}}};
  CoverageOptions options;
  options.swathWidth = 0.5;
  options.inset = 0.0;
  const CoveragePath path = planCoverage(part, options);
  EXPECT_TRUE(pathStrictlyInside(part, path.waypoints));
  EXPECT_GE(path.certificate.coveredFraction, 0.97);
}

TEST(Coverage, BadInputThrows) {
  const std::vector<PolygonWithHoles> part{{rectangle(10, 10), {}}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [](auto change) {
    CoverageOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW((void)planCoverage(part, with([](CoverageOptions& o) { o.swathWidth = 0.0; })),
               InputError);
  EXPECT_THROW((void)planCoverage(part, with([](CoverageOptions& o) { o.swathWidth = -1.0; })),
               InputError);
  EXPECT_THROW((void)planCoverage(part, with([&](CoverageOptions& o) { o.swathWidth = nan; })),
               InputError);
  EXPECT_THROW((void)planCoverage(part, with([](CoverageOptions& o) { o.inset = -0.1; })),
               InputError);
  EXPECT_THROW((void)planCoverage(part, with([&](CoverageOptions& o) { o.inset = nan; })),
               InputError);
  EXPECT_THROW((void)planCoverage(part, with([&](CoverageOptions& o) { o.heading = nan; })),
               InputError);
  EXPECT_THROW((void)planCoverage(part, CoverageOptions{}, Vec2(nan, 0)), InputError);
  const std::vector<PolygonWithHoles> flat{{{Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)}, {}}};
  EXPECT_THROW((void)planCoverage(flat, CoverageOptions{}), InputError);
  const std::vector<PolygonWithHoles> bowtie{
      {{Vec2(0, 0), Vec2(4, 4), Vec2(4, 0), Vec2(0, 4)}, {}}};
  EXPECT_THROW((void)planCoverage(bowtie, CoverageOptions{}), InputError);
  const std::vector<PolygonWithHoles> holeOutside{
      {rectangle(10, 10), {rectangle(2, 2, 0.0, Vec2(9, 4))}}};
  EXPECT_THROW((void)planCoverage(holeOutside, CoverageOptions{}), InputError);
  const std::vector<PolygonWithHoles> holesOverlap{
      {rectangle(10, 10), {rectangle(3, 3, 0.0, Vec2(2, 2)), rectangle(3, 3, 0.0, Vec2(4, 4))}}};
  EXPECT_THROW((void)planCoverage(holesOverlap, CoverageOptions{}), InputError);
  const std::vector<PolygonWithHoles> infinite{{{Vec2(0, 0), Vec2(1, 0), Vec2(0, INFINITY)}, {}}};
  EXPECT_THROW((void)planCoverage(infinite, CoverageOptions{}), InputError);
  try {
    (void)planCoverage(part, with([](CoverageOptions& o) { o.swathWidth = -2.0; }));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("swathWidth"), std::string::npos);
  }
}

TEST(Coverage, PatternNames) {
  EXPECT_EQ(parseCoveragePattern("lawnmower"), CoveragePattern::Lawnmower);
  EXPECT_EQ(parseCoveragePattern("spiral"), CoveragePattern::SpiralIn);
  EXPECT_EQ(parseCoveragePattern("spiral-in"), CoveragePattern::SpiralIn);
  EXPECT_EQ(parseCoveragePattern("spiral-out"), CoveragePattern::SpiralOut);
  for (CoveragePattern p :
       {CoveragePattern::Lawnmower, CoveragePattern::SpiralIn, CoveragePattern::SpiralOut})
    EXPECT_EQ(parseCoveragePattern(toString(p)), p);
  EXPECT_THROW((void)parseCoveragePattern("zigzag"), UnknownNameError);
}

}  // namespace
}  // namespace swarmplan
