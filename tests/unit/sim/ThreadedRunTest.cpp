// runSimulation with threads (RunOptions::threads, TickPool): a run is the same for any number
// of threads, to the byte (trace, map updates, coverage counts, cubes, rovers' statistics),
// across strategies that listen to the swarm or not, the cameras and sonars of each profile,
// rocks, pushed cubes and failures; and the threads are really used (the pool's calls).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"
#include "swarmplan/sim/Simulation.hpp"
#include "swarmplan/sim/TickPool.hpp"

namespace swarmplan {
namespace {

struct Case {
  std::string preset, strategy, profile, distribution;
  std::vector<std::string> params;
};

// 300 rovers: three pieces of 100 (World's smallest) for three threads, and, on the ticks when
// the cameras capture (all at once), 300 footprints: three coverage bands of 100 (the smallest).
Scenario crowd(const Case& c, const StrategyRegistry& registry) {
  ScenarioOverrides o;
  o.strategy = c.strategy;
  o.profile = c.profile;
  o.distribution = c.distribution;
  o.rovers = 300;
  o.minutes = 1.0;
  o.seed = 5;
  o.failures = {RoverFailure{7, 20.0}, RoverFailure{200, 35.5}};
  o.params = c.params;
  return resolveScenario(readScenarioSource(c.preset), o, &registry);
}

RunResult run(const Scenario& s, const StrategyRegistry& registry, TickPool* pool) {
  RunOptions options;
  options.recordMapUpdates = true;
  options.pool = pool;
  return runSimulation(s, registry, options);
}

/// The first line where two texts differ ("" when they are the same), for a short message.
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool moreA = static_cast<bool>(std::getline(ia, la));
    const bool moreB = static_cast<bool>(std::getline(ib, lb));
    if (!moreA && !moreB) return "";
    if (moreA != moreB || la != lb)
      return "line " + std::to_string(line) + ": '" + la + "' against '" + lb + "'";
  }
}

void expectSameRun(const RunResult& a, const RunResult& b, const std::string& what) {
  EXPECT_EQ(firstDifference(a.trace, b.trace), "") << what;
  EXPECT_TRUE(a.mapUpdates == b.mapUpdates)
      << what << ": " << a.mapUpdates.size() << " against " << b.mapUpdates.size() << " updates";
  ASSERT_TRUE(a.coverageGrid && b.coverageGrid) << what;
  EXPECT_TRUE(a.coverageGrid->counts() == b.coverageGrid->counts()) << what;
  EXPECT_EQ(a.coverageOverTime, b.coverageOverTime) << what;
  EXPECT_EQ(a.collectedOverTime, b.collectedOverTime) << what;
  ASSERT_EQ(a.finalCubes.size(), b.finalCubes.size()) << what;
  for (std::size_t i = 0; i < a.finalCubes.size(); ++i) {
    EXPECT_EQ(a.finalCubes[i].position, b.finalCubes[i].position) << what << " cube " << i;
    EXPECT_EQ(a.finalCubes[i].state, b.finalCubes[i].state) << what << " cube " << i;
  }
  ASSERT_EQ(a.roverStats.size(), b.roverStats.size()) << what;
  for (std::size_t i = 0; i < a.roverStats.size(); ++i) {
    EXPECT_EQ(a.roverStats[i].distance, b.roverStats[i].distance) << what << " rover " << i;
    EXPECT_EQ(a.roverStats[i].pickups, b.roverStats[i].pickups) << what << " rover " << i;
    EXPECT_EQ(a.roverStats[i].relocations, b.roverStats[i].relocations) << what << " rover " << i;
  }
  EXPECT_EQ(a.contacts.rover, b.contacts.rover) << what;
  EXPECT_EQ(a.contacts.wall, b.contacts.wall) << what;
  EXPECT_EQ(a.contacts.rock, b.contacts.rock) << what;
  EXPECT_EQ(a.mapWriter.echoes, b.mapWriter.echoes) << what;
  EXPECT_EQ(a.mapWriter.recorded, b.mapWriter.recorded) << what;
}

TEST(ThreadedRun, AnyNumberOfThreadsGivesTheSameRun) {
  const StrategyRegistry registry = builtinStrategies();
  const std::vector<Case> cases = {
      // Not listening to the swarm, the competition's noise, cubes pushed into piles.
      {"swarmathon-final", "random-walk", "swarmathon", "power-law", {"arena.side=36"}},
      // The shared map's anthill, the physical profile's pinhole camera, a clustered field.
      {"swarmathon-final", "anthill", "physical", "clustered", {"arena.side=36"}},
      // Rocks, sonar rays instead of cones, switching-mode search, piles that strand rovers.
      {"swarmathon-prelim-rocks",
       "smss",
       "gazebo",
       "uniform",
       {"arena.side=36", "sonar.rays=5", "body.pile_stuck_probability=0.5"}},
  };
  for (const Case& c : cases) {
    const Scenario s = crowd(c, registry);
    const RunResult serial = run(s, registry, nullptr);
    ASSERT_GT(serial.collected + static_cast<int>(serial.mapUpdates.size()), 0) << c.strategy;
    for (const int threads : {2, 3}) {
      TickPool pool(threads);
      const RunResult shared = run(s, registry, &pool);
      const std::string what = c.strategy + " with " + std::to_string(threads) + " threads";
      expectSameRun(serial, shared, what);
      // Three per-rover phases a tick (sensing, integration, odometry) and the coverage bands
      // on the ticks with camera frames: more calls than three a tick.
      const double ticks = s.minutes * 60.0 / s.world.tick;
      EXPECT_GT(static_cast<double>(pool.runs()), 3.0 * ticks) << what;
    }
  }
}

TEST(ThreadedRun, AFewRoversKeepToOneThreadAndGiveTheSameRun) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario s = loadScenario("swarmathon-prelim");
  s.minutes = 2.0;
  s.seed = 3;
  const RunResult serial = run(s, registry, nullptr);
  TickPool pool(2);
  const RunResult shared = run(s, registry, &pool);
  expectSameRun(serial, shared, "3 rovers");
  EXPECT_EQ(pool.runs(), 0u);  // too few rovers and frames to share
}

TEST(ThreadedRun, AThreadCountOutsideOneTo256IsAnInputError) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario s = loadScenario("swarmathon-prelim");
  s.minutes = 0.1;
  RunOptions options;
  options.threads = 0;
  EXPECT_THROW((void)runSimulation(s, registry, options), InputError);
}

}  // namespace
}  // namespace swarmplan
