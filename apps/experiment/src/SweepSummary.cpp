#include "swarmplan/experiment/SweepSummary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

namespace swarmplan::experiment {

namespace {

CellGroup groupOf(const RunKey& k) {
  return {k.scenario, k.profile, k.behaviour, k.distribution, k.rovers, k.minutes, k.params};
}

std::string num(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string minutesText(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", m);
  return buf;
}

nlohmann::ordered_json jsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json sampleJson(const SampleSummary& s) {
  return {{"n", s.n},
          {"mean", jsonNumber(s.mean)},
          {"sd", jsonNumber(s.sd)},
          {"ci95", {jsonNumber(s.ciLow), jsonNumber(s.ciHigh)}},
          {"min", jsonNumber(s.min)},
          {"max", jsonNumber(s.max)}};
}

nlohmann::ordered_json groupJson(const CellGroup& g) {
  return {{"scenario", g.scenario},   {"profile", g.profile},
          {"behaviour", g.behaviour}, {"distribution", g.distribution},
          {"rovers", g.rovers},       {"minutes", g.minutes},
          {"params", g.params}};
}

// The first columns of a row of summary.md: what a group's cells share.
std::string groupColumns(const CellGroup& g) {
  return "| " + g.scenario + " | " + g.profile + " | " + g.behaviour + " | " + g.distribution +
         " | " + std::to_string(g.rovers) + " | " + minutesText(g.minutes) + " | " +
         (g.params.empty() ? "" : "`" + g.params + "`") + " | ";
}

// The setting of a panel: a group without its distribution (bars) or with it (curves).
std::string settingTitle(const CellGroup& g, bool withDistribution) {
  std::string t = g.scenario + " (" + g.profile + ", " + g.behaviour + "), " +
                  std::to_string(g.rovers) + " rovers, " + minutesText(g.minutes) + " min";
  if (withDistribution) t += ", " + g.distribution;
  if (!g.params.empty()) t += ", " + g.params;
  return t;
}

// Distributions in the order of the report (uniform, clustered, power-law), others after.
int distributionRank(const std::string& d) {
  if (d == "uniform") return 0;
  if (d == "clustered") return 1;
  if (d == "power-law") return 2;
  return 3;
}

}  // namespace

SweepSummary summarizeSweep(const std::vector<RunRecord>& records) {
  // Rows of each cell, by canonical key; within a cell by seed (the records' own order).
  std::map<std::pair<CellGroup, std::string>, std::vector<const RunRecord*>> cells;
  for (const RunRecord& r : records) cells[{groupOf(r.key), r.key.strategy}].push_back(&r);

  SweepSummary out;
  std::map<CellGroup, std::vector<std::pair<std::string, std::vector<double>>>> byGroup;
  for (const auto& [id, rows] : cells) {
    CellSummary c;
    c.group = id.first;
    c.strategy = id.second;
    std::vector<double> collected;
    std::vector<double> coverage;
    std::size_t longest = 0;
    c.cubesTotalMin = rows.front()->cubesTotal;
    for (const RunRecord* r : rows) {
      collected.push_back(r->collected);
      coverage.push_back(r->coverage);
      longest = std::max(longest, r->collectedByMinute.size());
      c.cubesTotalMin = std::min(c.cubesTotalMin, r->cubesTotal);
    }
    c.collected = summarize(collected);
    c.coverage = summarize(coverage);
    for (std::size_t m = 0; m < longest; ++m) {
      std::vector<double> at;
      for (const RunRecord* r : rows)
        if (m < r->collectedByMinute.size()) at.push_back(r->collectedByMinute[m]);
      c.collectedByMinute.push_back(summarize(at));
    }
    byGroup[c.group].emplace_back(c.strategy, std::move(collected));
    out.cells.push_back(std::move(c));
  }
  for (const auto& [group, strategies] : byGroup)
    for (std::size_t i = 0; i < strategies.size(); ++i)
      for (std::size_t j = i + 1; j < strategies.size(); ++j)
        out.comparisons.push_back({group, strategies[i].first, strategies[j].first,
                                   welchInterval(strategies[i].second, strategies[j].second)});
  return out;
}

std::string summaryMarkdown(const SweepSummary& s) {
  std::string md = "# Sweep summary\n\n";
  md +=
      "Cubes collected per run: mean, sample standard deviation, 95 % Student-t confidence "
      "interval of the mean, minimum and maximum over the seeds of each cell; coverage is the "
      "mean share of the free field the cameras saw.\n\n";
  md +=
      "| scenario | profile | behaviour | distribution | rovers | minutes | params | strategy | "
      "runs | mean | sd | 95% CI | min | max | coverage |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CellSummary& c : s.cells) {
    const SampleSummary& x = c.collected;
    md += groupColumns(c.group) + c.strategy + " | " + std::to_string(x.n) + " | " +
          num(x.mean, 1) + " | " + num(x.sd, 1) + " | [" + num(x.ciLow, 1) + ", " +
          num(x.ciHigh, 1) + "] | " + num(x.min, 0) + " | " + num(x.max, 0) + " | " +
          num(c.coverage.mean, 3) + " |\n";
  }
  md += "\n## Strategies compared\n\n";
  if (s.comparisons.empty()) {
    md += "(one strategy per setting: nothing to compare)\n";
    return md;
  }
  md +=
      "Difference of the mean cubes collected, a - b, with Welch's 95 % interval (unequal "
      "variances); \"yes\" where the interval excludes 0.\n\n";
  md +=
      "| scenario | profile | behaviour | distribution | rovers | minutes | params | a | b | "
      "a - b | 95% CI | dof | differ |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StrategyComparison& c : s.comparisons) {
    const WelchInterval& w = c.collected;
    md += groupColumns(c.group) + c.a + " | " + c.b + " | " + num(w.difference, 1) + " | [" +
          num(w.ciLow, 1) + ", " + num(w.ciHigh, 1) + "] | " + num(w.dof, 1) + " | " +
          (std::isfinite(w.ciLow) ? (w.separates() ? "yes" : "no") : "n/a") + " |\n";
  }
  return md;
}

std::string summaryJson(const SweepSummary& s) {
  nlohmann::ordered_json j;
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  for (const CellSummary& c : s.cells) {
    nlohmann::ordered_json cell = groupJson(c.group);
    cell["strategy"] = c.strategy;
    cell["cubes_total"] = c.cubesTotalMin;
    cell["collected"] = sampleJson(c.collected);
    cell["coverage"] = sampleJson(c.coverage);
    nlohmann::ordered_json curve = nlohmann::ordered_json::array();
    for (std::size_t m = 0; m < c.collectedByMinute.size(); ++m) {
      const SampleSummary& x = c.collectedByMinute[m];
      curve.push_back({{"minute", m + 1},
                       {"n", x.n},
                       {"mean", jsonNumber(x.mean)},
                       {"ci95", {jsonNumber(x.ciLow), jsonNumber(x.ciHigh)}}});
    }
    cell["collected_by_minute"] = curve;
    cells.push_back(cell);
  }
  j["cells"] = cells;
  nlohmann::ordered_json comparisons = nlohmann::ordered_json::array();
  for (const StrategyComparison& c : s.comparisons) {
    nlohmann::ordered_json item = groupJson(c.group);
    item["a"] = c.a;
    item["b"] = c.b;
    item["difference"] = jsonNumber(c.collected.difference);
    item["ci95"] = {jsonNumber(c.collected.ciLow), jsonNumber(c.collected.ciHigh)};
    item["dof"] = jsonNumber(c.collected.dof);
    item["differ"] = std::isfinite(c.collected.ciLow)
                         ? nlohmann::ordered_json(c.collected.separates())
                         : nlohmann::ordered_json(nullptr);
    comparisons.push_back(item);
  }
  j["comparisons"] = comparisons;
  return j.dump(2) + "\n";
}

std::vector<std::string> strategiesOf(const SweepSummary& s) {
  std::set<std::string> names;
  for (const CellSummary& c : s.cells) names.insert(c.strategy);
  return {names.begin(), names.end()};
}

std::vector<CurvePanel> curvePanels(const SweepSummary& s) {
  // Panels by swarm size, then setting, distributions in the report's order within it, so that
  // a sweep of the three distributions draws one row per scenario and swarm size.
  auto sortKey = [](const CellGroup& g) {
    CellGroup setting = g;
    setting.distribution.clear();
    return std::make_tuple(g.rovers, setting, distributionRank(g.distribution), g.distribution);
  };
  std::map<decltype(sortKey(CellGroup{})), CurvePanel> panels;
  for (const CellSummary& c : s.cells) {
    CurvePanel& panel = panels[sortKey(c.group)];
    if (panel.title.empty()) panel.title = settingTitle(c.group, true);
    Curve curve;
    curve.series = c.strategy;
    curve.x.push_back(0.0);  // every round starts with no cube in the zone
    curve.mean.push_back(0.0);
    curve.low.push_back(0.0);
    curve.high.push_back(0.0);
    for (std::size_t m = 0; m < c.collectedByMinute.size(); ++m) {
      const SampleSummary& x = c.collectedByMinute[m];
      curve.x.push_back(static_cast<double>(m + 1));
      curve.mean.push_back(x.mean);
      curve.low.push_back(x.ciLow);
      curve.high.push_back(x.ciHigh);
    }
    // The end of a round that is not a whole number of minutes.
    if (c.group.minutes > curve.x.back() + 1e-9) {
      curve.x.push_back(c.group.minutes);
      curve.mean.push_back(c.collected.mean);
      curve.low.push_back(c.collected.ciLow);
      curve.high.push_back(c.collected.ciHigh);
    }
    panel.curves.push_back(std::move(curve));
  }
  std::vector<CurvePanel> out;
  for (auto& [key, panel] : panels) out.push_back(std::move(panel));
  return out;
}

std::vector<BarPanel> barPanels(const SweepSummary& s) {
  // Panels by swarm size, then setting without distribution; groups by distribution.
  std::map<std::pair<int, CellGroup>, std::map<std::string, std::vector<Bar>>> byPanel;
  for (const CellSummary& c : s.cells) {
    CellGroup setting = c.group;
    setting.distribution.clear();
    byPanel[{setting.rovers, setting}][c.group.distribution].push_back(
        {c.strategy, c.collected.mean, c.collected.ciLow, c.collected.ciHigh});
  }
  std::vector<BarPanel> panels;
  for (auto& [setting, groups] : byPanel) {
    BarPanel panel{settingTitle(setting.second, false), {}};
    for (auto& [distribution, bars] : groups) panel.groups.push_back({distribution, bars});
    std::stable_sort(panel.groups.begin(), panel.groups.end(),
                     [&](const BarGroup& a, const BarGroup& b) {
                       return distributionRank(a.label) < distributionRank(b.label);
                     });
    panels.push_back(std::move(panel));
  }
  return panels;
}

}  // namespace swarmplan::experiment
