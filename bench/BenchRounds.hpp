#pragma once
// benchRounds: the loop of a benchmark whose iteration is one whole round (runSimulation, full
// pipeline), with the counters every such benchmark reports: the last round's collected cubes
// and simulated seconds per second of CPU (x_real_time). Shared by bench_world and
// bench_gazebo.

#include <benchmark/benchmark.h>

#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {

inline void benchRounds(benchmark::State& state, const Scenario& scenario,
                        const StrategyRegistry& registry, const RunOptions& options) {
  int collected = 0;
  for (auto _ : state) {
    const RunResult r = runSimulation(scenario, registry, options);
    collected = r.collected;
    benchmark::DoNotOptimize(r.collected);
  }
  state.counters["collected"] = collected;
  state.counters["x_real_time"] =
      benchmark::Counter(scenario.minutes * 60.0 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

}  // namespace swarmplan
