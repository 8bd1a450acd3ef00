// Test support for the partition tests: seeded random fields (star-shaped outer rings with a
// few disjoint convex holes) and independent geometric checks in doubles.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan::test {
namespace {

/// Star-shaped outer ring about the origin (radius in [0.6 R, R]) with up to `maxHoles`
/// convex holes that keep clear of each other, of the wall and of the 1 m zone at the origin.
Field randomField(std::uint64_t seed, int vertices = 24, int maxHoles = 4, double radius = 10.0) {
  Rng rng(seed, RngCategory::Layout, 0);
  std::vector<double> steps;
  double sum = 0.0;
  for (int i = 0; i < vertices; ++i) {
    steps.push_back(rng.uniform(0.5, 1.5));
    sum += steps.back();
  }
  PolygonWithHoles region;
  double angle = rng.uniform(0.0, 2.0 * kPi);
  for (int i = 0; i < vertices; ++i) {
    const double r = rng.uniform(0.6 * radius, radius);
    region.outer.emplace_back(r * std::cos(angle), r * std::sin(angle));
    angle += 2.0 * kPi * steps[static_cast<std::size_t>(i)] / sum;
  }
  struct Disc {
    Vec2 c;
    double r;
  };
  std::vector<Disc> discs;
  const int wanted = static_cast<int>(rng.below(static_cast<std::uint64_t>(maxHoles + 1)));
  for (int attempt = 0; attempt < 200 && static_cast<int>(discs.size()) < wanted; ++attempt) {
    const double r = rng.uniform(0.04, 0.12) * radius;
    const double d = rng.uniform(0.15 * radius + r, 0.45 * radius - r);
    const double a = rng.uniform(0.0, 2.0 * kPi);
    const Disc disc{Vec2(d * std::cos(a), d * std::sin(a)), r};
    if (d - r < 1.5) continue;
    bool clear = true;
    for (const Disc& o : discs) clear = clear && (o.c - disc.c).norm() > o.r + disc.r + 0.3;
    if (!clear) continue;
    discs.push_back(disc);
    const int sides = 3 + static_cast<int>(rng.below(6));
    region.holes.push_back(regularPolygon(disc.c, r, sides, rng.uniform(0.0, kPi)));
  }
  return Field::create("random-" + std::to_string(seed), region, CollectionZone{{0.0, 0.0}, 1.0});
}

Field squareField(double side, std::vector<Ring> holes = {}) {
  PolygonWithHoles region{squareRing({0.0, 0.0}, side), std::move(holes)};
  return Field::create("square", region, CollectionZone{{0.0, 0.0}, 1.0});
}

double partArea(const Part& part) {
  double a = 0.0;
  for (const PolygonWithHoles& p : part.pieces) a += area(p);
  return a;
}

bool partContains(const Part& part, const Vec2& p) {
  return std::any_of(part.pieces.begin(), part.pieces.end(),
                     [&](const PolygonWithHoles& piece) { return contains(piece, p); });
}

double partBoundaryDistance(const Part& part, const Vec2& p) {
  double d = 1e300;
  for (const PolygonWithHoles& piece : part.pieces) d = std::min(d, distanceToBoundary(piece, p));
  return d;
}

double distanceToPart(const Part& part, const Vec2& p) {
  return partContains(part, p) ? 0.0 : partBoundaryDistance(part, p);
}

/// Largest relative deviation of the part areas from their mean.
double areaSpread(const std::vector<Part>& parts) {
  double total = 0.0;
  for (const Part& p : parts) total += partArea(p);
  const double mean = total / static_cast<double>(parts.size());
  double worst = 0.0;
  for (const Part& p : parts) worst = std::max(worst, std::abs(partArea(p) - mean) / mean);
  return worst;
}

/// Counts sample points (away from every boundary by `margin`) of the field's free area that
/// lie in no part or in several parts: both must be zero for a partition.
struct CoverCount {
  int samples = 0;
  int uncovered = 0;
  int overlapped = 0;
};

template <typename InFree>
CoverCount sampleCover(const Box2& box, const std::vector<Part>& parts, InFree inFree,
                       std::uint64_t seed, int count = 1500, double margin = 1e-7) {
  Rng rng(seed, RngCategory::Layout, 99);
  CoverCount c;
  for (int i = 0; i < count; ++i) {
    const Vec2 p(rng.uniform(box.min.x(), box.max.x()), rng.uniform(box.min.y(), box.max.y()));
    bool nearEdge = false;
    for (const Part& part : parts) nearEdge = nearEdge || partBoundaryDistance(part, p) < margin;
    if (nearEdge || !inFree(p)) continue;
    ++c.samples;
    int hits = 0;
    for (const Part& part : parts) hits += partContains(part, p) ? 1 : 0;
    if (hits == 0) ++c.uncovered;
    if (hits > 1) ++c.overlapped;
  }
  return c;
}

}  // namespace
}  // namespace swarmplan::test

#include <gtest/gtest.h>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/coverage/Coverage.hpp"

namespace swarmplan::test {
namespace {

constexpr std::uint64_t kFields = 10;

void expectSound(const PartitionPlan& plan, int n) {
  ASSERT_EQ(plan.parts.size(), static_cast<std::size_t>(n));
  EXPECT_TRUE(plan.certificate.disjoint);
  EXPECT_LT(plan.certificate.unionRelativeError, 1e-9);
  std::vector<int> rovers;
  for (const Part& p : plan.parts) {
    EXPECT_FALSE(p.pieces.empty());
    EXPECT_NEAR(p.area, partArea(p), 1e-9 * p.area);
    rovers.push_back(p.rover);
  }
  std::sort(rovers.begin(), rovers.end());
  for (int i = 0; i < n; ++i) EXPECT_EQ(rovers[static_cast<std::size_t>(i)], i);
}

TEST(PartitionStrips, EqualAreasDisjointExactUnionOnRandomFields) {
  for (std::uint64_t seed = 1; seed <= kFields; ++seed) {
    const Field field = randomField(seed);
    for (int n : {1, 2, 3, 5, 8}) {
      PartitionOptions options;
      options.method = PartitionMethod::Strips;
      if (seed % 2 == 0) options.heading = 0.3 * static_cast<double>(seed);
      const PartitionPlan plan = partitionField(field, n, options);
      SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n));
      expectSound(plan, n);
      EXPECT_LT(areaSpread(plan.parts), 1e-9);
      EXPECT_LT(plan.certificate.areaImbalancePercent, 1e-7);
      double total = 0.0;
      for (const Part& p : plan.parts) total += partArea(p);
      EXPECT_NEAR(total, field.area(), 1e-9 * field.area());
      const CoverCount c = sampleCover(
          field.bounds(), plan.parts, [&](const Vec2& p) { return field.contains(p); }, seed, 600);
      EXPECT_GT(c.samples, 300);
      EXPECT_EQ(c.uncovered, 0);
      EXPECT_EQ(c.overlapped, 0);
    }
  }
}

TEST(PartitionStrips, PartsAreOrderedSlabsAtTheGivenHeading) {
  const Field field = randomField(42, 30, 4);
  const double heading = 0.7;
  PartitionOptions options;
  options.method = PartitionMethod::Strips;
  options.heading = heading;
  const PartitionPlan plan = partitionField(field, 6, options);
  const Vec2 normal(-std::sin(heading), std::cos(heading));
  double previousMax = -1e300;
  for (const Part& part : plan.parts) {
    double lo = 1e300, hi = -1e300;
    for (const auto& piece : part.pieces)
      for (const Vec2& v : piece.outer) {
        lo = std::min(lo, normal.dot(v));
        hi = std::max(hi, normal.dot(v));
      }
    EXPECT_GE(lo, previousMax - 1e-9);  // each part starts where the previous one ended
    previousMax = hi;
  }
}

TEST(PartitionStrips, FewestTurnsHeadingRunsAlongTheLongSide) {
  // 20 m x 4 m, rotated by 30 degrees: strips along the long side need far fewer turns.
  const double a = kPi / 6.0;
  Ring ring;
  for (const Vec2& v : {Vec2(-10, -2), Vec2(10, -2), Vec2(10, 2), Vec2(-10, 2)})
    ring.emplace_back(std::cos(a) * v.x() - std::sin(a) * v.y(),
                      std::sin(a) * v.x() + std::cos(a) * v.y());
  const Field field = Field::create("long", {ring, {}}, CollectionZone{{0, 0}, 1.0});
  PartitionOptions options;
  options.method = PartitionMethod::Strips;
  const PartitionPlan plan = partitionField(field, 2, options);
  expectSound(plan, 2);
  const Vec2 along(std::cos(a), std::sin(a));
  for (const Part& part : plan.parts) {
    double lo = 1e300, hi = -1e300;
    for (const Vec2& v : part.pieces.front().outer) {
      lo = std::min(lo, along.dot(v));
      hi = std::max(hi, along.dot(v));
    }
    EXPECT_NEAR(hi - lo, 20.0, 1e-6);  // each strip spans the full length
    EXPECT_NEAR(part.area, 40.0, 1e-8);
  }
}

TEST(PartitionSectors, EqualAreasAndEveryPartTouchesHome) {
  for (std::uint64_t seed = 1; seed <= kFields; ++seed) {
    const Field field = randomField(seed + 100);
    for (int n : {1, 2, 3, 4, 7}) {
      PartitionOptions options;
      options.method = PartitionMethod::Sectors;
      const PartitionPlan plan = partitionField(field, n, options);
      SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n));
      expectSound(plan, n);
      EXPECT_LT(areaSpread(plan.parts), 1e-9);
      for (const Part& p : plan.parts) EXPECT_LT(distanceToPart(p, field.zone().centre), 1e-9);
      const CoverCount c = sampleCover(
          field.bounds(), plan.parts, [&](const Vec2& p) { return field.contains(p); }, seed, 600);
      EXPECT_EQ(c.uncovered, 0);
      EXPECT_EQ(c.overlapped, 0);
    }
  }
}

TEST(PartitionSectors, ConvexFieldGivesConnectedConvexWedgesForSmallN) {
  const Field field = squareField(15.0);
  PartitionOptions options;
  options.method = PartitionMethod::Sectors;
  const PartitionPlan plan = partitionField(field, 4, options);
  expectSound(plan, 4);
  EXPECT_TRUE(plan.certificate.allConnected);
  EXPECT_TRUE(plan.certificate.allConvex);
  for (const Part& p : plan.parts) EXPECT_NEAR(p.area, 225.0 / 4.0, 1e-9);
}

// The work imbalance bound documented in docs/PARTITION.md for `balanced`.
constexpr double kBalancedWorkImbalancePercent = 5.0;

TEST(PartitionBalanced, ConnectedPartsOfSimilarWorkOnFieldsWithHoles) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Field field = randomField(seed + 200, 20, 4);
    for (int n : {2, 3, 5}) {
      PartitionOptions options;
      options.method = PartitionMethod::Balanced;
      const PartitionPlan plan = partitionField(field, n, options);
      SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n));
      expectSound(plan, n);
      EXPECT_TRUE(plan.certificate.allConnected);
      EXPECT_LT(plan.certificate.workImbalancePercent, kBalancedWorkImbalancePercent);
      // work as documented: area / swath + 2 x distance from home to the part
      for (const Part& p : plan.parts)
        EXPECT_NEAR(p.work,
                    partArea(p) / options.swathWidth + 2.0 * distanceToPart(p, field.zone().centre),
                    1e-6 * p.work);
    }
  }
}

TEST(PartitionBalanced, IsDeterministic) {
  const Field field = randomField(7, 20, 3);
  PartitionOptions options;
  options.method = PartitionMethod::Balanced;
  const PartitionPlan a = partitionField(field, 4, options);
  const PartitionPlan b = partitionField(field, 4, options);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    ASSERT_EQ(a.parts[i].pieces.size(), b.parts[i].pieces.size());
    EXPECT_EQ(a.parts[i].pieces.front().outer, b.parts[i].pieces.front().outer);
  }
}

TEST(PartitionAssignment, RoversGoToPartsWithLeastTotalTravel) {
  const Field field = randomField(5, 24, 2);
  PartitionOptions options;
  options.method = PartitionMethod::Sectors;
  Rng rng(5, RngCategory::Layout, 7);
  for (int i = 0; i < 4; ++i) {
    const double a = rng.uniform(0.0, 2.0 * kPi);
    options.starts.push_back({Vec2(5.0 * std::cos(a), 5.0 * std::sin(a)), 0.0});
  }
  const PartitionPlan plan = partitionField(field, 4, options);
  expectSound(plan, 4);
  double chosen = 0.0;
  for (const Part& p : plan.parts)
    chosen += distanceToPart(p, options.starts[static_cast<std::size_t>(p.rover)].position);
  std::vector<int> perm{0, 1, 2, 3};
  double best = 1e300;
  do {
    double total = 0.0;
    for (int k = 0; k < 4; ++k)
      total += distanceToPart(
          plan.parts[static_cast<std::size_t>(k)],
          options.starts[static_cast<std::size_t>(perm[static_cast<std::size_t>(k)])].position);
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_NEAR(chosen, best, 1e-9);
}

TEST(PartitionInput, RejectsImpossibleCounts) {
  const Field field = squareField(15.0);
  PartitionOptions options;
  EXPECT_THROW((void)partitionField(field, 0, options), InputError);
  try {
    (void)partitionField(field, 100000, options);
    ADD_FAILURE() << "no error for 100000 rovers";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("100000"), std::string::npos) << what;
    EXPECT_NE(what.find("225"), std::string::npos) << what;
    EXPECT_NE(what.find("too many"), std::string::npos) << what;
  }
  options.swathWidth = 0.0;
  EXPECT_THROW((void)partitionField(field, 3, options), InputError);
  options.swathWidth = 0.5;
  options.starts.resize(2);
  EXPECT_THROW((void)partitionField(field, 3, options), InputError);
  EXPECT_THROW((void)parsePartitionMethod("spiral"), UnknownNameError);
  for (PartitionMethod m :
       {PartitionMethod::Strips, PartitionMethod::Sectors, PartitionMethod::Balanced})
    EXPECT_EQ(parsePartitionMethod(toString(m)), m);
}

TEST(Repartition, CoversExactlyTheFieldMinusWhatWasSwept) {
  const Field field = squareField(15.0, {squareRing({4.0, 4.0}, 2.0)});
  SweptArea swept;
  swept.polygons.push_back({Ring{{-7.5, -7.5}, {-2.0, -7.5}, {-2.0, -2.0}, {-7.5, -2.0}}, {}});
  swept.paths.push_back({{1.0, -6.0}, {6.5, -6.0}, {6.5, -4.0}, {1.0, -4.0}});
  swept.pathWidth = 0.5;
  const std::vector<Pose2> rovers{{{-5, 5}, 0}, {{5, -1}, 0}, {{0, 6}, 0}};
  for (PartitionMethod method :
       {PartitionMethod::Strips, PartitionMethod::Sectors, PartitionMethod::Balanced}) {
    PartitionOptions options;
    options.method = method;
    const PartitionPlan plan = repartition(field, swept, rovers, options);
    SCOPED_TRACE(toString(method));
    expectSound(plan, 3);
    auto inSwept = [&](const Vec2& p, double shrink) {
      if (contains(swept.polygons[0], p)) return true;
      const auto& path = swept.paths[0];
      for (std::size_t i = 0; i + 1 < path.size(); ++i)
        if (distanceToSegment(p, path[i], path[i + 1]) < shrink * swept.pathWidth / 2) return true;
      return false;
    };
    // clear of the swept area: covered exactly once; well inside it: not covered
    const CoverCount c = sampleCover(
        field.bounds(), plan.parts,
        [&](const Vec2& p) { return field.contains(p) && !inSwept(p, 1.05); }, 3, 1200);
    EXPECT_GT(c.samples, 600);
    EXPECT_EQ(c.uncovered, 0);
    EXPECT_EQ(c.overlapped, 0);
    Rng rng(3, RngCategory::Layout, 11);
    for (int i = 0; i < 1000; ++i) {
      const Vec2 p(rng.uniform(-7.5, 7.5), rng.uniform(-7.5, 7.5));
      if (!inSwept(p, 0.9) ||
          (contains(swept.polygons[0], p) && distanceToBoundary(swept.polygons[0], p) < 1e-7))
        continue;
      for (const Part& part : plan.parts) EXPECT_FALSE(partContains(part, p));
    }
    double total = 0.0;
    for (const Part& p : plan.parts) total += partArea(p);
    const double sweptSquare = 5.5 * 5.5;
    const double pathArea = (5.5 + 2.0 + 5.5) * 0.5;  // lengths x width, discs only at ends
    EXPECT_NEAR(total, field.area() - sweptSquare - pathArea, 0.3);
    EXPECT_LT(total, field.area() - sweptSquare - pathArea + 0.01);
  }
}

TEST(Repartition, SweptPathAtAnOddAngleLeavesNoSlivers) {
  // A lawnmower path at 20 degrees: at its turns the buffer must cover the whole disc about
  // each vertex, or slivers between the segment rectangles stay "unswept" and fall to parts.
  const Field field = squareField(15.0);
  SweptArea swept;
  swept.pathWidth = 0.5;
  const double c = std::cos(0.35), s = std::sin(0.35);
  std::vector<Vec2> path;
  for (int k = 0; k < 6; ++k) {
    const double v = -5.0 + 0.5 * k;
    const Vec2 a(-4.0, v), b(4.0, v);
    const Vec2 first = k % 2 == 0 ? a : b, second = k % 2 == 0 ? b : a;
    path.emplace_back(c * first.x() - s * first.y(), s * first.x() + c * first.y());
    path.emplace_back(c * second.x() - s * second.y(), s * second.x() + c * second.y());
  }
  swept.paths.push_back(path);
  PartitionOptions options;
  options.method = PartitionMethod::Strips;
  options.heading = 0.0;
  const PartitionPlan plan = repartition(field, swept, {Pose2{}}, options);
  expectSound(plan, 1);
  ASSERT_EQ(plan.parts.size(), 1u);
  EXPECT_EQ(plan.parts[0].pieces.size(), 1u);
  for (const PolygonWithHoles& piece : plan.parts[0].pieces) EXPECT_GT(area(piece), 1.0);
  // What is left must be plannable: a hairline piece is a degenerate ring to coverage.
  EXPECT_NO_THROW((void)planCoverage(plan.parts[0].pieces, CoverageOptions{}));
}

TEST(Repartition, LawnmowerSweptAtAnyAngleLeavesPlannableParts) {
  // Swaths one width apart abut only in exact arithmetic: the remainder of a swept lawnmower
  // must have no hairline slivers, spikes or near-coincident vertices, at any heading.
  const Field field = squareField(15.0);
  for (double angle : {0.05, 0.127, 0.204, 0.281, 0.358, 0.435, 0.512, 0.666, 0.82, 1.2, 2.3}) {
    SCOPED_TRACE("angle " + std::to_string(angle));
    SweptArea swept;
    swept.pathWidth = 0.5;
    const double c = std::cos(angle), s = std::sin(angle);
    std::vector<Vec2> path;
    for (int k = 0; k < 8; ++k) {
      const double v = -5.0 + 0.5 * k;
      const Vec2 a(-4.0, v), b(4.0, v);
      for (const Vec2& q : {k % 2 == 0 ? a : b, k % 2 == 0 ? b : a})
        path.emplace_back(c * q.x() - s * q.y(), s * q.x() + c * q.y());
    }
    swept.paths.push_back(path);
    for (PartitionMethod m :
         {PartitionMethod::Strips, PartitionMethod::Sectors, PartitionMethod::Balanced}) {
      SCOPED_TRACE(toString(m));
      PartitionOptions options;
      options.method = m;
      const PartitionPlan plan = repartition(field, swept, {Pose2{}, Pose2{}, Pose2{}}, options);
      expectSound(plan, 3);
      for (const Part& part : plan.parts) {
        for (const PolygonWithHoles& piece : part.pieces) EXPECT_GT(area(piece), 1e-3);
        EXPECT_NO_THROW((void)planCoverage(part.pieces, CoverageOptions{}));
      }
    }
  }
}

TEST(Repartition, NothingLeftGivesNoParts) {
  const Field field = squareField(4.0);
  SweptArea swept;
  swept.polygons.push_back({squareRing({0, 0}, 5.0), {}});
  const PartitionPlan plan = repartition(field, swept, {Pose2{}}, PartitionOptions{});
  EXPECT_TRUE(plan.parts.empty());
  EXPECT_EQ(plan.certificate.unionRelativeError, 0.0);
}

TEST(Repartition, DisconnectedRemainderStillPartitionsExactly) {
  const Field field = squareField(15.0);
  SweptArea swept;  // a wall of swept area cuts the field in two
  swept.polygons.push_back({Ring{{-8, -1}, {8, -1}, {8, 1}, {-8, 1}}, {}});
  PartitionOptions options;
  options.method = PartitionMethod::Balanced;
  const PartitionPlan plan =
      repartition(field, swept, {Pose2{}, Pose2{}, Pose2{}, Pose2{}}, options);
  expectSound(plan, 4);
  double total = 0.0;
  for (const Part& p : plan.parts) total += partArea(p);
  EXPECT_NEAR(total, 225.0 - 30.0, 1e-9);
}

TEST(RelayLayout, BandAndSidesCoverTheFieldForAnyN) {
  const Field field = randomField(9, 24, 3);
  for (int n : {1, 2, 3, 4, 6, 7}) {
    SCOPED_TRACE("n " + std::to_string(n));
    const RelayLayout layout = relayLayout(field, n, RelayOptions{});
    EXPECT_EQ(layout.searchRovers + layout.dropoffRovers, n);
    EXPECT_TRUE(contains(layout.band, field.zone().centre));
    double total = 0.0;
    for (const Part& p : layout.searchParts) total += partArea(p);
    if (n == 1) {
      EXPECT_EQ(layout.dropoffRovers, 0);
      EXPECT_TRUE(layout.bandParts.empty());
      ASSERT_EQ(layout.searchParts.size(), 1u);
      EXPECT_NEAR(total, field.area(), 1e-9 * field.area());
      continue;
    }
    EXPECT_GE(layout.dropoffRovers, 1);
    EXPECT_EQ(static_cast<int>(layout.bandParts.size()), layout.dropoffRovers);
    double bandTotal = 0.0;
    for (const Part& p : layout.bandParts) {
      bandTotal += partArea(p);
      EXPECT_LT(distanceToPart(p, field.zone().centre), 1e-9);  // every drop-off part touches home
    }
    EXPECT_NEAR(bandTotal, area(layout.band), 1e-9 * field.area());
    EXPECT_NEAR(total + bandTotal, field.area(), 1e-9 * field.area());
    // all parts together: a partition of the field
    std::vector<Part> all = layout.searchParts;
    all.insert(all.end(), layout.bandParts.begin(), layout.bandParts.end());
    const CoverCount c = sampleCover(
        field.bounds(), all, [&](const Vec2& p) { return field.contains(p); }, 9, 800);
    EXPECT_EQ(c.uncovered, 0);
    EXPECT_EQ(c.overlapped, 0);
    // search parts never reach into the band's slab around home
    for (const Part& p : layout.searchParts) EXPECT_FALSE(partContains(p, field.zone().centre));
  }
  EXPECT_THROW((void)relayLayout(field, 3, RelayOptions{1.0 / 3.0, 3, {}}), InputError);
  EXPECT_THROW((void)relayLayout(field, 3, RelayOptions{1.5, 0, {}}), InputError);
}

TEST(RelayLayout, SplitBandGivesEqualAreasThatSumToTheBand) {
  const Field field = squareField(15.0, {squareRing({-4.0, 3.0}, 1.5)});
  const RelayLayout layout = relayLayout(field, 6, RelayOptions{});
  for (int k : {1, 2, 3, 5}) {
    const std::vector<Part> parts = splitBand(field, layout.band, k);
    ASSERT_EQ(parts.size(), static_cast<std::size_t>(k));
    EXPECT_LT(areaSpread(parts), 1e-9);
    double total = 0.0;
    for (const Part& p : parts) total += partArea(p);
    EXPECT_NEAR(total, area(layout.band), 1e-9 * area(layout.band));
  }
  EXPECT_TRUE(splitBand(field, layout.band, 0).empty());
}

}  // namespace
}  // namespace swarmplan::test
