// The names of partition methods and coverage patterns, as the CLI and plan.json write them.
// Apart from the partition (CGAL) and the coverage planner so that a reader of plan.json links
// neither (tests/fuzz/).
#include <string>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/coverage/Coverage.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {

CoveragePattern parseCoveragePattern(const std::string& name) {
  if (name == "lawnmower") return CoveragePattern::Lawnmower;
  if (name == "spiral" || name == "spiral-in") return CoveragePattern::SpiralIn;
  if (name == "spiral-out") return CoveragePattern::SpiralOut;
  throw UnknownNameError("coverage: unknown pattern '" + name +
                         "' (expected lawnmower, spiral, spiral-in or spiral-out)");
}

std::string toString(CoveragePattern p) {
  switch (p) {
    case CoveragePattern::Lawnmower:
      return "lawnmower";
    case CoveragePattern::SpiralIn:
      return "spiral-in";
    case CoveragePattern::SpiralOut:
      return "spiral-out";
  }
  return "lawnmower";
}

PartitionMethod parsePartitionMethod(const std::string& name) {
  if (name == "strips") return PartitionMethod::Strips;
  if (name == "sectors") return PartitionMethod::Sectors;
  if (name == "balanced") return PartitionMethod::Balanced;
  throw UnknownNameError("unknown partition method '" + name +
                         "' (known: strips, sectors, balanced)");
}

std::string toString(PartitionMethod method) {
  switch (method) {
    case PartitionMethod::Strips:
      return "strips";
    case PartitionMethod::Sectors:
      return "sectors";
    case PartitionMethod::Balanced:
      return "balanced";
  }
  return "sectors";
}

}  // namespace swarmplan
