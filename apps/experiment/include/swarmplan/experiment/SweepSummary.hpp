#pragma once
// The statistics of a sweep's rows: per cell (scenario, profile, behaviour, distribution,
// rovers, minutes, params, strategy) the summary of cubes collected and of coverage, and the
// mean curve of cubes over time with its 95 % band; per group of cells that differ only in the
// strategy, Welch's interval of the difference for every pair of strategies. Rendered as
// summary.md (tables), summary.json (the same numbers) and the data of the two plots.
// Deterministic: cells in canonical order, strategies by name. Pure functions, thread-safe.

#include <string>
#include <vector>

#include "swarmplan/experiment/RunsCsv.hpp"
#include "swarmplan/experiment/Statistics.hpp"
#include "swarmplan/render/SweepPlots.hpp"

namespace swarmplan::experiment {

/// What a group of cells shares: everything but the strategy.
struct CellGroup {
  std::string scenario;
  std::string profile;
  std::string behaviour;
  std::string distribution;
  int rovers = 0;
  double minutes = 0.0;
  std::string params;
  auto operator<=>(const CellGroup&) const = default;
  bool operator==(const CellGroup&) const = default;
};

struct CellSummary {
  CellGroup group;
  std::string strategy;
  SampleSummary collected;
  SampleSummary coverage;
  int cubesTotalMin = 0;  ///< cubes in the field (the same for every seed of a preset)
  /// Per whole minute 1, 2, ...: cubes collected over the runs that lasted that long.
  std::vector<SampleSummary> collectedByMinute;
};

struct StrategyComparison {
  CellGroup group;
  std::string a, b;  ///< a < b by name; the difference is mean(a) - mean(b)
  WelchInterval collected;
};

struct SweepSummary {
  std::vector<CellSummary> cells;
  std::vector<StrategyComparison> comparisons;
};

[[nodiscard]] SweepSummary summarizeSweep(const std::vector<RunRecord>& records);
/// summary.md: one table of cells per scenario, one table of comparisons.
[[nodiscard]] std::string summaryMarkdown(const SweepSummary& summary);
/// summary.json (docs/EXPERIMENTS.md).
[[nodiscard]] std::string summaryJson(const SweepSummary& summary);

/// Every strategy of the summary, by name (the plots colour them in this order).
[[nodiscard]] std::vector<std::string> strategiesOf(const SweepSummary& summary);
/// One panel per group (by rovers, scenario, ..., then distribution: uniform, clustered,
/// power-law), one curve per strategy.
[[nodiscard]] std::vector<CurvePanel> curvePanels(const SweepSummary& summary);
/// One panel per rovers, scenario, profile, behaviour, minutes and params; bars grouped by
/// distribution.
[[nodiscard]] std::vector<BarPanel> barPanels(const SweepSummary& summary);

}  // namespace swarmplan::experiment
