#include "swarmplan/sim/CubeLayout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {
namespace {

int pileCount(const CubePile& p) {
  return p.count > 0 ? p.count : p.rows * p.cols;
}

/// Checks every exclusion of SWARMATHON.md on a layout, and that the cubes are the piles'
/// grids (pitch, centring, row-major order).
void expectValidLayout(const CubeLayout& layout, const Field& field, const CubeLayoutParams& p,
                       const std::vector<Pose2>& starts) {
  int total = 0;
  for (const CubePile& pile : layout.piles) total += pileCount(pile);
  ASSERT_EQ(static_cast<int>(layout.cubes.size()), total);

  // Each pile's cubes sit on a pitch grid centred on the pile centre.
  std::vector<int> pileOf;
  std::size_t k = 0;
  for (std::size_t i = 0; i < layout.piles.size(); ++i) {
    const CubePile& pile = layout.piles[i];
    const int n = pileCount(pile);
    ASSERT_GE(pile.rows * pile.cols, n);
    ASSERT_GT(n, (pile.rows - 1) * pile.cols) << "a partial pile lacks at most part of a row";
    for (int j = 0; j < n; ++j, ++k) {
      const int r = j / pile.cols;
      const int c = j % pile.cols;
      const Vec2 expected = pile.centre + Vec2((c - 0.5 * (pile.cols - 1)) * p.pilePitch,
                                               (r - 0.5 * (pile.rows - 1)) * p.pilePitch);
      EXPECT_LT((layout.cubes[k] - expected).norm(), 1e-12);
      pileOf.push_back(static_cast<int>(i));
    }
  }

  const CollectionZone& zone = field.zone();
  for (const Vec2& q : layout.cubes) {
    EXPECT_TRUE(field.contains(q)) << q.transpose();
    EXPECT_GE(field.clearance(q), p.wallExclusion) << q.transpose();
    EXPECT_FALSE(zone.contains(q)) << q.transpose();
    EXPECT_GE((q - zone.centre).norm(), p.zoneClearance + p.cubeClearance) << q.transpose();
    for (const Pose2& s : starts)
      EXPECT_GE((q - s.position).norm(), p.roverClearance + p.cubeClearance) << q.transpose();
  }
  // Cubes of different piles keep two cube clearances apart.
  double minApart = 1e9;
  for (std::size_t i = 0; i < layout.cubes.size(); ++i)
    for (std::size_t j = i + 1; j < layout.cubes.size(); ++j)
      if (pileOf[i] != pileOf[j])
        minApart = std::min(minApart, (layout.cubes[i] - layout.cubes[j]).norm());
  if (layout.piles.size() > 1) {
    EXPECT_GE(minApart, 2.0 * p.cubeClearance);
  }
}

struct LayoutCase {
  Field field;
  std::vector<Pose2> starts;
  CubeLayoutParams params;
};

LayoutCase prelim(int rocks = 0, int rovers = 3) {
  ArenaParams a;
  a.rocks = rocks;
  a.startPoseCount = rovers;
  return {buildArena(a, 11, "prelim"), swarmathonStartPoses(rovers), CubeLayoutParams{}};
}

TEST(CubeLayout, DistributionNamesRoundTrip) {
  for (CubeDistribution d :
       {CubeDistribution::Uniform, CubeDistribution::Clustered, CubeDistribution::PowerLaw})
    EXPECT_EQ(parseDistribution(toString(d)), d);
  try {
    (void)parseDistribution("powerlaw");
    FAIL() << "no exception";
  } catch (const UnknownNameError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("powerlaw"), std::string::npos);
    EXPECT_NE(msg.find("power-law"), std::string::npos);
    EXPECT_NE(msg.find("clustered"), std::string::npos);
  }
}

TEST(CubeLayout, UniformPlaces256SinglesInsideTheMargin) {
  const LayoutCase s = prelim();
  const CubeLayout layout = placeCubes(s.field, CubeDistribution::Uniform, s.params, s.starts, 1);
  ASSERT_EQ(layout.cubes.size(), 256u);
  ASSERT_EQ(layout.piles.size(), 256u);
  for (const CubePile& p : layout.piles) EXPECT_EQ(pileCount(p), 1);
  const double d = 0.5 * 15.0 - s.params.placementMargin;
  for (const Vec2& q : layout.cubes) {
    EXPECT_LE(std::abs(q.x()), d);
    EXPECT_LE(std::abs(q.y()), d);
  }
  expectValidLayout(layout, s.field, s.params, s.starts);
}

TEST(CubeLayout, UniformIsStatisticallyUniform) {
  // Over 10 seeds: each quadrant holds a quarter, and |x| spreads over [0, d] with mean d/2
  // (the excluded disc around the zone is small enough to shift it by under 2%).
  const LayoutCase s = prelim();
  const double d = 0.5 * 15.0 - s.params.placementMargin;
  int quadrant[4] = {0, 0, 0, 0};
  double sumAbsX = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const Vec2& q :
         placeCubes(s.field, CubeDistribution::Uniform, s.params, s.starts, seed).cubes) {
      ++quadrant[(q.x() > 0 ? 1 : 0) + (q.y() > 0 ? 2 : 0)];
      sumAbsX += std::abs(q.x());
      ++n;
    }
  }
  ASSERT_EQ(n, 2560);
  // Binomial(2560, 1/4): sigma = 21.9; 4.5 sigma bounds.
  for (int c : quadrant) EXPECT_NEAR(c, 640, 100);
  // |x| ~ U(0, d): sigma of the mean = d / sqrt(12 n) = 0.039.
  EXPECT_NEAR(sumAbsX / n, 0.5 * d, 0.2);
}

TEST(CubeLayout, ClusteredPilesAreSquareGridsOfTheRightSize) {
  const LayoutCase s = prelim();
  const std::map<int, std::pair<int, int>> expected = {
      {256, {8, 8}}, {128, {8, 4}}, {64, {4, 4}}, {16, {2, 2}}};
  for (const auto& [count, shape] : expected) {
    CubeLayoutParams p = s.params;
    p.count = count;
    const CubeLayout layout = placeCubes(s.field, CubeDistribution::Clustered, p, s.starts, 3);
    ASSERT_EQ(layout.piles.size(), 4u) << count;
    EXPECT_EQ(static_cast<int>(layout.cubes.size()), count);
    for (const CubePile& pile : layout.piles) {
      EXPECT_EQ(pile.rows, shape.first) << count;
      EXPECT_EQ(pile.cols, shape.second) << count;
      EXPECT_EQ(pileCount(pile), count / 4);
    }
    expectValidLayout(layout, s.field, p, s.starts);
  }
}

TEST(CubeLayout, ClusteredSplitsAwkwardCountsIntoNearSquarePiles) {
  const LayoutCase s = prelim();
  for (int count : {30, 29, 7, 3, 1, 0}) {
    CubeLayoutParams p = s.params;
    p.count = count;
    const CubeLayout layout = placeCubes(s.field, CubeDistribution::Clustered, p, s.starts, 5);
    EXPECT_EQ(static_cast<int>(layout.cubes.size()), count);
    EXPECT_EQ(static_cast<int>(layout.piles.size()), std::min(count, 4));
    int biggest = 0, smallest = 1 << 30;
    for (const CubePile& pile : layout.piles) {
      biggest = std::max(biggest, pileCount(pile));
      smallest = std::min(smallest, pileCount(pile));
      EXPECT_LE(std::max(pile.rows, pile.cols), 2 * std::min(pile.rows, pile.cols));
    }
    if (!layout.piles.empty()) {
      EXPECT_LE(biggest - smallest, 1);
    }
    expectValidLayout(layout, s.field, p, s.starts);
  }
}

TEST(CubeLayout, PowerLawIsAlways85PilesOf256) {
  const LayoutCase s = prelim();
  CubeLayoutParams p = s.params;
  p.count = 64;  // ignored: the power law is fixed
  const CubeLayout layout = placeCubes(s.field, CubeDistribution::PowerLaw, p, s.starts, 7);
  ASSERT_EQ(layout.cubes.size(), 256u);
  ASSERT_EQ(layout.piles.size(), 85u);
  std::map<int, int> piles;
  for (const CubePile& pile : layout.piles) {
    EXPECT_EQ(pile.rows, pile.cols);
    ++piles[pileCount(pile)];
  }
  EXPECT_EQ(piles[64], 1);
  EXPECT_EQ(piles[16], 4);
  EXPECT_EQ(piles[4], 16);
  EXPECT_EQ(piles[1], 64);
  EXPECT_EQ(pileCount(layout.piles.front()), 64);  // big piles placed first
  expectValidLayout(layout, s.field, p, s.starts);
}

TEST(CubeLayout, RocksAndEightRoversAreRespected) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const LayoutCase s = prelim(6, 8);
    for (CubeDistribution d :
         {CubeDistribution::Uniform, CubeDistribution::Clustered, CubeDistribution::PowerLaw}) {
      const CubeLayout layout = placeCubes(s.field, d, s.params, s.starts, seed);
      expectValidLayout(layout, s.field, s.params, s.starts);
    }
  }
}

TEST(CubeLayout, CustomLShapedFieldKeepsCubesInTheFreeArea) {
  PolygonWithHoles region;
  region.outer = {Vec2(-2, -2), Vec2(10, -2), Vec2(10, 3), Vec2(3, 3), Vec2(3, 10), Vec2(-2, 10)};
  region.holes.push_back(squareRing(Vec2(6, 0.5), 1.0));
  const Field field = Field::create("ell", region, CollectionZone{}, "test");
  const std::vector<Pose2> starts = swarmathonStartPoses(3);
  CubeLayoutParams p;
  p.count = 200;
  for (CubeDistribution d :
       {CubeDistribution::Uniform, CubeDistribution::Clustered, CubeDistribution::PowerLaw}) {
    const CubeLayout layout = placeCubes(field, d, p, starts, 2);
    expectValidLayout(layout, field, p, starts);
    // Some cubes land in each arm of the L: the draw box covers the whole bounding box.
    const auto inArm = [&](auto pred) {
      return std::count_if(layout.cubes.begin(), layout.cubes.end(), pred);
    };
    if (d == CubeDistribution::Uniform) {
      EXPECT_GT(inArm([](const Vec2& q) { return q.x() > 3.5; }), 0);
      EXPECT_GT(inArm([](const Vec2& q) { return q.y() > 3.5; }), 0);
    }
  }
}

TEST(CubeLayout, DeterministicPerSeedAndDifferentAcrossSeeds) {
  const LayoutCase s = prelim(6);
  for (CubeDistribution d :
       {CubeDistribution::Uniform, CubeDistribution::Clustered, CubeDistribution::PowerLaw}) {
    const CubeLayout a = placeCubes(s.field, d, s.params, s.starts, 21);
    const CubeLayout b = placeCubes(s.field, d, s.params, s.starts, 21);
    const CubeLayout c = placeCubes(s.field, d, s.params, s.starts, 22);
    ASSERT_EQ(a.cubes.size(), b.cubes.size());
    for (std::size_t i = 0; i < a.cubes.size(); ++i) EXPECT_EQ(a.cubes[i], b.cubes[i]);
    ASSERT_EQ(a.cubes.size(), c.cubes.size());
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.cubes.size(); ++i) same += a.cubes[i] == c.cubes[i] ? 1 : 0;
    EXPECT_EQ(same, 0u) << toString(d);
  }
}

TEST(CubeLayout, ClearanceParametersAreHonoured) {
  const LayoutCase s = prelim();
  CubeLayoutParams p = s.params;
  p.wallExclusion = 2.0;
  p.zoneClearance = 2.0;
  p.roverClearance = 1.0;
  p.pilePitch = 0.2;
  const CubeLayout layout = placeCubes(s.field, CubeDistribution::PowerLaw, p, s.starts, 4);
  expectValidLayout(layout, s.field, p, s.starts);
  for (const Vec2& q : layout.cubes) EXPECT_GE(s.field.clearance(q), 2.0);
}

/// Every two piles keep the placer's clearance: their centres at least the sum of their
/// clearance radii (half the pile's diagonal plus a cube's clearance) apart, checked over all
/// pairs, whatever the field's size (the placer bins piles by position, coarser in big fields)
/// and however the pile sizes mix.
void expectPilesApart(const CubeLayout& layout, const CubeLayoutParams& p) {
  auto radius = [&](const CubePile& pile) {
    return 0.5 * p.pilePitch * std::hypot(pile.cols - 1.0, pile.rows - 1.0) + p.cubeClearance;
  };
  int violations = 0;
  for (std::size_t i = 0; i < layout.piles.size(); ++i)
    for (std::size_t j = i + 1; j < layout.piles.size(); ++j)
      if ((layout.piles[i].centre - layout.piles[j].centre).norm() <
          radius(layout.piles[i]) + radius(layout.piles[j]))
        ++violations;
  EXPECT_EQ(violations, 0) << "of " << layout.piles.size() << " piles";
}

TEST(CubeLayout, PilesKeepTheirClearanceAtAnyScale) {
  ArenaParams a;
  a.startPoseCount = 3;
  const std::vector<Pose2> starts = swarmathonStartPoses(3);
  {  // mixed pile sizes, the big ones wider than a bin: the prelim arena, power law, wide pitch
    const Field field = buildArena(a, 11, "prelim");
    CubeLayoutParams p;
    p.pilePitch = 0.3;
    for (std::uint64_t seed = 1; seed <= 5; ++seed)
      expectPilesApart(placeCubes(field, CubeDistribution::PowerLaw, p, starts, seed), p);
  }
  {  // dense singles: 1,500 cubes in 15 m
    const Field field = buildArena(a, 11, "prelim");
    CubeLayoutParams p;
    p.count = 1500;
    expectPilesApart(placeCubes(field, CubeDistribution::Uniform, p, starts, 7), p);
  }
  {  // a 600 m field, where a bin is 2.3 m: 6,000 singles and 60 piles of 25
    a.side = 600.0;
    const Field field = buildArena(a, 11, "big");
    CubeLayoutParams p;
    p.count = 6000;
    p.cubeClearance = 1.2;
    expectPilesApart(placeCubes(field, CubeDistribution::Uniform, p, starts, 8), p);
    p.count = 1500;
    p.clusters = 60;
    p.pilePitch = 1.0;
    expectPilesApart(placeCubes(field, CubeDistribution::Clustered, p, starts, 9), p);
  }
}

TEST(CubeLayout, TooCrowdedThrowsNamingCountAndField) {
  ArenaParams a;
  a.side = 4.0;
  const Field small = buildArena(a, 1, "closet");
  try {
    (void)placeCubes(small, CubeDistribution::Uniform, CubeLayoutParams{}, swarmathonStartPoses(3),
                     1);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cannot place 256 cubes in field closet"), std::string::npos) << msg;
    EXPECT_NE(msg.find("too crowded"), std::string::npos) << msg;
  }
  // A margin wider than the field leaves no room at all.
  CubeLayoutParams wide;
  wide.placementMargin = 10.0;
  wide.count = 1;
  EXPECT_THROW(
      (void)placeCubes(buildArena(ArenaParams{}, 1), CubeDistribution::Uniform, wide, {}, 1),
      InputError);
}

}  // namespace
}  // namespace swarmplan
