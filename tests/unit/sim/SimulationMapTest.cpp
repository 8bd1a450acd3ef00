// runSimulation with the shared map and the coverage grid: coverage only grows and is sampled
// with the score; the map hears the rovers through the bus (loss applies to it as to a rover),
// applies each tick's updates in rover-id order, ends up holding exactly what it applied, and
// the same seed gives the same updates.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

Scenario rockyRound(std::uint64_t seed, double minutes = 3.0) {
  Scenario s = loadScenario("swarmathon-prelim-rocks");  // rocks make the sonars report obstacles
  s.seed = seed;
  s.minutes = minutes;
  return s;
}
/// Long enough that the rovers' sonars meet the rocks in most rounds (in three minutes, in
/// about half of them).
Scenario longRockyRound(std::uint64_t seed) {
  return rockyRound(seed, 10.0);
}

RunResult run(const Scenario& s) {
  RunOptions options;
  options.recordTrace = false;
  options.recordTracks = false;
  options.recordMapUpdates = true;
  options.scoreInterval = 5.0;
  return runSimulation(s, builtinStrategies(), options);
}

TEST(SimulationMap, CoverageGrowsMonotonicallyAndIsSampledWithTheScore) {
  const RunResult r = run(rockyRound(4));
  ASSERT_TRUE(r.coverageGrid.has_value());
  ASSERT_EQ(r.coverageOverTime.size(), r.collectedOverTime.size());
  for (std::size_t i = 0; i < r.coverageOverTime.size(); ++i) {
    EXPECT_DOUBLE_EQ(r.coverageOverTime[i].first, r.collectedOverTime[i].first);
    if (i > 0) {
      EXPECT_GE(r.coverageOverTime[i].second, r.coverageOverTime[i - 1].second) << i;
    }
  }
  EXPECT_DOUBLE_EQ(r.coverageOverTime.front().second, 0.0);  // t = 0: no frame yet
  EXPECT_DOUBLE_EQ(r.coverageOverTime.back().second, r.coverage);
  EXPECT_DOUBLE_EQ(r.coverage, r.coverageGrid->fraction());
  EXPECT_GT(r.coverage, 0.01);
  EXPECT_LT(r.coverage, 1.0);
  // Each camera frame adds its footprint (about 0.3 m^2, some 30 cells of 0.1 m): three rovers
  // at 10 Hz for 3 minutes.
  std::uint64_t total = 0;
  for (std::uint32_t c : r.coverageGrid->counts()) total += c;
  const double frames = 3.0 * 10.0 * 180.0;
  EXPECT_GT(static_cast<double>(total), 20.0 * frames);
  EXPECT_LT(static_cast<double>(total), 40.0 * frames);
}

TEST(SimulationMap, UpdatesArriveOncePerTickInRoverIdOrderAndAreReproducible) {
  const RunResult a = run(longRockyRound(6));
  ASSERT_TRUE(a.map);
  ASSERT_FALSE(a.mapUpdates.empty()) << "no rover met an obstacle: the test shows nothing";
  std::set<int> senders = {a.mapUpdates.front().from.value};
  for (std::size_t i = 1; i < a.mapUpdates.size(); ++i) {
    const MapUpdate& prev = a.mapUpdates[i - 1];
    const MapUpdate& u = a.mapUpdates[i];
    EXPECT_GE(u.batch, prev.batch);
    // Within a batch: the queued updates in rover-id order, then the cells that expired.
    if (u.batch == prev.batch && u.kind != MapUpdate::Kind::Expired) {
      EXPECT_NE(prev.kind, MapUpdate::Kind::Expired) << "update " << i;
      EXPECT_GE(u.from.value, prev.from.value) << "update " << i;
    }
    if (u.kind != MapUpdate::Kind::Expired) senders.insert(u.from.value);
  }
  EXPECT_GE(senders.size(), 2u);  // the order within a tick is then a real constraint
  EXPECT_EQ(a.map->batches(), static_cast<std::uint64_t>(std::llround(a.simSeconds / 0.1)));
  // The map holds exactly the cells of what it applied: obstacles in, free discs and expired
  // cells out, replayed in the order applied.
  std::set<std::pair<double, double>> applied, held;
  std::size_t obstacles = 0;
  for (const MapUpdate& u : a.mapUpdates) {
    ASSERT_NE(u.kind, MapUpdate::Kind::Visited);  // random-walk announces no visited points
    if (u.kind == MapUpdate::Kind::Obstacle) {
      const Vec2 c = a.map->cellCentre(u.point);
      applied.emplace(c.x(), c.y());
      ++obstacles;
    } else if (u.kind == MapUpdate::Kind::Free) {
      std::erase_if(applied, [&](const auto& c) {
        return (Vec2(c.first, c.second) - u.point).norm() <= u.radius;
      });
    } else {
      const Vec2 c = a.map->cellCentre(u.point);
      applied.erase({c.x(), c.y()});
    }
  }
  ASSERT_GT(obstacles, 0u) << "no echo became an obstacle: the test shows nothing";
  std::vector<Vec2> cells;
  a.map->obstacles(cells);
  for (const Vec2& p : cells) held.emplace(p.x(), p.y());
  EXPECT_EQ(applied, held);

  const RunResult b = run(longRockyRound(6));
  EXPECT_EQ(a.mapUpdates, b.mapUpdates);
  EXPECT_EQ(a.coverageOverTime, b.coverageOverTime);
  EXPECT_EQ(a.coverageGrid->counts(), b.coverageGrid->counts());
}

TEST(SimulationMap, TheMapListensThroughTheBusWithItsLossAndLatency) {
  Scenario lossy = rockyRound(6);
  lossy.world.bus.lossProbability = 1.0;
  const RunResult none = run(lossy);
  EXPECT_TRUE(none.mapUpdates.empty());
  EXPECT_EQ(none.map->obstacleCells(), 0u);

  Scenario late = rockyRound(6);
  late.world.bus.latency = 2.0;
  const RunResult a = run(rockyRound(6));
  const RunResult b = run(late);
  ASSERT_FALSE(a.mapUpdates.empty());
  ASSERT_FALSE(b.mapUpdates.empty());
  // Random-walk rovers read nothing from the bus, so the runs are otherwise the same and the
  // first message is the same. Like a rover, the map hears a message sent at t before the
  // first tick that starts at or after max(t + tick, t + latency): without latency after the
  // tick it was sent in, with 2 s latency 1.9 s (19 ticks) later than that.
  EXPECT_EQ(b.mapUpdates.front().point, a.mapUpdates.front().point);
  EXPECT_EQ(b.mapUpdates.front().batch, a.mapUpdates.front().batch + 19);
}

}  // namespace
}  // namespace swarmplan
