#include "swarmplan/scenario/CubeDistribution.hpp"

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

CubeDistribution parseDistribution(const std::string& name) {
  if (name == "uniform") return CubeDistribution::Uniform;
  if (name == "clustered") return CubeDistribution::Clustered;
  if (name == "power-law") return CubeDistribution::PowerLaw;
  throw UnknownNameError("unknown cube distribution '" + name +
                         "' (known: uniform, clustered, power-law)");
}

std::string toString(CubeDistribution d) {
  switch (d) {
    case CubeDistribution::Uniform:
      return "uniform";
    case CubeDistribution::Clustered:
      return "clustered";
    case CubeDistribution::PowerLaw:
      return "power-law";
  }
  return "unknown";
}

}  // namespace swarmplan
