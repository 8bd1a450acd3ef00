#pragma once
// SimRoverIO: the simulator's RoverIO. The World writes the sensor readings (estimates, never
// truth) and the inbox before each control step and reads back the commands after it; a
// controller sees only the RoverIO side. Broadcasts go to the SimBus stamped with the current
// tick's time. Readings keep their stamp until their sensor updates. Not thread-safe.

#include <optional>
#include <vector>

#include "swarmplan/swarm/Bus.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan {

class SimRoverIO final : public RoverIO {
 public:
  SimRoverIO(RoverId id, int swarmSize, Bus* bus);

  // RoverIO: what the controller sees.
  [[nodiscard]] RoverId id() const override { return id_; }
  [[nodiscard]] int swarmSize() const override { return swarmSize_; }
  [[nodiscard]] const OdometryReading& odometry() const override { return odometry_; }
  [[nodiscard]] std::optional<GpsFix> gps() const override { return gps_; }
  [[nodiscard]] const ImuReading& imu() const override { return imu_; }
  [[nodiscard]] const SonarReadings& sonar() const override { return sonar_; }
  [[nodiscard]] const CameraFrame& camera() const override { return camera_; }
  [[nodiscard]] GripperState gripper() const override { return gripper_; }
  [[nodiscard]] std::span<const Envelope> inbox() const override { return inbox_; }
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
  /// Cleared by the World each tick, then filled from the bus.
  std::vector<Envelope>& inboxBuffer() { return inbox_; }
  /// The last velocity command (held until the controller sends another).
  [[nodiscard]] const VelocityCommand& command() const { return command_; }
  /// The gripper command of this tick, if any; taking it clears it.
  std::optional<GripperCommand> takeGripCommand();

 private:
  RoverId id_;
  int swarmSize_ = 1;
  Bus* bus_ = nullptr;
  SimTime now_;
  OdometryReading odometry_;
  std::optional<GpsFix> gps_;
  ImuReading imu_;
  SonarReadings sonar_;
  CameraFrame camera_;
  GripperState gripper_ = GripperState::Open;
  std::vector<Envelope> inbox_;
  VelocityCommand command_;
  std::optional<GripperCommand> gripCommand_;
};

}  // namespace swarmplan
