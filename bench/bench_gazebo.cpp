// The `gazebo` world profile's cost (docs/PERFORMANCE.md, docs/FIDELITY.md):
//   BM_GazeboPreliminaryRound/B: a full 30-minute, 3-rover swarmathon-prelim runSimulation
//     under `gazebo`, random-walk, B = 0 our behaviour, B = 1 `base-code`; no trace. The issue's
//     bound: under 0.1 s on one core.
//   BM_GazeboThousand100m: 1,000 rovers (the rules' start poses) in a 100 m field with 11,378
//     uniform cubes under `gazebo` (pinhole camera, nest mat of 216 tags, ray sonars), our
//     behaviour with random-walk; three iterations of 60 s; counter x_real_time (bound: >= 100).

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "BenchRounds.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/RandomWalkStrategy.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"
#include "swarmplan/sim/Simulation.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

namespace swarmplan {
namespace {

void BM_GazeboPreliminaryRound(benchmark::State& state) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario scenario;  // swarmathon-prelim: 15 m, 3 rovers, 30 min, power-law cubes
  applyWorldProfile(scenario, "gazebo");
  if (state.range(0) != 0) {
    scenario.controller = "base-code";
    scenario.strategyParams = {{"strategy.site_fidelity", "false"}};
  }
  RunOptions options;
  options.recordTrace = false;
  options.recordTracks = false;
  benchRounds(state, scenario, registry, options);
}
BENCHMARK(BM_GazeboPreliminaryRound)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_GazeboThousand100m(benchmark::State& state) {
  const int n = 1000;
  const double side = 100.0;
  const int cubeCount = static_cast<int>(std::lround(256.0 * side * side / (15.0 * 15.0)));
  const std::vector<Pose2> starts = swarmathonStartPoses(n);
  ArenaParams arena;
  arena.side = side;
  Field field = buildArena(arena, 1, "bench");
  Rng rng(11, RngCategory::Layout, 99);
  std::vector<Vec2> cubes;
  const double d = 0.5 * side - 0.6;
  while (static_cast<int>(cubes.size()) < cubeCount) {
    const Vec2 p(rng.uniform(-d, d), rng.uniform(-d, d));
    if (std::abs(p.x()) < 1.0 && std::abs(p.y()) < 1.0) continue;
    cubes.push_back(p);
  }
  WorldParams params;
  applyWorldProfile(params, "gazebo");
  World world(field, params, starts, cubes, 11);
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int i = 0; i < n; ++i) {
    StrategySetup setup;
    setup.id = RoverId{i};
    setup.swarmSize = n;
    setup.seed = 11;
    setup.field = &world.field();
    setup.start = starts[static_cast<std::size_t>(i)];
    controllers.push_back(std::make_unique<BehaviourController>(
        std::make_unique<RandomWalkStrategy>(setup, RandomWalkParams{}), BehaviourParams{},
        setup.start));
  }
  world.setControllers(std::move(controllers));
  const double simSeconds = 60.0;
  for (auto _ : state) world.runUntil(SimTime{world.now().seconds + simSeconds});
  state.counters["x_real_time"] = benchmark::Counter(
      simSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["collected"] = world.collected();
}
BENCHMARK(BM_GazeboThousand100m)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace swarmplan

BENCHMARK_MAIN();
