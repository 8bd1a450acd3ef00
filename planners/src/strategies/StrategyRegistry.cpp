#include "swarmplan/planners/strategies/StrategyRegistry.hpp"

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

void StrategyRegistry::add(std::unique_ptr<StrategyEntry> entry) {
  entries_.push_back(std::move(entry));
}

std::unique_ptr<StrategyParameters> StrategyEntry::parameters(
    const StrategyAssignments& assignments) const {
  std::unique_ptr<StrategyParameters> values = defaults();
  ParameterTable table;
  values->describe(table, "strategy.");
  for (const auto& [name, value] : assignments) {
    const std::string full = name.rfind("strategy.", 0) == 0 ? name : "strategy." + name;
    if (!table.has(full))
      throw UnknownNameError("strategy parameter '" + name + "' is not a parameter of '" +
                             this->name() + "'");
    table.set(full, value);
  }
  return values;
}

std::vector<std::string> StrategyEntry::parameterNames() const {
  std::unique_ptr<StrategyParameters> values = defaults();
  ParameterTable table;
  values->describe(table, "strategy.");
  std::vector<std::string> names;
  for (const ParameterTable::Entry& e : table.entries()) names.push_back(e.name);
  return names;
}

const StrategyEntry& StrategyRegistry::get(const std::string& name) const {
  for (const auto& e : entries_)
    if (e->name() == name) return *e;
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e->name();
  throw UnknownNameError("unknown strategy '" + name + "' (known: " + known + ")");
}

std::vector<std::string> StrategyRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e->name());
  return out;
}

}  // namespace swarmplan
