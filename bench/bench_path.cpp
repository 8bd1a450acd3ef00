// Path planning time in the preliminary arena with 6 rocks (swarmathon-prelim-rocks, 15 m),
// per planner, on 16 start/goal pairs whose straight line runs into a rock (so that OMPL has
// to plan), clearance 0.214 m (the rover's footprint radius), default work budget.
//   bench_path --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Each iteration is one plan() call, cycling through the pairs; the median over repetitions
// is the figure in docs/PERFORMANCE.md. Counters: exact = share of plans that reached the
// goal, work = work units spent per plan, length = mean path length (m).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/path/PathPlanner.hpp"

namespace swarmplan {
namespace {

struct Pair {
  Vec2 from, to;
};

const Field& arena() {
  static const Field field =
      buildArena(arenaPreset("swarmathon-prelim-rocks").arena, 1, "swarmathon-prelim-rocks");
  return field;
}

/// 16 pairs of free points whose straight line is blocked by a rock.
const std::vector<Pair>& blockedPairs() {
  static const std::vector<Pair> pairs = [] {
    const FreeSpace space(arena(), PathPlannerOptions{}.clearance);
    Rng rng(3);
    const Box2& b = arena().bounds();
    auto freePoint = [&] {
      for (;;) {
        const Vec2 p(rng.uniform(b.min.x(), b.max.x()), rng.uniform(b.min.y(), b.max.y()));
        if (space.isFree(p)) return p;
      }
    };
    std::vector<Pair> out;
    while (out.size() < 16) {
      const Pair p{freePoint(), freePoint()};
      if (!space.isFree(p.from, p.to)) out.push_back(p);
    }
    return out;
  }();
  return pairs;
}

}  // namespace

void BM_PlanInRocksArena(benchmark::State& state, const std::string& planner) {
  PathPlannerOptions options;
  options.planner = planner;
  const PathPlanner paths(arena(), options, 1);
  const std::vector<Pair>& pairs = blockedPairs();
  std::size_t k = 0;
  long exact = 0, plans = 0, work = 0;
  double length = 0.0;
  for (auto _ : state) {
    const Pair& p = pairs[k++ % pairs.size()];
    const PathResult r = paths.plan(Pose2{p.from, 0.0}, p.to);
    benchmark::DoNotOptimize(r.waypoints.data());
    ++plans;
    work += r.work;
    if (r.found()) {
      ++exact;
      length += r.length;
    }
  }
  state.counters["exact"] = static_cast<double>(exact) / static_cast<double>(plans);
  state.counters["work"] = static_cast<double>(work) / static_cast<double>(plans);
  state.counters["length"] = exact > 0 ? length / static_cast<double>(exact) : 0.0;
}

namespace {}  // namespace
}  // namespace swarmplan

// One benchmark per planner name, registered here rather than by static initialisers.
int main(int argc, char** argv) {
  for (const std::string& name : swarmplan::PathPlanner::plannerNames())
    benchmark::RegisterBenchmark(("BM_PlanInRocksArena/" + name).c_str(),
                                 swarmplan::BM_PlanInRocksArena, name)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
