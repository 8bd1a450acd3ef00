// Coverage planning at field scale: a 1000 m x 1000 m field (100-vertex outer ring) with 15
// holes and a 1 m swath, as in the polygon_coverage_planning benchmark (median 38 s at 15 holes).
//   bench_coverage --benchmark_filter=Lawnmower --benchmark_repetitions=3
// BM_CoverageLawnmower1km2 is the full planCoverage call, certificate included;
// BM_CoverageCertificate1km2 is the certificate alone on the same path, so that plan-only time
// is the difference.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "../planners/src/coverage/CoverageCertificate.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/coverage/Coverage.hpp"

namespace swarmplan {
namespace {

/// A 1 km square whose 100 outer vertices are pushed in by up to 20 m, with 15 holes (12- to
/// 20-gons, 15-40 m radius) on a jittered 4 x 4 grid minus one cell.
PolygonWithHoles kilometreField() {
  Rng rng(2024, RngCategory::Layout, 0);
  PolygonWithHoles field;
  const double side = 1000.0;
  const int perSide = 25;
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < perSide; ++k) {
      const double t = side * k / perSide;
      const double in = k == 0 ? 0.0 : rng.uniform(0.0, 20.0);
      Vec2 p;
      switch (s) {
        case 0:
          p = Vec2(t, in);
          break;
        case 1:
          p = Vec2(side - in, t);
          break;
        case 2:
          p = Vec2(side - t, side - in);
          break;
        default:
          p = Vec2(in, side - t);
          break;
      }
      field.outer.push_back(p);
    }
  for (int i = 0; i < 16 && field.holes.size() < 15; ++i) {
    if (i == 5) continue;
    const Vec2 centre(125.0 + 250.0 * (i % 4) + rng.uniform(-60, 60),
                      125.0 + 250.0 * (i / 4) + rng.uniform(-60, 60));
    Ring hole = regularPolygon(centre, rng.uniform(15.0, 40.0), 12 + static_cast<int>(rng.below(9)),
                               rng.uniform(0.0, 1.0));
    std::reverse(hole.begin(), hole.end());
    field.holes.push_back(std::move(hole));
  }
  return field;
}

void BM_CoverageLawnmower1km2(benchmark::State& state) {
  const std::vector<PolygonWithHoles> part{kilometreField()};
  CoverageOptions options;
  options.swathWidth = 1.0;
  options.inset = 0.3;
  CoveragePath path;
  for (auto _ : state) {
    path = planCoverage(part, options);
    benchmark::DoNotOptimize(path.waypoints.data());
  }
  state.counters["waypoints"] = static_cast<double>(path.waypoints.size());
  state.counters["length_km"] = path.length / 1000.0;
  state.counters["turns"] = path.turns;
  state.counters["covered"] = path.certificate.coveredFraction;
  state.counters["excursion_m"] = path.certificate.maxExcursion;
  state.counters["area_m2/s"] =
      benchmark::Counter(area(part[0]), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_CoverageLawnmower1km2)->Unit(benchmark::kMillisecond);

void BM_CoverageCertificate1km2(benchmark::State& state) {
  const std::vector<PolygonWithHoles> part{kilometreField()};
  CoverageOptions options;
  options.swathWidth = 1.0;
  options.inset = 0.3;
  const CoveragePath path = planCoverage(part, options);
  for (auto _ : state) {
    const CoverageCertificate c = coverage::certifyCoverage(
        part, part, path.waypoints, options.swathWidth, path.heading, 1e-10 * 1414.0);
    benchmark::DoNotOptimize(c.coveredFraction);
  }
}
BENCHMARK(BM_CoverageCertificate1km2)->Unit(benchmark::kMillisecond);

void BM_CoverageSpiral1km2(benchmark::State& state) {
  const std::vector<PolygonWithHoles> part{kilometreField()};
  CoverageOptions options;
  options.pattern = CoveragePattern::SpiralIn;
  options.swathWidth = 1.0;
  options.inset = 0.3;
  CoveragePath path;
  for (auto _ : state) {
    path = planCoverage(part, options);
    benchmark::DoNotOptimize(path.waypoints.data());
  }
  state.counters["waypoints"] = static_cast<double>(path.waypoints.size());
  state.counters["length_km"] = path.length / 1000.0;
  state.counters["turns"] = path.turns;
  state.counters["covered"] = path.certificate.coveredFraction;
  state.counters["of_reachable"] = coveredOfReachable(path.certificate);
  state.counters["excursion_m"] = path.certificate.maxExcursion;
}
BENCHMARK(BM_CoverageSpiral1km2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace swarmplan

BENCHMARK_MAIN();
