// `swarmplan view`: one self-contained HTML page (docs/VIEWER.md) of a run folder, of a plan
// or of a sweep folder, written all or nothing.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "Commands.hpp"
#include "RunReplayPage.hpp"
#include "StagedFiles.hpp"
#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/planners/plan/Plan.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/viewer/ReplayFile.hpp"
#include "swarmplan/viewer/ViewerPages.hpp"

namespace swarmplan::cli {

namespace fs = std::filesystem;

std::string runReplayPage(const std::string& summaryJson, const std::string& traceCsv,
                          const std::string& traceSource, const Field& field,
                          const ReplayLog* replay) {
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(summaryJson);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("summary.json: " + std::string(e.what()));
  }
  if (!summary.is_object() || !summary.contains("sim_seconds") ||
      !summary["sim_seconds"].is_number())
    throw InputError("summary.json: not a run's summary (no sim_seconds)");
  // The world's numbers as the run had them; unknown or missing names keep their defaults.
  WorldParams world;
  ParameterTable table;
  world.describe(table);
  if (summary.contains("parameters") && summary["parameters"].is_object())
    for (const auto& [name, value] : summary["parameters"].items())
      if (table.has(name) && (value.is_number() || value.is_boolean()))
        table.set(name, value.dump());
  viewer::RunPageInput input;
  input.title = summary.value("scenario", std::string("run")) + ", " +
                summary.value("strategy", std::string("?")) + ", " +
                std::to_string(summary.value("rovers", 0)) + " rovers, seed " +
                std::to_string(summary.value("seed", 0ULL));
  input.summaryJson = summaryJson;
  input.traceCsv = traceCsv;
  input.traceSource = traceSource;
  input.field = &field;
  input.world = world;
  input.replay = replay;
  const std::string page = viewer::runPage(input);
  // A trace cut at a frame boundary still parses: it must reach the end of the run.
  const std::size_t lastLine = traceCsv.rfind('\n', traceCsv.size() - 2);
  const double lastT = std::stod(traceCsv.substr(lastLine + 1));
  const double simSeconds = summary["sim_seconds"].get<double>();
  const double slack = std::max(world.traceInterval, world.tick) + 1e-6;
  if (lastT + slack < simSeconds)
    throw InputError(traceSource + ": truncated (it ends at t = " + std::to_string(lastT) +
                     " s, the run at " + std::to_string(simSeconds) + " s)");
  return page;
}

namespace {

struct ViewArgs {
  std::string run, plan, sweep, out;
};

std::string readRunFile(const fs::path& dir, const std::string& name) {
  const fs::path p = dir / name;
  if (!fs::is_regular_file(p))
    throw InputError(dir.string() + ": not a run folder (no " + name +
                     "; `swarmplan sim --out DIR` writes one)");
  return readTextFile(p.string());
}

std::string withExtension(const std::string& path, const std::string& ext) {
  return fs::path(path).replace_extension(ext).string();
}

void runView(const ViewArgs& a) {
  const int given = !a.run.empty() + !a.plan.empty() + !a.sweep.empty();
  if (given != 1) throw InputError("give exactly one of --run DIR, --plan FILE or --sweep DIR");
  std::string out = a.out;
  std::string page;
  if (!a.run.empty()) {
    const fs::path dir(a.run);
    if (!fs::is_directory(dir)) throw InputError(a.run + ": not a run folder (not a directory)");
    const std::string summary = readRunFile(dir, "summary.json");
    const std::string trace = readRunFile(dir, "trace.csv");
    if (!fs::is_regular_file(dir / "coverage.json"))
      throw InputError(a.run + ": not a run folder (no coverage.json, which holds the field)");
    const CoverageGrid grid = CoverageGrid::load((dir / "coverage.json").string());
    std::optional<ReplayLog> replay;
    if (fs::is_regular_file(dir / "replay.bin"))
      replay = viewer::decodeReplay(readTextFile((dir / "replay.bin").string()),
                                    (dir / "replay.bin").string());
    page = runReplayPage(summary, trace, (dir / "trace.csv").string(), grid.field(),
                         replay ? &*replay : nullptr);
    if (out.empty()) out = (dir / "replay.html").string();
  } else if (!a.plan.empty()) {
    const Plan plan = planFromJson(readTextFile(a.plan), a.plan);
    page = viewer::planPage(
        plan, "plan: " + plan.fieldName + ", " + std::to_string(plan.routes.size()) + " rovers");
    if (out.empty()) out = withExtension(a.plan, ".html");
  } else {
    const fs::path dir(a.sweep);
    if (!fs::is_directory(dir) || !fs::is_regular_file(dir / "summary.json"))
      throw InputError(
          a.sweep +
          ": not a sweep folder (no summary.json; `swarmplan sweep --out DIR` writes one)");
    page = viewer::sweepPage(readTextFile((dir / "summary.json").string()),
                             "sweep: " + dir.filename().string(), (dir / "summary.json").string());
    if (out.empty()) out = (dir / "sweep.html").string();
  }
  StagedFiles files;
  files.write(out, page);
  files.commit();
  std::cout << "wrote " << out << " (" << page.size() << " bytes)\n";
}

}  // namespace

void addViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write one self-contained HTML page that shows a run (a replay), a plan or a sweep in a "
      "browser, from file://, with no network access (docs/VIEWER.md).");
  cmd->footer(
      "--run DIR: the folder `swarmplan sim --out DIR` wrote; with DIR/replay.bin (sim --replay)\n"
      "the page also shows cubes, the shared map and camera coverage. Default --out:\n"
      "DIR/replay.html, PLAN.html beside the plan, DIR/sweep.html. Open the page with\n"
      "#t=SECONDS to show that moment. On any error nothing is written.");
  cmd->add_option("--run", args->run, "a run folder (summary.json, trace.csv, coverage.json)")
      ->type_name("DIR");
  cmd->add_option("--plan", args->plan, "plan.json written by `swarmplan partition`")
      ->type_name("FILE");
  cmd->add_option("--sweep", args->sweep, "a sweep folder (its summary.json)")->type_name("DIR");
  cmd->add_option("--out", args->out, "the HTML file to write")->type_name("FILE.html");
  cmd->callback([args] { runView(*args); });
}

}  // namespace swarmplan::cli
