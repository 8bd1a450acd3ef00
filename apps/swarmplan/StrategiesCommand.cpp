// `swarmplan strategies`: every search strategy with its description and parameters.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "Commands.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"

namespace swarmplan::cli {

namespace {

std::string typeName(const ParameterTable::Value& v) {
  if (std::holds_alternative<double*>(v)) return "real";
  if (std::holds_alternative<int*>(v)) return "integer";
  if (std::holds_alternative<bool*>(v)) return "boolean";
  return "text";
}

void printStrategies(const std::string& only) {
  StrategyRegistry registry = builtinStrategies();
  std::vector<std::string> names = registry.names();
  if (!only.empty()) {
    (void)registry.get(only);  // throws UnknownNameError listing the known names
    names = {only};
  }
  for (const std::string& name : names) {
    const StrategyEntry& entry = registry.get(name);
    const std::unique_ptr<StrategyParameters> defaults = entry.defaults();
    ParameterTable table;
    defaults->describe(table, "strategy.");
    std::cout << name << "\n  " << entry.description() << "\n";
    if (table.entries().empty()) {
      std::cout << "  (no parameters)\n\n";
      continue;
    }
    std::size_t width = 0;
    for (const auto& e : table.entries()) width = std::max(width, e.name.size());
    std::cout << "  parameters (set with --param NAME=VALUE):\n";
    for (const auto& e : table.entries()) {
      const std::string unit = e.unit.empty() ? "" : " " + e.unit;
      std::cout << "    " << std::left << std::setw(static_cast<int>(width)) << e.name
                << "  default " << table.get(e.name) << unit << " (" << typeName(e.value) << ")  "
                << e.help << "\n";
    }
    std::cout << "\n";
  }
}

}  // namespace

void addStrategiesCommand(CLI::App& app) {
  auto only = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "strategies", "List the search strategies with their descriptions and parameters.");
  cmd->add_option("name", *only, "show only this strategy");
  cmd->callback([only] { printStrategies(*only); });
}

}  // namespace swarmplan::cli
