#include "swarmplan/planners/plan/Plan.hpp"

#include <algorithm>
#include <cmath>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/WorkLimits.hpp"
#include "swarmplan/planners/coverage/Coverage.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {

void checkPlanRequest(const Field& field, int rovers, const PartitionOptions& partition,
                      const CoverageOptions& coverage) {
  const std::string where = "plan for field '" + field.name() + "'";
  if (rovers < 1)
    throw InputError(where + ": rovers must be at least 1, got " + std::to_string(rovers));
  if (rovers > limits::kMaxPlanParts)
    throw InputError(where + ": " + std::to_string(rovers) + " rovers; a plan has at most " +
                     std::to_string(limits::kMaxPlanParts) + " parts");
  if (!(coverage.swathWidth > 0.0) || !std::isfinite(coverage.swathWidth))
    throw InputError(where + ": swath must be positive, got " + formatNumber(coverage.swathWidth));
  if (!(partition.swathWidth > 0.0) || !std::isfinite(partition.swathWidth))
    throw InputError(where + ": partition swath must be positive, got " +
                     formatNumber(partition.swathWidth));
  if (!(coverage.inset >= 0.0) || !std::isfinite(coverage.inset))
    throw InputError(where + ": inset must be zero or positive, got " +
                     formatNumber(coverage.inset));
  if (coverage.heading && !std::isfinite(*coverage.heading))
    throw InputError(where + ": heading must be finite");
  // The partition contract's limit: no part smaller than a swath squared.
  const double swath = std::max(coverage.swathWidth, partition.swathWidth);
  if (field.area() / rovers < swath * swath)
    throw InputError(where + ": " + std::to_string(rovers) + " rovers is too many for " +
                     formatNumber(field.area()) + " m^2 with a " + formatNumber(swath) +
                     " m swath (each part would be smaller than a swath squared)");
  // n square parts of the field's area are each sqrt(area / n) across: the swath lines of all
  // parts together, before any is planned.
  const double lines = std::sqrt(field.area() * rovers) / coverage.swathWidth;
  if (lines > limits::kMaxSweepLines)
    throw InputError(where + ": a " + formatNumber(coverage.swathWidth) + " m swath over " +
                     formatNumber(field.area()) + " m^2 in " + std::to_string(rovers) +
                     " parts is about " + formatNumber(lines) +
                     " swath lines; a plan has at most " + formatNumber(limits::kMaxSweepLines));
}

Plan makePlan(const Field& field, int rovers, const PartitionOptions& partition,
              const CoverageOptions& coverage) {
  checkPlanRequest(field, rovers, partition, coverage);

  Plan plan;
  plan.fieldName = field.name();
  plan.fieldRegion = field.region();
  plan.zone = field.optionalZone();
  plan.coverage = coverage;
  plan.partition = partitionField(field, rovers, partition);

  plan.paths.reserve(plan.partition.parts.size());
  for (const Part& part : plan.partition.parts) {
    Vec2 start = field.home();
    if (part.rover >= 0 && static_cast<std::size_t>(part.rover) < partition.starts.size())
      start = partition.starts[static_cast<std::size_t>(part.rover)].position;
    plan.paths.push_back(planCoverage(part.pieces, coverage, start));
  }

  for (int r = 0; r < rovers; ++r) {
    for (std::size_t i = 0; i < plan.partition.parts.size(); ++i) {
      if (plan.partition.parts[i].rover != r) continue;
      plan.routes.push_back({r, static_cast<int>(i), plan.paths[i].waypoints});
      break;
    }
  }
  return plan;
}

}  // namespace swarmplan
