#pragma once
// RosRoverIO: RoverIO over one rover's ROS topics (TopicProfile), for the rover driver. The
// readings are the latest messages received (stamped with their header time); drive() clamps
// the command to the rover's limits (CommandGuard) and publishes it at once, as a Twist
// (generic) or a Skid (swarmie); grip() publishes a GripperCommand (generic) or the finger
// angle, then the wrist angle once the fingers have had swarmie.lift_delay to close
// (swarmie); broadcast() goes to the Bus. The driver side: beginTick() collects the inbox,
// stale() is the odometry watchdog, stop() sends a zero command whatever the controller said.
// Until a sensor's first message arrives its reading keeps a stamp of -1e300 (never fresh).
// Callbacks run in the RosNode's wait calls on the same thread. Not thread-safe.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "DriverParams.hpp"
#include "TopicProfile.hpp"
#include "swarmplan/swarm/Bus.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan::ros1 {

struct RosRoverConfig {
  std::string name;  ///< the rover's namespace ("achilles": /achilles/cmd_vel, ...)
  TopicProfile profile = TopicProfile::Generic;
  RoverId id;
  int swarmSize = 1;
  DriverParams driver;
  SwarmieParams swarmie;
};

/// A waypoint command received on waypoints/cmd (swarmie profile).
struct WaypointCommand {
  bool add = true;  ///< false: remove
  unsigned id = 0;
  Vec2 point{0.0, 0.0};
};

class RosRoverIO final : public RoverIO {
 public:
  /// `bus` may be null (no broadcasts: plan mode); it must outlive this object. Needs a
  /// running RosNode.
  RosRoverIO(const RosRoverConfig& config, Bus* bus);
  ~RosRoverIO() override;
  RosRoverIO(const RosRoverIO&) = delete;
  RosRoverIO& operator=(const RosRoverIO&) = delete;

  [[nodiscard]] RoverId id() const override;
  [[nodiscard]] int swarmSize() const override;
  [[nodiscard]] const OdometryReading& odometry() const override;
  [[nodiscard]] std::optional<GpsFix> gps() const override;
  [[nodiscard]] const ImuReading& imu() const override;
  [[nodiscard]] const SonarReadings& sonar() const override;
  [[nodiscard]] const CameraFrame& camera() const override;
  [[nodiscard]] GripperState gripper() const override;
  [[nodiscard]] Inbox inbox() const override;
  void drive(const VelocityCommand& command) override;
  void grip(GripperCommand command) override;
  void broadcast(const Message& message) override;

  // The driver's side.
  [[nodiscard]] const std::string& name() const;
  /// Starts a tick at ROS time `now`: collects the inbox, finishes a timed wrist lift.
  void beginTick(double now);
  /// The watchdog: no odometry yet, or none for driver.odometry_timeout.
  [[nodiscard]] bool stale(double now) const;
  /// Whether any odometry has arrived (before it does, the rover is stale and kept still).
  [[nodiscard]] bool hasOdometry() const;
  /// Publishes a zero velocity command.
  void stop();
  /// The last command published (after clamping), zero after stop().
  [[nodiscard]] const VelocityCommand& lastCommand() const;
  /// Waypoint commands received since the last call (swarmie profile; empty otherwise).
  [[nodiscard]] std::vector<WaypointCommand> takeWaypointCommands();
  /// Reports waypoint `id` reached on the feedback topic (swarmie profile; no-op otherwise).
  void reportReached(unsigned id, const Vec2& point);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan::ros1
