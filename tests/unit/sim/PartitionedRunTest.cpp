// The `partitioned` strategy in the simulator: on an empty field its rovers' true tracks sweep
// the region it is meant to sweep, and when a rover stops mid-run the others re-partition and
// sweep what it left.

#include <gtest/gtest.h>

#include "StrategyRunSupport.hpp"
#include "WorldTestSupport.hpp"
#include "swarmplan/planners/strategies/PartitionedStrategy.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

namespace swarmplan {
namespace {

using testing::StrategyRun;
using testing::SweepGrid;

constexpr double kSwath = 0.47;  // PartitionedParams defaults
constexpr double kInset = 0.5;
constexpr double kZoneClearance = 0.5;

// An empty 15 m prelim arena (no cubes to distract), ideal sensors.
Scenario emptyField(int rovers, double minutes) {
  Scenario s;
  s.strategy = "partitioned";
  s.rovers = rovers;
  s.minutes = minutes;
  s.distribution = "uniform";
  s.world.cubes.count = 0;
  applyWorldProfile(s, "ideal");
  return s;
}

// The region the strategy sweeps: at least `inset` from the walls, outside the zone grown by
// its clearance.
SweepGrid regionGrid(const Field& field) {
  const double keep = 0.5 * field.zone().side + kZoneClearance;
  return SweepGrid(field.bounds(), 0.1, [&](const Vec2& p) {
    return field.contains(p) && field.clearance(p) >= kInset &&
           (p - field.zone().centre).lpNorm<Eigen::Infinity>() >= keep;
  });
}

TEST(PartitionedRun, SweepsAnEmptyField) {
  const StrategyRegistry registry = builtinStrategies();
  StrategyRun run(emptyField(3, 12.0), registry);
  run.world().runUntil(SimTime{12.0 * 60.0});
  SweepGrid grid = regionGrid(run.knownField());
  ASSERT_GT(grid.insideCount(), 15000);  // ~190 m^2 at 0.1 m
  for (const auto& track : run.tracks()) grid.sweep(track, 0.5 * kSwath);
  const double share = grid.sweptShare();
  EXPECT_GE(share, 0.95) << "swept " << share;
  // Every rover re-planned at least once when the others finished (PartDone), and all three
  // hold the same record.
  const auto& a = run.strategy<PartitionedStrategy>(0);
  for (int r = 1; r < 3; ++r) {
    const auto& b = run.strategy<PartitionedStrategy>(r);
    ASSERT_GE(b.epochCount() + 1, a.epochCount());
    const int common = std::min(a.epochCount(), b.epochCount());
    EXPECT_GE(common, 2);
    for (int e = 0; e < common; ++e) {
      EXPECT_EQ(a.epoch(e).time, b.epoch(e).time) << "epoch " << e;
      EXPECT_TRUE(a.epoch(e).parts == b.epoch(e).parts) << "epoch " << e;
    }
  }
}

TEST(PartitionedRun, OthersSweepTheUnsweptPartOfAStoppedRover) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario s = emptyField(3, 18.0);
  constexpr double kFail = 90.0;
  s.failures = {RoverFailure{1, kFail}};
  StrategyRun run(s, registry);
  run.world().runUntil(SimTime{kFail});
  const std::vector<Vec2> before = run.tracks()[1];
  run.world().runUntil(SimTime{18.0 * 60.0});
  ASSERT_TRUE(run.world().rovers()[1].stopped);

  const auto& a = run.strategy<PartitionedStrategy>(0);
  const auto& c = run.strategy<PartitionedStrategy>(2);
  // A re-partition at the stopped rover's silence: its last pose (at most 1 s before the
  // failure) + the 5 s timeout; rover 1 has no part in it and the survivors agree on it.
  int silent = -1;
  for (int e = 1; e < a.epochCount(); ++e)
    if (!a.epoch(e).alive[1]) {
      silent = e;
      break;
    }
  ASSERT_GE(silent, 1);
  EXPECT_GE(a.epoch(silent).time, kFail - 1.0 + 5.0 - 1e-6);
  EXPECT_LE(a.epoch(silent).time, kFail + 5.0 + 1e-9);
  EXPECT_TRUE(a.epoch(silent).parts[1].empty());
  EXPECT_FALSE(a.epoch(silent).parts[0].empty());
  EXPECT_FALSE(a.epoch(silent).parts[2].empty());
  ASSERT_GT(c.epochCount(), silent);
  EXPECT_TRUE(a.epoch(silent).parts == c.epoch(silent).parts);

  // Rover 1's first part (its planned path, swath-wide) that it had not swept before it
  // stopped: the others sweep it. Points near the stopped rover itself cannot be reached.
  const Field& field = run.knownField();
  SweepGrid part = regionGrid(field);
  part.sweep(run.strategy<PartitionedStrategy>(1).epoch(0).path, 0.5 * kSwath);
  SweepGrid own = regionGrid(field);
  own.sweep(before, 0.5 * kSwath);
  SweepGrid others = regionGrid(field);
  others.sweep(run.tracks()[0], 0.5 * kSwath);
  others.sweep(run.tracks()[2], 0.5 * kSwath);
  const Vec2 wreck = run.world().rovers()[1].pose.position;
  auto leftOver = [&](const Vec2& p) {
    return part.swept(p) && !own.swept(p) && (p - wreck).norm() > 0.8;
  };
  const double unsweptShare = 1.0 - own.sweptShare([&](const Vec2& p) { return part.swept(p); });
  ASSERT_GT(unsweptShare, 0.5);  // it stopped early: most of its part was left
  const double share = others.sweptShare(leftOver);
  EXPECT_GE(share, 0.95) << "the others swept " << share << " of what rover 1 left";
}

}  // namespace
}  // namespace swarmplan
