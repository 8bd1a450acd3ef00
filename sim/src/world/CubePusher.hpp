#pragma once
// CubePusher: rover bodies push loose cubes out of the way. A cube whose centre lies under a
// rover's body (a length x width rectangle at its pose) after the tick's motion leaves through
// the nearest side of the body that leads to free ground, at the nearest spot along that side
// that is a cube apart from every other cube (cubes are solid), or through the nearest open side
// when a crowd leaves no such spot. Rovers that did not move push nothing. Field frame, metres.
// Not thread-safe.

#include <vector>

#include "CubeStore.hpp"
#include "StaticObstacles.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/sim/WorldState.hpp"

namespace swarmplan::detail {

class CubePusher {
 public:
  CubePusher() = default;
  CubePusher(const RoverBodyParams& body, double cubeSize);

  /// Pushes the cubes under each rover of `truth` (poses after the tick's motion; `previous`
  /// at its start; `headings` the unit headings of the current poses) out from under it.
  void push(const std::vector<RoverTruth>& truth, const std::vector<Pose2>& previous,
            const std::vector<Vec2>& headings, CubeStore& cubes, StaticObstacles& statics);
  /// How many cubes lay under each rover's body at the last push (before pushing them out);
  /// -1 for a rover that did not move (it pushed nothing).
  [[nodiscard]] const std::vector<int>& underBody() const { return underBody_; }

 private:
  RoverBodyParams body_;
  double cubeSize_ = 0.0;
  std::vector<int> scratch_;  ///< the cubes under one rover
  std::vector<int> underBody_;
};

}  // namespace swarmplan::detail
