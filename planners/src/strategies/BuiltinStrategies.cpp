// The strategies the CLI registers (builtinStrategies). Apart from the registry itself so that
// code that only resolves scenarios links none of the strategies (tests/fuzz/).
#include <memory>

#include "swarmplan/planners/strategies/AnthillStrategy.hpp"
#include "swarmplan/planners/strategies/CpfaStrategy.hpp"
#include "swarmplan/planners/strategies/DdsaStrategy.hpp"
#include "swarmplan/planners/strategies/OracleStrategy.hpp"
#include "swarmplan/planners/strategies/PartitionedStrategy.hpp"
#include "swarmplan/planners/strategies/RandomWalkStrategy.hpp"
#include "swarmplan/planners/strategies/RelayStrategy.hpp"
#include "swarmplan/planners/strategies/SmssStrategy.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"

namespace swarmplan {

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
