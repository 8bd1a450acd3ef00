// Shared map and coverage benchmarks (docs/PERFORMANCE.md):
//   BM_MapApply: apply() of 1,000 queued updates (visited and obstacle, 6 rovers) into a map that
//     already holds half of a 15 m field's cells (about half the updates are new cells);
//     counter updates_per_s.
//   BM_MapRadiusQuery/COUNT_ONLY: the anthill's query, 1.5 m around a random point of the 15 m
//     field with 0.1 m cells, half the field's cells visited (11,250 of 22,500); visitedWithin
//     (0) or visitedCount (1); counter queries_per_s.
//   BM_MapObstacleAlong: obstacleAlong for 3 m segments with 0.3 m clearance among 500
//     obstacle cells.
//   BM_CoverageFootprint: CoverageGrid::markSeen of one camera footprint (the default camera,
//     about 30 cells of 0.1 m) at a random pose in a 100 m field; counter frames_per_s.
//   BM_Thousand100mCoverage: bench_world's BM_Thousand100m (1,000 random-walk rovers, 100 m,
//     60 s) with every camera frame counted into a coverage grid, as runSimulation does;
//     compare its x_real_time with BM_Thousand100m's.
//   BM_SinCos / BM_LibmSinCos: swarmplan::sinCos against libm's sin and cos (one call each, as
//     GCC merges them into sincos) on headings in [-pi, pi]; time per angle.
//   BM_RngNormal / BM_PolarNormal: Rng::normal (the ziggurat) against the polar Box-Muller
//     method it replaced (written out here, with its spare value); time per value.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/maps/SinCos.hpp"
#include "swarmplan/planners/strategies/RandomWalkStrategy.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

namespace swarmplan {
namespace {

Field squareArena(double side) {
  ArenaParams a;
  a.side = side;
  return buildArena(a, 1, "bench");
}

/// Half of a 15 m field's 0.1 m cells visited, as after a long anthill round, and `obstacles`
/// obstacle cells.
SharedMap filledMap(int obstacles) {
  SharedMap map(0.1);
  Rng rng(3);
  for (int i = 0; map.visitedCells() < 11250; ++i) {
    map.queueVisited(RoverId{i % 6}, Vec2(rng.uniform(-7.5, 7.5), rng.uniform(-7.5, 7.5)));
    if (i % 1000 == 999) map.apply();
  }
  for (int i = 0; i < obstacles; ++i)
    map.queueObstacle(RoverId{i % 6}, Vec2(rng.uniform(-7.5, 7.5), rng.uniform(-7.5, 7.5)));
  map.apply();
  return map;
}

void BM_MapApply(benchmark::State& state) {
  // Each round starts from a freshly filled map (outside the timing), so that the updates land
  // on new cells as often as in a run (about half of them here) instead of on a map that the
  // benchmark itself has long filled.
  Rng rng(9);
  std::int64_t updates = 0;
  std::size_t applied = 0;
  for (auto _ : state) {
    state.PauseTiming();
    SharedMap map = filledMap(200);
    for (int i = 0; i < 1000; ++i) {
      const Vec2 p(rng.uniform(-7.5, 7.5), rng.uniform(-7.5, 7.5));
      if (i % 20 == 0)
        map.queueObstacle(RoverId{i % 6}, p);
      else
        map.queueVisited(RoverId{i % 6}, p);
    }
    state.ResumeTiming();
    applied += map.apply();
    updates += 1000;
    state.PauseTiming();
    { SharedMap done = std::move(map); }  // freeing the tree is not part of apply()
    state.ResumeTiming();
  }
  benchmark::DoNotOptimize(applied);
  state.counters["updates_per_s"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MapApply)->Unit(benchmark::kMicrosecond)->Iterations(200);

void BM_MapRadiusQuery(benchmark::State& state) {
  const SharedMap map = filledMap(0);
  const bool countOnly = state.range(0) != 0;
  Rng rng(5);
  std::vector<Vec2> points;
  std::size_t found = 0;
  for (auto _ : state) {
    const Vec2 c(rng.uniform(-7.0, 7.0), rng.uniform(-7.0, 7.0));
    if (countOnly) {
      found += map.visitedCount(c, 1.5);
    } else {
      points.clear();
      map.visitedWithin(c, 1.5, points);
      found += points.size();
    }
  }
  benchmark::DoNotOptimize(found);
  state.counters["points_per_query"] =
      static_cast<double>(found) / static_cast<double>(state.iterations());
  state.counters["queries_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MapRadiusQuery)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_MapObstacleAlong(benchmark::State& state) {
  const SharedMap map = filledMap(500);
  Rng rng(6);
  int hits = 0;
  for (auto _ : state) {
    const Vec2 a(rng.uniform(-7.0, 7.0), rng.uniform(-7.0, 7.0));
    const double h = rng.uniform(-kPi, kPi);
    hits += map.obstacleAlong(a, a + 3.0 * Vec2(std::cos(h), std::sin(h)), 0.3) ? 1 : 0;
  }
  benchmark::DoNotOptimize(hits);
}
BENCHMARK(BM_MapObstacleAlong)->Unit(benchmark::kMicrosecond);

/// The default camera's footprint corners at a pose (as World computes them).
std::array<Vec2, 4> footprint(const Pose2& pose, const CameraParams& cp) {
  const Vec2 f(std::cos(pose.yaw), std::sin(pose.yaw));
  const Vec2 l(-f.y(), f.x());
  const double t = std::tan(0.5 * cp.horizontalFov);
  const Vec2& p = pose.position;
  return {p + cp.nearRange * f + cp.nearRange * t * l, p + cp.nearRange * f - cp.nearRange * t * l,
          p + cp.farRange * f - cp.farRange * t * l, p + cp.farRange * f + cp.farRange * t * l};
}

void BM_CoverageFootprint(benchmark::State& state) {
  CoverageGrid grid(squareArena(100.0), 0.1);
  const CameraParams camera;
  Rng rng(2);
  std::vector<std::array<Vec2, 4>> frames;
  for (int i = 0; i < 4096; ++i)
    frames.push_back(footprint(
        {Vec2(rng.uniform(-49, 49), rng.uniform(-49, 49)), rng.uniform(-kPi, kPi)}, camera));
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = frames[k++ & 4095];
    grid.markSeen(q[0], q[1], q[2], q[3]);
  }
  benchmark::DoNotOptimize(grid.fraction());
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CoverageFootprint)->Unit(benchmark::kNanosecond);

class CoverageCounter final : public WorldObserver {
 public:
  explicit CoverageCounter(CoverageGrid& grid) : grid_(grid) {}
  void afterTick(const World& world) override {
    for (const CameraCapture& c : world.captures())
      grid_.markSeen(c.footprint[0], c.footprint[1], c.footprint[2], c.footprint[3]);
  }

 private:
  CoverageGrid& grid_;
};

void BM_Thousand100mCoverage(benchmark::State& state) {
  const int n = 1000;
  const double side = 100.0;
  const std::vector<Pose2> starts = swarmathonStartPoses(n);
  Rng rng(11, RngCategory::Layout, 99);
  std::vector<Vec2> cubes;
  const int cubeCount = static_cast<int>(std::lround(256.0 * side * side / (15.0 * 15.0)));
  const double d = 0.5 * side - 0.6;
  while (static_cast<int>(cubes.size()) < cubeCount) {
    const Vec2 p(rng.uniform(-d, d), rng.uniform(-d, d));
    if (std::abs(p.x()) < 1.0 && std::abs(p.y()) < 1.0) continue;
    cubes.push_back(p);
  }
  const Field field = squareArena(side);
  World world(field, WorldParams{}, starts, cubes, 11);
  std::vector<std::unique_ptr<Controller>> controllers;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    StrategySetup setup;
    setup.id = RoverId{static_cast<int>(i)};
    setup.swarmSize = n;
    setup.seed = 11;
    setup.field = &world.field();
    setup.start = starts[i];
    controllers.push_back(std::make_unique<BehaviourController>(
        std::make_unique<RandomWalkStrategy>(setup, RandomWalkParams{}), BehaviourParams{},
        starts[i]));
  }
  world.setControllers(std::move(controllers));
  CoverageGrid grid(field, 0.1);
  CoverageCounter counter(grid);
  world.addObserver(&counter);
  const double simSeconds = 60.0;
  for (auto _ : state) world.runUntil(SimTime{world.now().seconds + simSeconds});
  state.counters["x_real_time"] = benchmark::Counter(
      simSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["coverage"] = grid.fraction();
}
BENCHMARK(BM_Thousand100mCoverage)->Unit(benchmark::kMillisecond)->Iterations(3);

std::vector<double> headings() {
  Rng rng(4);
  std::vector<double> out(4096);
  for (double& a : out) a = rng.uniform(-kPi, kPi);
  return out;
}

void BM_SinCos(benchmark::State& state) {
  const std::vector<double> angles = headings();
  std::size_t k = 0;
  for (auto _ : state) {
    const SinCos v = sinCos(angles[k++ & 4095]);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_SinCos)->Unit(benchmark::kNanosecond);

void BM_LibmSinCos(benchmark::State& state) {
  const std::vector<double> angles = headings();
  std::size_t k = 0;
  for (auto _ : state) {
    const double a = angles[k++ & 4095];
    const double s = std::sin(a), c = std::cos(a);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_LibmSinCos)->Unit(benchmark::kNanosecond);

void BM_RngNormal(benchmark::State& state) {
  Rng rng(5);
  for (auto _ : state) benchmark::DoNotOptimize(rng.normal());
}
BENCHMARK(BM_RngNormal)->Unit(benchmark::kNanosecond);

/// The polar Box-Muller method Rng::normal used before the ziggurat, for comparison.
class PolarNormal {
 public:
  explicit PolarNormal(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (haveSpare_) {
      haveSpare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = rng_.uniform(-1.0, 1.0);
      v = rng_.uniform(-1.0, 1.0);
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    haveSpare_ = true;
    return u * f;
  }

 private:
  Rng rng_;
  double spare_ = 0.0;
  bool haveSpare_ = false;
};

void BM_PolarNormal(benchmark::State& state) {
  PolarNormal normal(5);
  for (auto _ : state) benchmark::DoNotOptimize(normal());
}
BENCHMARK(BM_PolarNormal)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace swarmplan

BENCHMARK_MAIN();
