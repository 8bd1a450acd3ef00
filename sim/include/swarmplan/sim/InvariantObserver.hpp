#pragma once
// InvariantObserver: a WorldObserver that checks, after every tick, what must hold of a world
// whatever its inputs (the soak, docs/RELIABILITY.md):
//  - cubes are conserved: as many as at the first check, each in exactly one state (on the
//    ground outside the zone, carried, or collected inside the zone), and the World's own
//    running counts (collected(), carried()) equal those states counted;
//  - a carried cube's carrier holds it (RoverTruth::carriedCube) and it sits at that rover's
//    gripper point (body.gripper_reach ahead of the centre), within `gripperTolerance`; a rover
//    holds only a cube that is carried by it;
//  - every rover's pose and velocities are finite, its centre is in the field's free area and
//    its contact disc (body.contact_radius) is clear of every wall and rock edge less
//    `contactTolerance`: the test the World itself makes of a start pose and of a resolved
//    contact (StaticObstacles::clearOf, on the same edges);
//  - every cube on the ground has a finite centre in the field's free area (neither outside
//    the walls nor inside a rock).
// A violation records its tick, time, rover or cube and what failed; every one is counted, the
// first `maxRecorded` kept. Observing never changes the world (the edges are its own copy).
// Field frame, metres, seconds. Not thread-safe; one observer per World.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/sim/WorldState.hpp"

namespace swarmplan {

struct InvariantOptions {
  double contactTolerance = 1e-6;  ///< m a rover's disc may reach into a wall or rock
  double gripperTolerance = 1e-6;  ///< m between a carried cube and its gripper point
  std::size_t maxRecorded = 100;   ///< violations kept (all are counted)
};

struct InvariantViolation {
  long tick = 0;
  double time = 0.0;  ///< s
  int rover = -1;     ///< rover index, -1 when the violation is not a rover's
  int cube = -1;      ///< cube index, -1 when it is not a cube's
  std::string what;
};

/// "tick 12 (t = 1.2 s) rover 3: <what>" (the rover or cube part only when set).
[[nodiscard]] std::string describeViolation(const InvariantViolation& violation);

/// One tick's ground truth as the checker reads it; World gives it with TickTruth::of.
struct TickTruth {
  long tick = 0;
  double time = 0.0;  ///< s
  const std::vector<RoverTruth>* rovers = nullptr;
  const std::vector<CubeTruth>* cubes = nullptr;
  int collected = 0;  ///< the World's running count (World::collected())
  int carried = 0;    ///< World::carried()

  [[nodiscard]] static TickTruth of(const World& world);
};

class InvariantObserver final : public WorldObserver {
 public:
  explicit InvariantObserver(InvariantOptions options = {});
  ~InvariantObserver() override;
  InvariantObserver(const InvariantObserver&) = delete;
  InvariantObserver& operator=(const InvariantObserver&) = delete;

  /// check(world.field(), world.params(), TickTruth::of(world)).
  void afterTick(const World& world) override;
  /// Checks one tick's truth of a world on `field` with `params`; the first call sets the
  /// number of cubes to conserve and copies the field's edges.
  void check(const Field& field, const WorldParams& params, const TickTruth& truth);

  [[nodiscard]] long ticksChecked() const { return ticks_; }
  [[nodiscard]] long roverTicksChecked() const { return roverTicks_; }
  [[nodiscard]] long violationCount() const { return violationCount_; }
  [[nodiscard]] const std::vector<InvariantViolation>& violations() const { return violations_; }

 private:
  struct Geometry;
  void fail(const TickTruth& truth, int rover, int cube, std::string what);

  InvariantOptions options_;
  std::unique_ptr<Geometry> geometry_;
  long cubesTotal_ = -1;
  long ticks_ = 0;
  long roverTicks_ = 0;
  long violationCount_ = 0;
  std::vector<InvariantViolation> violations_;
};

}  // namespace swarmplan
