// `swarmplan export`: write a plan's routes in the formats rovers, ground stations and GIS
// tools load (docs/EXPORT.md). Thin: parse, call exportPlan, write every file or none.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "Commands.hpp"
#include "StagedFiles.hpp"
#include "swarmplan/formats/Export.hpp"
#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"

namespace swarmplan::cli {

namespace {

namespace fs = std::filesystem;

struct ExportArgs {
  std::string plan;
  std::string format;
  std::string rover = "all";
  std::string datum;
  double speed = 0.0;
  std::string out;
  const CLI::Option* speedOpt = nullptr;
};

// --rover: "all" or one rover index.
std::optional<int> parseRover(const std::string& text) {
  if (text == "all") return std::nullopt;
  std::size_t used = 0;
  int rover = -1;
  try {
    rover = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || rover < 0)
    throw InputError("--rover '" + text + "': expected a rover index >= 0 or 'all'");
  return rover;
}

// PATH with "-rover<I>" before its extension: mission.plan -> mission-rover2.plan.
std::string perRoverPath(const std::string& out, int rover) {
  const fs::path p(out);
  return (p.parent_path() /
          (p.stem().string() + "-rover" + std::to_string(rover) + p.extension().string()))
      .string();
}

void runExport(const ExportArgs& a) {
  const ExportFormat format = parseExportFormat(a.format);
  const std::optional<int> rover = parseRover(a.rover);
  if (a.out.empty()) throw InputError("--out: empty file name");
  ExportOptions options;
  if (!a.datum.empty()) options.datum = parseDatum(a.datum);
  if (a.speedOpt->count() > 0) {
    if (!(std::isfinite(a.speed) && a.speed > 0.0))
      throw InputError("--speed: must be a finite number > 0 m/s");
    options.speed = a.speed;
  }
  options.plannedSpeed = DriveParams{}.cruiseSpeed;

  const Plan plan = planFromJson(readTextFile(a.plan), a.plan);
  // A plan of a geographic field carries its datum; --datum overrides it.
  if (!options.datum) options.datum = plan.datum;
  if (needsDatum(format) && !options.datum)
    throw InputError("--format " + toString(format) +
                     " needs --datum LAT,LON[,ALT] (the WGS84 position of the field origin; "
                     "plans of geographic fields carry their own)");
  std::vector<int> selected;
  if (rover) {
    selected.push_back(*rover);
  } else {
    for (const RoverRoute& r : plan.routes) selected.push_back(r.rover);
  }

  // Everything is rendered before anything is written.
  std::vector<std::pair<std::string, std::string>> outputs;  // path, content
  if (holdsManyRovers(format) || rover) {
    outputs.emplace_back(a.out, exportPlan(plan, format, selected, options));
  } else {
    for (int r : selected)
      outputs.emplace_back(perRoverPath(a.out, r), exportPlan(plan, format, {r}, options));
  }
  StagedFiles files;
  for (const auto& [path, content] : outputs) files.write(path, content);
  files.commit();
  for (const auto& [path, content] : outputs)
    std::cout << "wrote " << path << " (" << toString(format) << ", " << content.size()
              << " bytes)\n";
}

}  // namespace

void addExportCommand(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  std::string formats;
  for (ExportFormat f : exportFormats()) formats += (formats.empty() ? "" : ", ") + toString(f);
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a plan's routes in a format rovers and ground stations load (docs/EXPORT.md).\n"
      "geojson, kml and csv hold every selected rover in one file; qgc-plan, qgc-wpl and "
      "ros-path hold one rover, so --rover all writes one file per rover, named after --out "
      "with -rover<I> before the extension (mission.plan -> mission-rover0.plan, ...).");
  cmd->add_option("--plan", args->plan, "plan.json written by `swarmplan partition`")->required();
  cmd->add_option("--format", args->format, "output format: " + formats)->required();
  cmd->add_option("--rover", args->rover, "rover index, or all")->capture_default_str();
  cmd->add_option("--datum", args->datum,
                  "WGS84 position of the field origin: LAT,LON[,ALT] in degrees and metres "
                  "(default: the plan's own, stored for a geographic field); required by "
                  "qgc-plan, qgc-wpl and kml, makes geojson geographic, not used by csv and "
                  "ros-path");
  args->speedOpt = cmd->add_option(
      "--speed", args->speed,
      "commanded ground speed in m/s: a DO_CHANGE_SPEED item (qgc-plan, qgc-wpl) and "
      "qgc-plan's cruiseSpeed");
  cmd->add_option("--out", args->out, "file to write (see above for --rover all)")->required();
  cmd->callback([args]() { runExport(*args); });
}

}  // namespace swarmplan::cli
