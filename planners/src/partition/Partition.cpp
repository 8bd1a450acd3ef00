// Partition plans: the checks, the assignment of rovers to parts, and partitionField, which
// cuts the field (PartitionArrangement.cpp) and certifies the parts (PartitionCertificate.cpp).
// The re-partition of what is left is in Repartition.cpp, the relay layout in RelayLayout.cpp.
// No CGAL in this file. See docs/PARTITION.md.
#include "swarmplan/planners/partition/Partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "PartitionDetail.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

namespace partition_detail {

double distanceToPieces(const std::vector<PolygonWithHoles>& pieces, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const PolygonWithHoles& piece : pieces) {
    if (contains(piece, p)) return 0.0;
    best = std::min(best, distanceToBoundary(piece, p));
  }
  return best;
}

// Rovers (rows) to parts (columns) by least total distance from the rover's start to the
// nearest point of the part; extra rovers get dummy columns (no part).
void assignRovers(std::vector<Part>& parts, const std::vector<Pose2>& starts) {
  if (starts.empty()) return;
  const std::size_t size = std::max(parts.size(), starts.size());
  std::vector<std::vector<double>> cost(size, std::vector<double>(size, 0.0));
  for (std::size_t r = 0; r < starts.size(); ++r)
    for (std::size_t p = 0; p < parts.size(); ++p)
      cost[r][p] = distanceToPieces(parts[p].pieces, starts[r].position);
  const std::vector<int> assignment = hungarianAssignment(cost);
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const auto p = static_cast<std::size_t>(assignment[r]);
    if (p < parts.size()) parts[p].rover = static_cast<int>(r);
  }
}

RingSet ringsOf(const PolygonWithHoles& p) {
  RingSet rings{p.outer};
  for (const Ring& h : p.holes) rings.push_back(h);
  return rings;
}

void checkOptions(const PartitionOptions& options, const std::string& where) {
  if (!(options.swathWidth > 0.0) || !std::isfinite(options.swathWidth))
    throw InputError(where + ": swathWidth must be a positive number of metres, got " +
                     formatNumber(options.swathWidth));
  if (options.heading && !std::isfinite(*options.heading))
    throw InputError(where + ": heading must be finite");
}

void checkCount(int n, double freeArea, double swath, const std::string& fieldName) {
  if (n < 1) throw InputError("--rovers " + std::to_string(n) + ": at least one rover is needed");
  const double swath2 = swath * swath;
  if (freeArea / n < swath2) {
    const double most = std::floor(freeArea / swath2);
    throw InputError("--rovers " + std::to_string(n) + " is too many for a field of " +
                     formatNumber(freeArea) + " m^2 (" + fieldName + "): each part would be " +
                     formatNumber(freeArea / n) + " m^2, less than a swath squared (" +
                     formatNumber(swath2) + " m^2); use at most " + formatNumber(most) + " rovers");
  }
}

}  // namespace partition_detail

using namespace partition_detail;

PartitionPlan partitionField(const Field& field, int n, const PartitionOptions& options) {
  checkOptions(options, "partition of " + field.name());
  checkCount(n, field.area(), options.swathWidth, field.name());
  if (!options.starts.empty() && options.starts.size() != static_cast<std::size_t>(n))
    throw InputError("partition of " + field.name() + ": " + std::to_string(options.starts.size()) +
                     " start poses for " + std::to_string(n) + " rovers");
  const RingSet rings = ringsOf(field.region());
  PartitionPlan plan;
  plan.method = options.method;
  plan.parts = partitionRings(rings, n, options.method, options, field.home());
  assignRovers(plan.parts, options.starts);
  plan.certificate = certify(plan.parts, ExactRegion(rings));
  return plan;
}

}  // namespace swarmplan
