// Export of a 1,000-waypoint plan (one rover's lawnmower over a 100 m x 60 m field with one
// rock) in each format, through the datum for the geographic ones. Counter: waypoints/s. The
// figures are in docs/PERFORMANCE.md.
//   ./build/bench/bench_export
#include <benchmark/benchmark.h>

#include "swarmplan/formats/Export.hpp"

namespace swarmplan {
namespace {

std::vector<Vec2> lawnmower(double x0, double x1, int waypoints) {
  std::vector<Vec2> w;
  for (int i = 0; i < waypoints; ++i) {
    const int row = i / 2;
    const bool leftToRight = row % 2 == 0;
    const bool first = i % 2 == 0;
    w.emplace_back((first == leftToRight) ? x0 : x1, -29.5 + 0.1 * row);
  }
  return w;
}

Plan thousandWaypointPlan() {
  Plan plan;
  plan.fieldName = "bench";
  plan.fieldRegion.outer = {{-50, -30}, {50, -30}, {50, 30}, {-50, 30}};
  plan.fieldRegion.holes = {{{10, 0}, {10, 5}, {15, 5}, {15, 0}}};
  Part whole;
  whole.index = 0;
  whole.rover = 0;
  whole.pieces = {plan.fieldRegion};
  plan.partition.parts = {whole};
  plan.routes = {{0, 0, lawnmower(-49.5, 49.5, 1000)}};
  return plan;
}

void BM_Export(benchmark::State& state, ExportFormat format) {
  const Plan plan = thousandWaypointPlan();
  ExportOptions options;
  options.datum = Datum{35.0844, -106.6504, 1587.0};
  options.speed = 0.5;
  const std::size_t waypoints = plan.routes[0].waypoints.size();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = exportPlan(plan, format, {0}, options);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["waypoints/s"] =
      benchmark::Counter(static_cast<double>(waypoints) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["bytes"] = static_cast<double>(bytes);
}

BENCHMARK_CAPTURE(BM_Export, geojson, ExportFormat::GeoJson)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Export, qgc_plan, ExportFormat::QgcPlan)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Export, qgc_wpl, ExportFormat::QgcWpl)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Export, kml, ExportFormat::Kml)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Export, csv, ExportFormat::Csv)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Export, ros_path, ExportFormat::RosPath)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmplan

BENCHMARK_MAIN();
