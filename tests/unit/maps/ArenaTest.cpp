#include "swarmplan/maps/Arena.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {
namespace {

TEST(Arena, PresetsMatchTheRules) {
  const ArenaPreset& prelim = arenaPreset("swarmathon-prelim");
  EXPECT_DOUBLE_EQ(prelim.arena.side, 15.0);
  EXPECT_EQ(prelim.rovers, 3);
  EXPECT_DOUBLE_EQ(prelim.minutes, 30.0);
  const ArenaPreset& final_ = arenaPreset("swarmathon-final");
  EXPECT_DOUBLE_EQ(final_.arena.side, 22.0);
  EXPECT_EQ(final_.rovers, 6);
  EXPECT_GT(arenaPreset("swarmathon-prelim-rocks").arena.rocks, 0);
  EXPECT_EQ(arenaPresets().size(), 3u);
}

TEST(Arena, UnknownPresetListsTheKnownOnes) {
  try {
    (void)arenaPreset("swarmathon-prelm");
    FAIL() << "no exception";
  } catch (const UnknownNameError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("swarmathon-prelm"), std::string::npos);
    for (const ArenaPreset& p : arenaPresets()) EXPECT_NE(msg.find(p.name), std::string::npos);
  }
}

TEST(Arena, StartPosesOfTheRulesFaceTheCentre) {
  const std::vector<Pose2> poses = swarmathonStartPoses(8);
  ASSERT_EQ(poses.size(), 8u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(poses[i].position.norm(), 1.308, 1e-12);
  for (int i = 4; i < 8; ++i) {
    EXPECT_NEAR(std::abs(poses[i].position.x()), 1.072, 1e-12);
    EXPECT_NEAR(std::abs(poses[i].position.y()), 1.072, 1e-12);
  }
  EXPECT_NEAR(poses[0].position.x(), -1.308, 1e-12);  // W first
  for (const Pose2& p : poses) {
    const Vec2 heading(std::cos(p.yaw), std::sin(p.yaw));
    EXPECT_NEAR(heading.dot(-p.position.normalized()), 1.0, 1e-12);
  }
  EXPECT_TRUE(swarmathonStartPoses(0).empty());
}

TEST(Arena, ManyStartPosesAreDistinctAndSpaced) {
  StartPoseParams params;
  const std::vector<Pose2> poses = swarmathonStartPoses(60, params);
  ASSERT_EQ(poses.size(), 60u);
  for (std::size_t i = 0; i < poses.size(); ++i)
    for (std::size_t j = i + 1; j < poses.size(); ++j)
      EXPECT_GT((poses[i].position - poses[j].position).norm(), 0.5 * params.ringSpacing)
          << i << " " << j;
}

TEST(Arena, PlainArenaIsTheWalledSquare) {
  ArenaParams params;
  const Field f = buildArena(params, 1, "plain");
  EXPECT_EQ(f.name(), "plain");
  EXPECT_NEAR(f.area(), 225.0, 1e-9);
  EXPECT_TRUE(f.holes().empty());
  EXPECT_NEAR(f.zone().side, 1.0, 1e-12);
  EXPECT_TRUE(f.zone().centre.isZero());
}

TEST(Arena, RocksKeepEveryClearance) {
  ArenaParams params;
  params.rocks = 10;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Field f = buildArena(params, seed);
    ASSERT_EQ(f.holes().size(), 10u);
    const std::vector<Pose2> starts = swarmathonStartPoses(params.startPoseCount, params.start);
    for (std::size_t i = 0; i < f.holes().size(); ++i) {
      const Ring& rock = f.holes()[i];
      const double a = std::abs(signedArea(rock));
      EXPECT_GE(a, 0.9 * kPi * std::pow(0.5 * params.rockMinDiameter, 2));
      EXPECT_LE(a, kPi * std::pow(0.5 * params.rockMaxDiameter, 2));
      for (const Vec2& v : rock) {
        EXPECT_GE(distanceToBoundary(f.outer(), v), params.rockWallClearance - 1e-9);
        const Vec2 q = (v.cwiseAbs() - Vec2::Constant(0.5 * params.zoneSide)).cwiseMax(0.0);
        EXPECT_GE(q.norm(), params.rockZoneClearance - 1e-9);
        for (const Pose2& s : starts)
          EXPECT_GE((v - s.position).norm(), params.rockStartClearance - 1e-9);
        for (std::size_t j = 0; j < f.holes().size(); ++j)
          if (j != i) {
            EXPECT_GE(distanceToBoundary(f.holes()[j], v), params.rockRockClearance - 1e-9);
          }
      }
    }
  }
}

TEST(Arena, RocksAreDeterministicPerSeedAndVaryAcrossSeeds) {
  ArenaParams params;
  params.rocks = 6;
  const Field a = buildArena(params, 42);
  const Field b = buildArena(params, 42);
  const Field c = buildArena(params, 43);
  ASSERT_EQ(a.holes().size(), b.holes().size());
  for (std::size_t i = 0; i < a.holes().size(); ++i) EXPECT_EQ(a.holes()[i], b.holes()[i]);
  EXPECT_NE(a.holes()[0], c.holes()[0]);
}

TEST(Arena, ImpossibleRocksThrow) {
  ArenaParams params;
  params.side = 4.0;
  params.rocks = 40;
  try {
    (void)buildArena(params, 1, "tiny");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot place rock"), std::string::npos) << e.what();
  }
  ArenaParams bad;
  bad.rockMinDiameter = 0.6;
  bad.rockMaxDiameter = 0.4;
  EXPECT_THROW((void)buildArena(bad, 1), InputError);
}

TEST(Arena, DescribeBindsNamedRangedParameters) {
  ArenaParams params;
  ParameterTable t;
  params.describe(t, "arena.");
  t.set("arena.side", "20");
  t.set("arena.start.axis_radius", "1.5");
  t.set("arena.rocks", "3");
  EXPECT_DOUBLE_EQ(params.side, 20.0);
  EXPECT_DOUBLE_EQ(params.start.axisRadius, 1.5);
  EXPECT_EQ(params.rocks, 3);
  EXPECT_THROW(t.set("arena.rocks", "-1"), InputError);
  EXPECT_THROW(t.set("arena.side", "0"), InputError);
}

}  // namespace
}  // namespace swarmplan
