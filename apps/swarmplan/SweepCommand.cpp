// `swarmplan sweep`: every combination of scenarios, world profiles, behaviours, strategies,
// distributions, swarm sizes and seeds, on worker threads and (under mpirun or srun) over MPI
// ranks; DIR/runs.csv grows one row per finished run and a rerun resumes; then DIR/summary.md,
// DIR/summary.json and two plots. The work is in swarmplan::experiment; this file parses and wires.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "Commands.hpp"
#include "swarmplan/experiment/Cluster.hpp"
#include "swarmplan/experiment/Sweep.hpp"
#include "swarmplan/experiment/SweepGrid.hpp"
#include "swarmplan/experiment/SweepSummary.hpp"
#include "swarmplan/experiment/TerminalProgress.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/render/SweepPlots.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

namespace swarmplan::cli {

namespace {

using namespace swarmplan::experiment;

struct SweepCliOptions {
  std::string strategies = "all";
  std::string distributions = "uniform,clustered,power-law";
  std::string scenarios = "swarmathon-prelim";
  std::string profiles;
  std::string behaviours;
  std::string rovers;
  std::string seeds = "1-30";
  double minutes = 0.0;
  std::vector<std::string> params;
  int jobs = 0;
  std::string out;
  bool noPlots = false;
  CLI::Option* minutesOpt = nullptr;
};

std::vector<std::string> worldProfileNames() {
  std::vector<std::string> names;
  for (const WorldProfile& p : worldProfiles()) names.push_back(p.name);
  return names;
}

std::string joinedNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

SweepSpec specFrom(const SweepCliOptions& o) {
  SweepSpec spec;
  spec.strategies = o.strategies == "all" ? builtinStrategies().names()
                                          : parseNameList(o.strategies, "--strategies");
  spec.distributions = parseNameList(o.distributions, "--distributions");
  spec.scenarios = parseNameList(o.scenarios, "--scenarios");
  if (!o.profiles.empty()) spec.profiles = parseNameList(o.profiles, "--profiles");
  if (!o.behaviours.empty()) spec.behaviours = parseNameList(o.behaviours, "--behaviours");
  if (!o.rovers.empty()) spec.rovers = parseRoversList(o.rovers);
  spec.seeds = parseSeedList(o.seeds);
  if (o.minutesOpt != nullptr && o.minutesOpt->count() > 0) spec.minutes = o.minutes;
  spec.params = o.params;
  if (o.jobs < 0) throw InputError("--jobs " + std::to_string(o.jobs) + ": must be >= 1");
  return spec;
}

void writeOutputs(const SweepReport& report, const std::filesystem::path& out, bool plots) {
  const SweepSummary summary = summarizeSweep(report.records);
  writeFileAtomic((out / "summary.md").string(), summaryMarkdown(summary));
  writeFileAtomic((out / "summary.json").string(), summaryJson(summary));
  if (!plots || summary.cells.empty()) return;
  const std::vector<std::string> series = strategiesOf(summary);
  PlotText curves{"Cubes collected over time",
                  "mean over the seeds of each strategy; band: 95 % confidence interval of the "
                  "mean (Student t)",
                  "minutes", "cubes in the collection zone"};
  drawCurvePanels(curvePanels(summary), series, curves, (out / "collected_over_time.png").string());
  PlotText bars{"Cubes collected by cube distribution and swarm size",
                "mean over the seeds of each strategy at the end of the round; whiskers: 95 % "
                "confidence interval of the mean (Student t)",
                "", "cubes collected"};
  drawBarPanels(barPanels(summary), series, bars, (out / "collected_by_distribution.png").string());
}

void runSweepCommand(const SweepCliOptions& o) {
  // Every name and parameter is checked before anything is started or written.
  const SweepPlan plan = SweepPlan::create(specFrom(o));
  for (const std::string& warning : plan.warnings())
    std::cerr << "swarmplan: warning: " << oneLine(warning) << "\n";
  std::unique_ptr<Cluster> cluster = Cluster::join();
  SweepOptions options;
  options.out = o.out;
  options.jobs = o.jobs;
  TerminalProgress progress(std::cerr, ::isatty(STDERR_FILENO) == 1);
  SweepReport report;
  try {
    report = runSweep(plan, options, *cluster, cluster->rank() == 0 ? &progress : nullptr);
    if (!report.writer) return;
    writeOutputs(report, options.out, !o.noPlots);
  } catch (const SweepSetupError&) {
    throw;  // every rank met it before any run: all stop with exit code 2
  } catch (const std::exception& e) {
    if (cluster->size() > 1) {
      // One rank failed in the middle: the others could wait for it for ever.
      std::cerr << "swarmplan: error on rank " << cluster->rank() << ": " << e.what() << "\n";
      cluster->abort(2);
    }
    throw;
  }
  std::cout << "swarmplan sweep: " << report.gridRuns << " runs in the grid, " << report.ran
            << " run now (" << report.ranks << (report.ranks == 1 ? " process" : " ranks") << " x "
            << report.jobs << (report.jobs == 1 ? " thread), " : " threads), ") << report.skipped
            << " already in runs.csv"
            << (report.droppedTornLine ? " (a torn last row was dropped and run again)" : "")
            << "\nresults in " << options.out.string() << "/ (runs.csv with "
            << report.records.size() << " rows, summary.md, summary.json"
            << (o.noPlots ? "" : ", collected_over_time.png, collected_by_distribution.png")
            << ")\n";
}

}  // namespace

void addSweepCommand(CLI::App& app) {
  auto options = std::make_shared<SweepCliOptions>();
  SweepCliOptions& o = *options;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run every combination of scenarios, world profiles, behaviours, strategies, "
      "distributions, swarm sizes and seeds in parallel, with statistics and plots.");
  sweep->footer(
      "DIR/runs.csv gets one row per finished run, flushed at once; running the same command\n"
      "again skips the runs already there (an interrupted sweep resumes). At the end runs.csv is\n"
      "rewritten in canonical order and DIR/summary.md, DIR/summary.json,\n"
      "DIR/collected_over_time.png and DIR/collected_by_distribution.png are written.\n"
      "Under `mpirun -n K swarmplan sweep ...` (or srun) the runs are spread over the K ranks and\n"
      "rank 0 writes; the rows are the same as a threaded sweep's. See docs/EXPERIMENTS.md.");
  sweep
      ->add_option("--strategies", o.strategies,
                   "comma-separated strategy names (see `swarmplan strategies`), or all")
      ->type_name("A,B,...")
      ->capture_default_str();
  sweep
      ->add_option("--distributions", o.distributions,
                   "comma-separated cube layouts: uniform, clustered, power-law")
      ->type_name("D,...")
      ->capture_default_str();
  sweep
      ->add_option("--scenarios", o.scenarios,
                   "comma-separated presets (see `swarmplan scenarios`) or YAML scenario files")
      ->type_name("S,...")
      ->capture_default_str();
  sweep
      ->add_option("--profiles", o.profiles,
                   "comma-separated world profiles: " + joinedNames(worldProfileNames()) +
                       " (see `swarmplan scenarios --profiles`; default: each scenario's own)")
      ->type_name("P,...");
  sweep
      ->add_option("--behaviours", o.behaviours,
                   "comma-separated rover behaviours: " + joinedNames(behaviourNames()) +
                       " (default: each scenario's own)")
      ->type_name("B,...");
  sweep
      ->add_option("--rovers", o.rovers,
                   "comma-separated swarm sizes (default: each scenario's own)")
      ->type_name("N,...");
  sweep->add_option("--seeds", o.seeds, "seeds: ranges and lists, e.g. 1-30 or 1,5,10-12")
      ->type_name("LIST")
      ->capture_default_str();
  o.minutesOpt = sweep
                     ->add_option("--minutes", o.minutes,
                                  "length of every round in minutes (default: each scenario's)")
                     ->type_name("M");
  sweep
      ->add_option("--param", o.params,
                   "name=value, repeatable: a scenario parameter, or strategy.NAME=VALUE for "
                   "the swept strategies that have it")
      ->type_name("NAME=VALUE");
  sweep
      ->add_option("--jobs", o.jobs,
                   "worker threads (per MPI rank); default: the machine's cores (shared among "
                   "the ranks on it)")
      ->type_name("N");
  sweep->add_option("--out", o.out, "output directory; created, or resumed when it has runs.csv")
      ->type_name("DIR")
      ->required();
  sweep->add_flag("--no-plots", o.noPlots, "skip the two PNG plots");
  sweep->callback([options] { runSweepCommand(*options); });
}

}  // namespace swarmplan::cli
