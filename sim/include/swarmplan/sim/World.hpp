#pragma once
// World: the kinematic simulator's ground truth. Walls and rocks from the Field, cubes, rovers
// with skid-steer kinematics and their sensors. One tick (WorldParams::tick, 0.1 s) is
//   sense -> control -> act -> integrate -> resolve contacts -> score
// and a run is a pure function of (field, parameters, start poses, cubes, controllers, seed).
// Contacts are resolved so that no rover overlaps a wall, a rock or another rover; each
// contact is counted by kind. Spatial hashing keeps a rover-step's cost flat from 3 to 3,000
// rovers. Not thread-safe; independent Worlds may run in parallel.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/RoverId.hpp"
#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/scenario/RoverFailure.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/sim/WorldState.hpp"
#include "swarmplan/swarm/Controller.hpp"

namespace swarmplan {

class SimBus;
class TickPool;

/// Receives every tick's state; the trace recorder and the picture's track sampler use it.
class WorldObserver {
 public:
  virtual ~WorldObserver() = default;
  virtual void afterTick(const class World& world) = 0;
};

class World {
 public:
  World(Field field, const WorldParams& params, std::vector<Pose2> startPoses,
        std::vector<Vec2> cubes, std::uint64_t seed);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// One controller per rover, in rover-id order; must be called before the first tick.
  void setControllers(std::vector<std::unique_ptr<Controller>> controllers);
  void addObserver(WorldObserver* observer);
  /// Schedules rover failures; throws InputError for an unknown rover or a time that is
  /// negative or not finite. Replaces any earlier schedule.
  void setFailures(std::vector<RoverFailure> failures);
  /// Shares each tick's per-rover phases (sensing, integration, odometry) among the threads of
  /// `pool` (nullptr: this thread only) when there are at least kMinRoversPerPiece rovers per
  /// thread. Every result is the same for any pool. The pool must outlive the world's ticks.
  void setPool(TickPool* pool);
  /// Fewer rovers than this per thread share nothing: a piece would gain less than handing it
  /// to another core costs (the rovers' state moves between the cores' caches twice a tick;
  /// docs/PERFORMANCE.md).
  static constexpr int kMinRoversPerPiece = 100;

  /// Advances one tick.
  void tick();
  /// Ticks until now() >= until.
  void runUntil(SimTime until);

  [[nodiscard]] SimTime now() const;
  [[nodiscard]] long tickCount() const;
  [[nodiscard]] const Field& field() const;
  [[nodiscard]] const WorldParams& params() const;
  [[nodiscard]] int roverCount() const;
  [[nodiscard]] const std::vector<RoverTruth>& rovers() const;
  [[nodiscard]] const std::vector<CubeTruth>& cubes() const;
  [[nodiscard]] const Controller& controller(RoverId id) const;
  /// Cubes whose centre is inside the zone and not carried (the score).
  [[nodiscard]] int collected() const;
  [[nodiscard]] int carried() const;
  [[nodiscard]] int inField() const;
  [[nodiscard]] const ContactCounts& contacts() const;
  /// The frames captured in the last tick, in rover-id order (coverage).
  [[nodiscard]] const std::vector<CameraCapture>& captures() const;
  /// The world's bus, for listeners besides the rovers (SimBus::addListener).
  [[nodiscard]] SimBus& bus();
  /// rad, the field's heading in the rovers' GPS/compass frame (field.rotation): every pose
  /// reading is turned by it.
  [[nodiscard]] double sensorRotation() const;
  /// rad, a rover's compass error now (its constant offset and drift, not the white noise):
  /// its IMU reads true heading + sensorRotation() + this + noise.
  [[nodiscard]] double compassError(RoverId id) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan
