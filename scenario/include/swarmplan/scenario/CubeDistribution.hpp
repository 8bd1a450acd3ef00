#pragma once
// The competition's cube distributions by name (the simulator's CubeLayout places them).

#include <string>

namespace swarmplan {

enum class CubeDistribution { Uniform, Clustered, PowerLaw };

/// "uniform", "clustered", "power-law"; throws UnknownNameError otherwise.
[[nodiscard]] CubeDistribution parseDistribution(const std::string& name);
[[nodiscard]] std::string toString(CubeDistribution d);

}  // namespace swarmplan
