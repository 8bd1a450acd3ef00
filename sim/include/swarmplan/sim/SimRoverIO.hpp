#pragma once
// SimRoverIO: the simulator's RoverIO. The World writes the sensor readings (estimates, never
// truth) and the inbox before each control step and reads back the commands after it; a
// controller sees only the RoverIO side. Broadcasts go to the SimBus stamped with the current
// tick's time. Readings keep their stamp until their sensor updates. Not thread-safe.

#include <optional>
#include <vector>

#include "swarmplan/sim/SimBus.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan {

class SimRoverIO final : public RoverIO {
 public:
  SimRoverIO(RoverId id, int swarmSize, SimBus* bus);

  // RoverIO: what the controller sees.
  [[nodiscard]] RoverId id() const override { return id_; }
  [[nodiscard]] int swarmSize() const override { return swarmSize_; }
  [[nodiscard]] const OdometryReading& odometry() const override { return odometry_; }
  [[nodiscard]] std::optional<GpsFix> gps() const override { return gps_; }
  [[nodiscard]] const ImuReading& imu() const override { return imu_; }
  [[nodiscard]] const SonarReadings& sonar() const override { return sonar_; }
  [[nodiscard]] const CameraFrame& camera() const override { return camera_; }
  [[nodiscard]] GripperState gripper() const override { return gripper_; }
  /// Collected from the bus on first use in a tick: a controller that never reads its inbox
  /// costs the bus nothing, so broadcasts stay cheap in large swarms. Without loss it views
  /// the bus's log (no copy); valid until another rover or listener reads the bus.
  [[nodiscard]] Inbox inbox() const override;
  void drive(const VelocityCommand& command) override { command_ = command; }
  void grip(GripperCommand command) override { gripCommand_ = command; }
  void broadcast(const Message& message) override;

  // Simulator side: written by the World.
  void setNow(SimTime now) { now_ = now; }
  OdometryReading& odometryReading() { return odometry_; }
  void setGps(const GpsFix& fix) { gps_ = fix; }
  ImuReading& imuReading() { return imu_; }
  SonarReadings& sonarReadings() { return sonar_; }
  CameraFrame& cameraFrame() { return camera_; }
  void setGripper(GripperState state) { gripper_ = state; }
  /// Starts a tick's inbox: messages delivered by `now` are collected lazily on the first
  /// inbox() call of the tick; those of an unread tick are skipped without being copied.
  void beginInbox(SimTime now);
  /// The last velocity command (held until the controller sends another).
  [[nodiscard]] const VelocityCommand& command() const { return command_; }
  /// The gripper command of this tick, if any; taking it clears it.
  std::optional<GripperCommand> takeGripCommand();

 private:
  RoverId id_;
  int swarmSize_ = 1;
  SimBus* bus_ = nullptr;
  SimTime now_;
  OdometryReading odometry_;
  std::optional<GpsFix> gps_;
  ImuReading imu_;
  SonarReadings sonar_;
  CameraFrame camera_;
  GripperState gripper_ = GripperState::Open;
  mutable std::vector<Envelope> inbox_;   ///< the copy, with loss
  mutable std::vector<Inbox::Run> runs_;  ///< what inbox() hands out
  mutable bool inboxPending_ = false;     ///< the tick's messages are still on the bus
  SimTime inboxTime_;
  std::uint64_t inboxSequenceLimit_ = 0;  ///< messages published this tick wait for the next
  /// Unread ticks are discarded from the bus in batches: one discard up to the last of them.
  static constexpr int kDiscardEvery = 8;
  void flushDiscard() const;
  mutable int discardOwed_ = 0;  ///< unread ticks not yet discarded on the bus
  SimTime owedTime_;
  std::uint64_t owedSequenceLimit_ = 0;
  VelocityCommand command_;
  std::optional<GripperCommand> gripCommand_;
};

}  // namespace swarmplan
