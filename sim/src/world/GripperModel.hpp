#pragma once
// GripperModel: each rover's gripper as a timed state machine (docs/SIMULATOR.md):
//   Open/Empty --Close--> Closing --closeTime--> grab decided --liftTime--> Holding | Empty
//   Closing/Holding/Empty --Open--> Opening --openTime--> Open (a held cube is released)
// A grab takes the cube nearest the gripper point within graspRadius, with probability
// successProbability (drawn from the rover's own gripper stream); a release puts the cube on
// the ground at the gripper point, or as far out along the rover's axis as walls and rocks
// allow. A state is reached by the end of the tick in which its time elapses. Seconds, metres.
// Not thread-safe.

#include <cstdint>
#include <optional>
#include <vector>

#include "CubeStore.hpp"
#include "StaticObstacles.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/sim/WorldState.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan::detail {

class GripperModel {
 public:
  GripperModel() = default;
  /// One gripper per rover, each drawing from the stream (seed, Gripper, rover index).
  GripperModel(const GripperParams& params, double graspRadius, double cubeSize, std::uint64_t seed,
               int rovers);

  [[nodiscard]] const GripperParams& params() const { return params_; }
  [[nodiscard]] GripperState state(int rover) const { return grippers_[rover].state; }

  /// Rover `rover`'s gripper over the tick [t, tEnd]: the tick's command, if any, then the
  /// timed transitions. `gripperPoint` is where the gripper is now, before the tick's motion
  /// (a grabbed cube is taken there); pickups, failed grabs and drop-offs are counted in `truth`.
  void step(int rover, std::optional<GripperCommand> command, double t, double tEnd,
            RoverTruth& truth, const Vec2& gripperPoint, CubeStore& cubes,
            StaticObstacles& statics);

 private:
  struct Gripper {
    Rng rng;
    GripperState state = GripperState::Open;
    double since = 0.0;  ///< s, start of the current timed transition
    bool grabDecided = false;
  };
  void decideGrab(int rover, RoverTruth& truth, const Vec2& gripperPoint, CubeStore& cubes);
  void release(RoverTruth& truth, const Vec2& gripperPoint, CubeStore& cubes,
               StaticObstacles& statics) const;

  GripperParams params_;
  double graspRadius_ = 0.0;
  double cubeSize_ = 0.0;
  std::vector<Gripper> grippers_;
};

}  // namespace swarmplan::detail
