// Partition plans: strips, sectors and balanced parts of a 100-vertex field with 10 holes.
// Every run includes the exact certificate (one CGAL union of all parts plus a symmetric
// difference with the field). Counter: parts/s.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace {

using namespace swarmplan;

// Star-shaped outer ring of `vertices` vertices (radius 30..50 m) and `holes` square-ish holes.
Field benchField(int vertices, int holes) {
  Rng rng(2024, RngCategory::Layout, 0);
  PolygonWithHoles region;
  for (int i = 0; i < vertices; ++i) {
    const double a = 2.0 * kPi * i / vertices;
    const double r = rng.uniform(40.0, 50.0);
    region.outer.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  for (int h = 0; h < holes; ++h) {
    const double a = 2.0 * kPi * h / holes;
    const double d = h % 2 == 0 ? 15.0 : 27.0;
    region.holes.push_back(regularPolygon({d * std::cos(a), d * std::sin(a)}, 3.0, 6, 0.3 * h));
  }
  return Field::create("bench", region, CollectionZone{{0.0, 0.0}, 1.0});
}

void run(benchmark::State& state, PartitionMethod method, bool fixedHeading) {
  const Field field = benchField(100, 10);
  const int n = static_cast<int>(state.range(0));
  PartitionOptions options;
  options.method = method;
  if (fixedHeading) options.heading = 0.2;
  double error = 0.0;
  for (auto _ : state) {
    const PartitionPlan plan = partitionField(field, n, options);
    error = plan.certificate.unionRelativeError;
    benchmark::DoNotOptimize(plan.parts.data());
  }
  state.counters["parts/s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["unionRelErr"] = error;
}

void BM_StripsFixedHeading(benchmark::State& s) {
  run(s, PartitionMethod::Strips, true);
}
void BM_StripsFewestTurns(benchmark::State& s) {
  run(s, PartitionMethod::Strips, false);
}
void BM_Sectors(benchmark::State& s) {
  run(s, PartitionMethod::Sectors, false);
}
void BM_Balanced(benchmark::State& s) {
  run(s, PartitionMethod::Balanced, false);
}

BENCHMARK(BM_StripsFixedHeading)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StripsFewestTurns)->Arg(10)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Sectors)->Arg(10)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Balanced)->Arg(6)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
