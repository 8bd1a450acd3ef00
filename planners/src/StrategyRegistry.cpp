#include "swarmplan/planners/StrategyRegistry.hpp"

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/AnthillStrategy.hpp"
#include "swarmplan/planners/CpfaStrategy.hpp"
#include "swarmplan/planners/DdsaStrategy.hpp"
#include "swarmplan/planners/OracleStrategy.hpp"
#include "swarmplan/planners/PartitionedStrategy.hpp"
#include "swarmplan/planners/RandomWalkStrategy.hpp"
#include "swarmplan/planners/RelayStrategy.hpp"
#include "swarmplan/planners/SmssStrategy.hpp"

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

StrategyRegistry builtinStrategies() {
  StrategyRegistry r;
  r.add(std::make_unique<TypedStrategyEntry<RandomWalkStrategy, RandomWalkParams>>(
      "random-walk",
      "reference base code: correlated random walk of 0.5 m steps, heading ~ N(theta, 0.785 rad), "
      "with site fidelity"));
  r.add(std::make_unique<TypedStrategyEntry<SmssStrategy, SmssParams>>(
      "smss",
      "switching mode stochastic search (seed III-D): waypoints U(0, 1.5 m) away from home inside "
      "2 m, towards home beyond 6 m, mode held in between (hysteresis), with site fidelity"));
  r.add(std::make_unique<TypedStrategyEntry<DdsaStrategy, DdsaParams>>(
      "ddsa",
      "distributed deterministic spiral search (Fricke et al. 2016): interleaved square spirals "
      "from home, 0.41 m apart, resuming where the rover left its spiral"));
  r.add(std::make_unique<TypedStrategyEntry<AnthillStrategy, AnthillParams>>(
      "anthill",
      "stochastic anthill search (seed III-C): 0.6096 m steps along the jittered heading plus the "
      "descent of a potential over the swarm's visited points within 1.5 m plus an outward push, "
      "visited points shared over the bus"));
  r.add(std::make_unique<TypedStrategyEntry<CpfaStrategy, CpfaParams>>(
      "cpfa",
      "central-place foraging algorithm (Hecker & Moses 2015): travel, correlated random walk, "
      "site fidelity and decaying virtual pheromones, with the published parameter set"));
  r.add(std::make_unique<TypedStrategyEntry<OracleStrategy, OracleParams, true>>(
      "oracle",
      "upper bound, simulation only: knows where every cube lies and fetches the nearest one no "
      "other rover has claimed"));
  r.add(std::make_unique<TypedStrategyEntry<PartitionedStrategy, PartitionedParams>>(
      "partitioned",
      "N-partitioned deterministic search (seed III-A): a lawnmower path in each rover's part "
      "(sectors by default), resuming where the rover left it; the unswept remainder is "
      "re-partitioned when a rover finishes or falls silent"));
  r.add(std::make_unique<TypedStrategyEntry<RelayStrategy, RelayParams>>(
      "relay",
      "relay team hybrid search (seed III-B): search rovers sweep the side parts and leave cubes "
      "at the central band's edge; drop-off rovers work that queue, nearest first, and search "
      "the band at random; finished search rovers join them"));
  return r;
}

}  // namespace swarmplan
