#pragma once
// Plan: a partition plan with a coverage path per part: what `swarmplan partition` writes as
// plan.json (docs/PLAN_FORMAT.md; the file is read and written by swarmplan/formats/PlanFile.hpp)
// and what the simulator, the exporters and the rover driver read. Local field-frame metres; a plan
// of a field read in geographic coordinates keeps the datum it was projected about, and its exports
// default to it.

#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Datum.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/planners/coverage/Coverage.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {

struct RoverRoute {
  int rover = 0;
  int part = 0;
  std::vector<Vec2> waypoints;
};

struct Plan {
  std::string fieldName;
  PolygonWithHoles fieldRegion;
  std::optional<CollectionZone> zone;  ///< none: a plan of a field without a collection zone
  std::optional<Datum> datum;          ///< the field origin's WGS84 position, when known
  PartitionPlan partition;
  CoverageOptions coverage;
  std::vector<CoveragePath> paths;  ///< one per part, same order as partition.parts
  std::vector<RoverRoute> routes;   ///< one per rover, sorted by rover
};

/// Checks what makePlan checks first, without planning: rovers in [1, limits::kMaxPlanParts],
/// a finite positive swath, a part no smaller than a swath squared, at most
/// limits::kMaxSweepLines swath lines over all parts; throws InputError. Cheap: callers run it
/// before building anything per rover (start poses).
void checkPlanRequest(const Field& field, int rovers, const PartitionOptions& partition,
                      const CoverageOptions& coverage);
/// Partitions the field and plans a coverage path in each part (checkPlanRequest first).
[[nodiscard]] Plan makePlan(const Field& field, int rovers, const PartitionOptions& partition,
                            const CoverageOptions& coverage);

}  // namespace swarmplan
