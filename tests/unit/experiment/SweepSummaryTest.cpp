// The sweep's statistics on hand-made rows: cells, comparisons, curves and bars.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "swarmplan/experiment/SweepSummary.hpp"
#include "swarmplan/experiment/TerminalProgress.hpp"

namespace swarmplan::experiment {
namespace {

RunRecord row(const std::string& strategy, const std::string& distribution, std::uint64_t seed,
              int collected, std::vector<int> byMinute) {
  RunRecord r;
  r.key = {
      "swarmathon-prelim", "swarmathon", "swarmplan", strategy, distribution, 3, 2.0, "", seed};
  r.collected = collected;
  r.cubesTotal = 256;
  r.coverage = 0.5;
  r.collectedByMinute = std::move(byMinute);
  return r;
}

std::vector<RunRecord> rows() {
  // a: {1,2,3}, b: {4,5,6} on uniform; a alone on clustered.
  return {row("b", "uniform", 1, 4, {1, 4}),    row("a", "uniform", 1, 1, {0, 1}),
          row("a", "uniform", 2, 2, {1, 2}),    row("b", "uniform", 2, 5, {2, 5}),
          row("a", "uniform", 3, 3, {2, 3}),    row("b", "uniform", 3, 6, {3, 6}),
          row("a", "clustered", 1, 10, {5, 10})};
}

TEST(SweepSummary, CellsAndComparisonsMatchTheHandComputation) {
  const SweepSummary s = summarizeSweep(rows());
  ASSERT_EQ(s.cells.size(), 3u);
  // Canonical order: clustered before uniform; a before b.
  EXPECT_EQ(s.cells[0].group.distribution, "clustered");
  EXPECT_EQ(s.cells[1].strategy, "a");
  EXPECT_EQ(s.cells[1].collected.n, 3u);
  EXPECT_DOUBLE_EQ(s.cells[1].collected.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.cells[1].collected.sd, 1.0);
  // 2 +- t_{0.975,2} / sqrt(3) = 2 +- 4.302653 * 0.577350 = 2 +- 2.484138.
  EXPECT_NEAR(s.cells[1].collected.ciHigh, 4.484138, 1e-5);
  EXPECT_DOUBLE_EQ(s.cells[2].collected.mean, 5.0);
  // Minute 2 of b: {4,5,6}.
  ASSERT_EQ(s.cells[2].collectedByMinute.size(), 2u);
  EXPECT_DOUBLE_EQ(s.cells[2].collectedByMinute[1].mean, 5.0);

  // One comparison: uniform a - b = -3, dof 4 (see StatisticsTest); clustered has one strategy.
  ASSERT_EQ(s.comparisons.size(), 1u);
  EXPECT_EQ(s.comparisons[0].a, "a");
  EXPECT_EQ(s.comparisons[0].b, "b");
  EXPECT_DOUBLE_EQ(s.comparisons[0].collected.difference, -3.0);
  EXPECT_NEAR(s.comparisons[0].collected.dof, 4.0, 1e-12);
}

TEST(SweepSummary, JsonAndMarkdownCarryTheNumbers) {
  const SweepSummary s = summarizeSweep(rows());
  const nlohmann::json j = nlohmann::json::parse(summaryJson(s));
  ASSERT_EQ(j["cells"].size(), 3u);
  EXPECT_EQ(j["cells"][1]["collected"]["mean"], 2.0);
  EXPECT_TRUE(j["cells"][0]["collected"]["sd"].is_null());  // one run: no spread
  EXPECT_EQ(j["comparisons"][0]["differ"], true);
  const std::string md = summaryMarkdown(s);
  EXPECT_NE(
      md.find(
          "| swarmathon-prelim | swarmathon | swarmplan | uniform | 3 | 2 |  | a | 3 | 2.0 | 1.0 | "
          "[-0.5, 4.5] | 1 | 3 |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| a | b | -3.0 |"), std::string::npos) << md;
}

TEST(SweepSummary, PlotDataFollowsTheCells) {
  const SweepSummary s = summarizeSweep(rows());
  EXPECT_EQ(strategiesOf(s), (std::vector<std::string>{"a", "b"}));
  const std::vector<CurvePanel> curves = curvePanels(s);
  ASSERT_EQ(curves.size(), 2u);  // uniform, clustered: the report's order
  EXPECT_NE(curves[0].title.find("uniform"), std::string::npos) << curves[0].title;
  ASSERT_EQ(curves[0].curves.size(), 2u);
  EXPECT_EQ(curves[0].curves[1].series, "b");
  EXPECT_EQ(curves[0].curves[1].x, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(curves[0].curves[1].mean, (std::vector<double>{0, 2, 5}));
  const std::vector<BarPanel> bars = barPanels(s);
  ASSERT_EQ(bars.size(), 1u);  // one scenario and swarm size
  ASSERT_EQ(bars[0].groups.size(), 2u);
  EXPECT_EQ(bars[0].groups[0].label, "uniform");  // the report's order, not the alphabet's
  EXPECT_EQ(bars[0].groups[1].label, "clustered");
  EXPECT_DOUBLE_EQ(bars[0].groups[0].bars[1].value, 5.0);
}

TEST(SweepSummary, ProfilesAndBehavioursAreCellsApartAndNamed) {
  // The uniform rows again under ideal, and under base-code: three settings of a and b.
  std::vector<RunRecord> r = rows();
  r.pop_back();  // the clustered row
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    RunRecord ideal = r[i];
    ideal.key.profile = "ideal";
    ideal.collected += 10;
    RunRecord base = r[i];
    base.key.behaviour = "base-code";
    r.push_back(ideal);
    r.push_back(base);
  }
  const SweepSummary s = summarizeSweep(r);
  ASSERT_EQ(s.cells.size(), 6u);
  EXPECT_EQ(s.comparisons.size(), 3u);  // a vs b within each profile and behaviour
  for (const StrategyComparison& c : s.comparisons)
    EXPECT_DOUBLE_EQ(c.collected.difference, -3.0);  // never a of one profile vs b of another
  for (const CellSummary& c : s.cells) EXPECT_EQ(c.collected.n, 3u);
  EXPECT_EQ(s.cells[0].group.profile, "ideal");  // canonical order: ideal < swarmathon
  EXPECT_DOUBLE_EQ(s.cells[0].collected.mean, 12.0);
  EXPECT_EQ(s.cells[2].group.behaviour, "base-code");  // then base-code < swarmplan

  const nlohmann::json j = nlohmann::json::parse(summaryJson(s));
  EXPECT_EQ(j["cells"][0]["profile"], "ideal");
  EXPECT_EQ(j["cells"][0]["behaviour"], "swarmplan");
  EXPECT_EQ(j["comparisons"][1]["behaviour"], "base-code");
  EXPECT_NE(summaryMarkdown(s).find("| swarmathon-prelim | ideal | swarmplan | uniform |"),
            std::string::npos);

  const std::vector<CurvePanel> curves = curvePanels(s);
  ASSERT_EQ(curves.size(), 3u);
  const std::vector<BarPanel> bars = barPanels(s);
  ASSERT_EQ(bars.size(), 3u);
  for (const CurvePanel& p : curves) EXPECT_EQ(p.curves.size(), 2u) << p.title;
  EXPECT_NE(curves[0].title.find("ideal"), std::string::npos) << curves[0].title;
  EXPECT_NE(bars[1].title.find("base-code"), std::string::npos) << bars[1].title;
}

TEST(SweepSummary, CurvesEndAtTheEndOfTheRound) {
  // A 2.5-minute round: minutes 1 and 2, then the final count at 2.5.
  std::vector<RunRecord> r = {row("a", "uniform", 1, 7, {1, 4}), row("a", "uniform", 2, 9, {2, 6})};
  for (RunRecord& x : r) x.key.minutes = 2.5;
  const std::vector<CurvePanel> curves = curvePanels(summarizeSweep(r));
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].curves[0].x, (std::vector<double>{0, 1, 2, 2.5}));
  EXPECT_EQ(curves[0].curves[0].mean, (std::vector<double>{0, 1.5, 5, 8}));
}

TEST(TerminalProgress, StatusTextShowsDoneRateAndTimeLeft) {
  // 40 of 100 done, 10 of them skipped: 30 runs in 15 s = 2 runs/s, 60 left = 30 s.
  EXPECT_EQ(TerminalProgress::statusText(40, 100, 10, 15.0, false, 10),
            "sweep: 40/100 runs (40%), 2.0 runs/s, 30s left");
  EXPECT_EQ(TerminalProgress::statusText(40, 100, 10, 15.0, true, 10),
            "[####......] 40/100 runs (40%), 2.0 runs/s, 30s left");
  EXPECT_EQ(TerminalProgress::statusText(100, 100, 0, 125.0, false, 10),
            "sweep: 100/100 runs (100%), 0.8 runs/s, 2m05s in all");
  EXPECT_EQ(TerminalProgress::statusText(5, 100, 5, 1.0, false, 10), "sweep: 5/100 runs (5%)");
}

}  // namespace
}  // namespace swarmplan::experiment
