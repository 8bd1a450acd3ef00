// What users run: `swarmplan sim` end to end, in-process through the CLI itself
// (docs/PERFORMANCE.md): load the scenario, build the world and the controllers, run the round with
// the shared map, the map's writer, the coverage grid, path planning and the trace, then write
// summary.json, trace.csv, map.bt and coverage.json (no pictures: --picture is off by default).
//
//   BM_SimPipeline/N: N rovers of random-walk, the swarmathon noise, power-law cubes:
//     N = 3, 6, 20: the final arena (23.1 m), 10 minutes;
//     N = 100: a 50 m arena, 1,000 uniform cubes, 5 minutes;
//     N = 1000: a 100 m arena, 4,000 uniform cubes, 3 minutes.
//   BM_SimPipelineThreads/rovers:N/threads:T: the same with --threads T, timed by the wall
//   clock (a gain from threads is one of the wall's), the CPU column every thread's time.
//   BM_SimPipelineStrategy/K: 300 rovers of the K-th built-in strategy (its name is the
//   label), a 60 m arena, 1,000 uniform cubes, 2 minutes: the strategies that listen to the
//   swarm hear n^2 messages a pose period, and nothing of theirs may cost n more on top.
//   Counters: rover_steps_per_s (rovers x ticks per second), x_real_time, collected (of
//   the last iteration's summary.json) and obstacle_cells (the shared map's at the end).
//
// The world-only figures (no map, no trace, no CLI) are bench_world's; the two are reported side
// by side and labelled in docs/PERFORMANCE.md.

#include <benchmark/benchmark.h>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Commands.hpp"

namespace swarmplan {
namespace {

namespace fs = std::filesystem;

struct PipelineCase {
  int rovers;
  double minutes;
  std::vector<std::string> world;  ///< the scenario and arena arguments
};

PipelineCase pipelineCase(int rovers) {
  if (rovers <= 20)
    return {rovers, 10.0, {"--scenario", "swarmathon-final", "--distribution", "power-law"}};
  if (rovers <= 100)
    return {rovers,
            5.0,
            {"--scenario", "swarmathon-final", "--distribution", "uniform", "--param",
             "arena.side=50", "--param", "cubes.count=1000"}};
  return {rovers,
          3.0,
          {"--scenario", "swarmathon-final", "--distribution", "uniform", "--param",
           "arena.side=100", "--param", "cubes.count=4000"}};
}

/// Runs `swarmplan sim ARGS` in this process, its standard output discarded.
void runCli(const std::vector<std::string>& args) {
  CLI::App app("swarmplan");
  cli::addSimCommand(app);
  std::vector<const char*> argv{"swarmplan"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream discard;
  std::streambuf* saved = std::cout.rdbuf(discard.rdbuf());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (...) {
    std::cout.rdbuf(saved);
    throw;
  }
  std::cout.rdbuf(saved);
}

void runPipeline(benchmark::State& state, const PipelineCase& c, const std::string& strategy,
                 int threads) {
  const fs::path out =
      fs::temp_directory_path() / ("swarmplan-bench-pipeline-" + std::to_string(c.rovers));
  std::vector<std::string> args{"sim"};
  args.insert(args.end(), c.world.begin(), c.world.end());
  for (const std::string& a :
       {std::string("--strategy"), strategy, std::string("--noise"), std::string("swarmathon"),
        std::string("--rovers"), std::to_string(c.rovers), std::string("--minutes"),
        std::to_string(c.minutes), std::string("--seed"), std::string("1"),
        std::string("--threads"), std::to_string(threads), std::string("--out"), out.string()})
    args.push_back(a);
  for (auto _ : state) runCli(args);

  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const double tick = summary.at("parameters").at("world.tick").get<double>();
  const double simSeconds = c.minutes * 60.0 * static_cast<double>(state.iterations());
  state.counters["rover_steps_per_s"] =
      benchmark::Counter(simSeconds / tick * c.rovers, benchmark::Counter::kIsRate);
  state.counters["x_real_time"] = benchmark::Counter(simSeconds, benchmark::Counter::kIsRate);
  state.counters["collected"] = summary.at("collected").get<double>();
  if (summary.contains("map"))
    state.counters["obstacle_cells"] = summary.at("map").value("obstacle_cells", 0.0);
  fs::remove_all(out);
}

void BM_SimPipeline(benchmark::State& state) {
  runPipeline(state, pipelineCase(static_cast<int>(state.range(0))), "random-walk", 1);
}
void BM_SimPipelineThreads(benchmark::State& state) {
  runPipeline(state, pipelineCase(static_cast<int>(state.range(0))), "random-walk",
              static_cast<int>(state.range(1)));
}
constexpr const char* kStrategies[] = {"random-walk", "smss",   "ddsa",        "anthill",
                                       "cpfa",        "oracle", "partitioned", "relay"};
void BM_SimPipelineStrategy(benchmark::State& state) {
  const std::string strategy = kStrategies[state.range(0)];
  state.SetLabel(strategy);
  runPipeline(state,
              {300,
               2.0,
               {"--scenario", "swarmathon-final", "--distribution", "uniform", "--param",
                "arena.side=60", "--param", "cubes.count=1000"}},
              strategy, 1);
}
BENCHMARK(BM_SimPipeline)
    ->Arg(3)
    ->Arg(6)
    ->Arg(20)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// The same with the tick shared among threads: per wall second (the CPU time of every thread
// is the "CPU" column), so that a gain is the wall's. The same outputs as one thread.
BENCHMARK(BM_SimPipelineThreads)
    ->ArgNames({"rovers", "threads"})
    ->Args({100, 2})
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_SimPipelineStrategy)
    ->DenseRange(0, static_cast<int>(std::size(kStrategies)) - 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace swarmplan

BENCHMARK_MAIN();
