// World benchmarks (docs/PERFORMANCE.md):
//   BM_WorldConstantDensity/N: ticks of N rovers at the preliminary round's density (field side
//     15 m * sqrt(N / 3), 256 * N / 3 uniform cubes), BehaviourController + RandomWalkStrategy;
//     counter rover_steps_per_s. The per-rover-step cost should stay flat from 3 to 3,000.
//   BM_WorldConstantDensityWander/N: the same with a trivial scripted controller, to separate
//     the World's own cost from the controller's.
//   BM_PreliminaryRound: a full 30-minute, 3-rover swarmathon-prelim runSimulation.
//   BM_Thousand100m: 1,000 rovers in a 100 m field, three iterations of 60 s (the first 3
//     minutes); counter x_real_time. BM_Thousand100mFirst10s: its first 10 s, for callgrind.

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
#include "swarmplan/sim/Simulation.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

namespace swarmplan {
namespace {

Field squareArena(double side) {
  ArenaParams a;
  a.side = side;
  return buildArena(a, 1, "bench");
}

/// Rovers on a jittered grid over the whole field (constant density), cubes uniform.
struct Layout {
  std::vector<Pose2> starts;
  std::vector<Vec2> cubes;
};
Layout spreadLayout(double side, int rovers, int cubes, std::uint64_t seed) {
  Rng rng(seed, RngCategory::Layout, 99);
  Layout out;
  const int cols = static_cast<int>(std::ceil(std::sqrt(rovers)));
  const double pitch = side / cols;
  for (int i = 0; i < rovers; ++i) {
    const double x = -0.5 * side + (i % cols + 0.5) * pitch + rng.uniform(-0.2, 0.2) * pitch;
    const double y = -0.5 * side + (i / cols + 0.5) * pitch + rng.uniform(-0.2, 0.2) * pitch;
    out.starts.push_back({Vec2(x, y), rng.uniform(-kPi, kPi)});
  }
  const double d = 0.5 * side - 0.6;
  while (static_cast<int>(out.cubes.size()) < cubes) {
    const Vec2 p(rng.uniform(-d, d), rng.uniform(-d, d));
    if (std::abs(p.x()) < 1.0 && std::abs(p.y()) < 1.0) continue;  // not in or at the zone
    out.cubes.push_back(p);
  }
  return out;
}

std::vector<std::unique_ptr<Controller>> behaviourControllers(const World& world,
                                                              const std::vector<Pose2>& starts,
                                                              std::uint64_t seed) {
  std::vector<std::unique_ptr<Controller>> out;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    StrategySetup setup;
    setup.id = RoverId{static_cast<int>(i)};
    setup.swarmSize = static_cast<int>(starts.size());
    setup.seed = seed;
    setup.field = &world.field();
    setup.start = starts[i];
    out.push_back(std::make_unique<BehaviourController>(
        std::make_unique<RandomWalkStrategy>(setup, RandomWalkParams{}), BehaviourParams{},
        starts[i]));
  }
  return out;
}

/// Drives straight, turns away when a sonar reads under 0.8 m, grabs what it sees ahead.
class WanderController final : public Controller {
 public:
  void step(SimTime, RoverIO& io) override {
    const auto& s = io.sonar().range;
    if (s[0] < 0.8 || s[1] < 0.8 || s[2] < 0.8)
      io.drive({0.0, s[0] < s[2] ? -1.0 : 1.0});
    else
      io.drive({0.35, 0.0});
    if (!io.camera().tags.empty() && io.gripper() == GripperState::Open)
      io.grip(GripperCommand::Close);
    if (io.gripper() == GripperState::Holding || io.gripper() == GripperState::Empty)
      io.grip(GripperCommand::Open);
  }
  [[nodiscard]] std::string_view stateName() const override { return "wander"; }
};

template <bool Behaviour>
void constantDensity(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double side = 15.0 * std::sqrt(n / 3.0);
  const int cubes = static_cast<int>(std::lround(256.0 * n / 3.0));
  const Layout layout = spreadLayout(side, n, cubes, 7);
  World world(squareArena(side), WorldParams{}, layout.starts, layout.cubes, 7);
  if constexpr (Behaviour) {
    world.setControllers(behaviourControllers(world, layout.starts, 7));
  } else {
    std::vector<std::unique_ptr<Controller>> cs;
    for (int i = 0; i < n; ++i) cs.push_back(std::make_unique<WanderController>());
    world.setControllers(std::move(cs));
  }
  // Warm up: let the buffers reach their working sizes and the rovers spread out.
  for (int k = 0; k < 50; ++k) world.tick();
  long ticks = 0;
  for (auto _ : state) {
    world.tick();
    ++ticks;
  }
  state.counters["rover_steps_per_s"] =
      benchmark::Counter(static_cast<double>(ticks) * n, benchmark::Counter::kIsRate);
  state.counters["ns_per_rover_step"] = benchmark::Counter(
      static_cast<double>(ticks) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
      benchmark::Counter::OneK::kIs1000);
  state.counters["collected"] = world.collected();
}

void BM_WorldConstantDensity(benchmark::State& state) {
  constantDensity<true>(state);
}
void BM_WorldConstantDensityWander(benchmark::State& state) {
  constantDensity<false>(state);
}
BENCHMARK(BM_WorldConstantDensity)
    ->Arg(3)
    ->Arg(30)
    ->Arg(300)
    ->Arg(3000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldConstantDensityWander)
    ->Arg(3)
    ->Arg(30)
    ->Arg(300)
    ->Arg(3000)
    ->Unit(benchmark::kMicrosecond);

void BM_PreliminaryRound(benchmark::State& state) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario scenario;  // swarmathon-prelim: 15 m, 3 rovers, 30 min, power-law cubes
  RunOptions options;
  options.recordTrace = state.range(0) != 0;
  options.recordTracks = state.range(0) != 0;
  benchRounds(state, scenario, registry, options);
}
BENCHMARK(BM_PreliminaryRound)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

/// 1,000 rovers at the rules' start poses (within about 14 m of the centre) in a 100 m field,
/// 11,378 uniform cubes; each iteration runs `simSeconds` more of the same round.
void thousand100m(benchmark::State& state, double simSeconds) {
  const int n = 1000;
  const double side = 100.0;
  const int cubes = static_cast<int>(std::lround(256.0 * side * side / (15.0 * 15.0)));
  const std::vector<Pose2> starts = swarmathonStartPoses(n);
  const Layout spread = spreadLayout(side, 0, cubes, 11);
  World world(squareArena(side), WorldParams{}, starts, spread.cubes, 11);
  world.setControllers(behaviourControllers(world, starts, 11));
  for (auto _ : state) world.runUntil(SimTime{world.now().seconds + simSeconds});
  state.counters["x_real_time"] = benchmark::Counter(
      simSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rover_steps_per_s"] = benchmark::Counter(
      simSeconds / world.params().tick * n * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["collected"] = world.collected();
}

// The first 3 minutes: three iterations of 60 s each.
void BM_Thousand100m(benchmark::State& state) {
  thousand100m(state, 60.0);
}
BENCHMARK(BM_Thousand100m)->Unit(benchmark::kMillisecond)->Iterations(3);
// The first 10 s alone (the densest crowd), short enough for callgrind's instruction counts:
//   valgrind --tool=callgrind --toggle-collect='*World::runUntil*'
//     ./build/bench/bench_world --benchmark_filter=BM_Thousand100mFirst10s (one line)
void BM_Thousand100mFirst10s(benchmark::State& state) {
  thousand100m(state, 10.0);
}
BENCHMARK(BM_Thousand100mFirst10s)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace swarmplan

BENCHMARK_MAIN();
