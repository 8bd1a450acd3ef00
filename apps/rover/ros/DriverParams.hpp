#pragma once
// The rover driver's numbers as named parameters (`--param driver.NAME=VALUE`,
// `--param swarmie.NAME=VALUE`), with the competition rovers' values as defaults
// (../shared/spec/SWARMATHON.md, ../shared/spec/ECOSYSTEM.md). Units: m, s, rad, m/s, rad/s, Hz.
// The simulator on ROS reads the swarmie group too, to decode what the driver sends.

#include <string>

#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan::ros1 {

/// Safety and timing of the driver loop.
struct DriverParams {
  double rate = 10.0;              ///< Hz, control tick (the controllers' 10 Hz)
  double odometryTimeout = 0.5;    ///< s, odometry older than this stops the rover (watchdog)
  double maxSpeed = 0.46;          ///< m/s, |linear| commands are clamped to this
  double maxTurnRate = 3.3;        ///< rad/s, |angular| commands are clamped to this
  int stopRepeats = 3;             ///< zero commands sent to every rover on exit
  double stopSpacing = 0.05;       ///< s (wall clock) between them, so that they get out
  double masterCheckPeriod = 1.0;  ///< s (wall clock) between two checks that the master answers
  double masterTimeout = 2.0;      ///< s (wall clock) a check waits for the master's answer
  double clockTimeout = 1.0;       ///< s (wall clock) of ROS time not advancing: stop every rover

  void describe(ParameterTable& t, const std::string& prefix);
};

/// How a Swarmie's motor and gripper commands relate to velocities and gripper states.
struct SwarmieParams {
  double skidMax = 120.0;       ///< motor units, the stack's cap on driveControl (of 255)
  double skidFullSpeed = 0.46;  ///< m/s, wheel ground speed at skidMax
  double wheelbase = 0.278;     ///< m, track width of the skid steer
  double fingerOpen = 1.5707963267948966;  ///< rad, fingerAngle of open fingers
  double fingerClosed = 0.0;               ///< rad, fingerAngle of closed fingers
  double wristDown = 1.25;                 ///< rad, wristAngle lowered to grab
  double wristUp = 0.0;                    ///< rad, wristAngle lifted to carry
  double liftDelay = 1.5;                  ///< s from closing the fingers to lifting the wrist

  void describe(ParameterTable& t, const std::string& prefix);
};

}  // namespace swarmplan::ros1
