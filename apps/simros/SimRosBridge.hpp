#pragma once
// SimRosBridge: the Controller that swarmplan-sim-ros gives each simulated rover. Instead of
// deciding anything it publishes the rover's SimRoverIO readings on the rover's topics (per
// TopicProfile, stamped with simulated time, each when its sensor updates) and feeds the
// commands heard on its command topics back to the rover: the last velocity command is held
// until another arrives (as a motor controller holds its set point), a gripper command is
// applied once. A rover's odometry can be cut some time after its first command (a fault, for
// testing the driver's watchdog). Every change of the velocity command is logged with its time.
// Needs a running RosNode; callbacks run in its wait calls. Not thread-safe.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "DriverParams.hpp"
#include "TopicProfile.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/swarm/Controller.hpp"

namespace swarmplan::ros1 {

struct BridgeConfig {
  std::string name;
  TopicProfile profile = TopicProfile::Generic;
  SwarmieParams swarmie;
  SonarParams sonar;
  /// s after the first velocity command the rover hears; none: never cut. Counted from the
  /// driver's first command, so that a driver that starts late still meets the fault.
  std::optional<double> cutOdometryAfter;
};

struct CommandChange {
  double time = 0.0;  ///< s, simulated time of the tick that applied it
  VelocityCommand command;
};

class SimRosBridge final : public Controller {
 public:
  explicit SimRosBridge(const BridgeConfig& config);
  ~SimRosBridge() override;

  void step(SimTime now, RoverIO& io) override;
  [[nodiscard]] std::string_view stateName() const override { return "ros"; }

  [[nodiscard]] const std::vector<CommandChange>& commandLog() const;
  /// Velocity commands heard (all, including repeats).
  [[nodiscard]] long commandsHeard() const;
  /// When the odometry was cut (simulated s), if it was.
  [[nodiscard]] std::optional<double> odometryCutAt() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan::ros1
