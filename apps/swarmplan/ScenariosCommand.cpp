// `swarmplan scenarios`: the scenario presets; with --parameters, every scenario parameter that
// scenario files and `swarmplan sim --param` may set; with --profiles, the world profiles, their
// sources and the values they set.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "Commands.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

namespace swarmplan::cli {

namespace {

struct ScenariosOptions {
  bool parameters = false;
  bool profiles = false;
  std::string scenario = "swarmathon-prelim";
};

void printPresets() {
  for (const ArenaPreset& p : arenaPresets()) {
    std::cout << p.name << "\n  " << p.description << "\n  " << p.arena.side << " m x "
              << p.arena.side << " m, " << p.rovers << " rovers, " << p.minutes << " min";
    if (p.arena.rocks > 0) std::cout << ", " << p.arena.rocks << " rocks";
    std::cout << "\n\n";
  }
  std::cout << "Use a preset with `swarmplan sim --scenario NAME`, or write a scenario file\n"
               "(docs/SCENARIOS.md) and pass its path.\n";
}

void printParameters(const std::string& presetOrPath) {
  Scenario scenario = loadScenario(presetOrPath);
  ParameterTable table;
  scenario.describe(table);
  std::size_t width = 0;
  for (const auto& e : table.entries()) width = std::max(width, e.name.size());
  std::cout << "parameters of scenario '" << presetOrPath << "' (name, value, unit, help):\n";
  for (const auto& e : table.entries()) {
    std::cout << "  " << std::left << std::setw(static_cast<int>(width)) << e.name << "  "
              << table.get(e.name) << (e.unit.empty() ? "" : " " + e.unit) << "  " << e.help
              << "\n";
  }
}

void printProfiles() {
  // Name, description, source, then every value with its status and source (C read in the
  // source, D derived, U unconfirmed, F fitted: ../shared/spec/COMPETITION_SIM.md).
  for (const WorldProfile& p : worldProfiles()) {
    std::size_t width = 0;
    for (const ProfileValue& v : p.values)
      width = std::max(width, v.name.size() + v.value.size() + 3);
    std::cout << p.name << "\n  " << p.description << "\n  source: " << p.source << "\n";
    for (const ProfileValue& v : p.values)
      std::cout << "    " << std::left << std::setw(static_cast<int>(width))
                << (v.name + " = " + v.value) << "  " << v.status << "  " << v.source << "\n";
    std::cout << "\n";
  }
  std::cout
      << "Status: C read in the source, D derived, U unconfirmed, F fitted (scripts/calibrate).\n"
         "Choose one with `swarmplan sim --profile NAME` or `profile: NAME` in a scenario\n"
         "file; parameters set afterwards (the file's params:, --param) override it.\n";
}

}  // namespace

void addScenariosCommand(CLI::App& app) {
  auto options = std::make_shared<ScenariosOptions>();
  CLI::App* cmd =
      app.add_subcommand("scenarios", "List the scenario presets with their descriptions.");
  cmd->add_flag("--parameters", options->parameters,
                "list every scenario parameter (name, value, unit, help) instead");
  cmd->add_flag("--profiles", options->profiles,
                "list the world profiles with every value, its status and its source instead");
  cmd->add_option("--scenario", options->scenario,
                  "with --parameters: the preset or scenario file whose values to show")
      ->capture_default_str();
  cmd->callback([options] {
    if (options->profiles) {
      printProfiles();
    } else if (options->parameters) {
      printParameters(options->scenario);
    } else {
      printPresets();
    }
  });
}

}  // namespace swarmplan::cli
