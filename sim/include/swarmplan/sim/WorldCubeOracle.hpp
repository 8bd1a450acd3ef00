#pragma once
// WorldCubeOracle: the simulator's ground truth behind CubeOracle, for the `oracle` upper bound
// only: the true positions of the cubes that lie on the field outside the collection zone and
// are not held (CubeState::Field), in cube order, read from the World at the time of the call.
// It keeps a reference to the World, which must outlive every call. Not thread-safe.

#include <vector>

#include "swarmplan/planners/strategies/SearchStrategy.hpp"
#include "swarmplan/sim/World.hpp"

namespace swarmplan {

class WorldCubeOracle final : public CubeOracle {
 public:
  explicit WorldCubeOracle(const World& world) : world_(world) {}
  void cubesOutsideZone(std::vector<Vec2>& out) const override;

 private:
  const World& world_;
};

}  // namespace swarmplan
