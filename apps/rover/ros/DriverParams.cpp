#include "DriverParams.hpp"

namespace swarmplan::ros1 {

void DriverParams::describe(ParameterTable& t, const std::string& prefix) {
  t.add(prefix + "rate", &rate, "Hz", "control tick of the driver loop", 1.0, 100.0);
  t.add(prefix + "odometry_timeout", &odometryTimeout, "s",
        "a rover whose odometry is older than this is sent stop (watchdog)", 0.05, 10.0);
  t.add(prefix + "max_speed", &maxSpeed, "m/s", "linear commands are clamped to +- this", 0.0,
        10.0);
  t.add(prefix + "max_turn_rate", &maxTurnRate, "rad/s", "angular commands are clamped to +- this",
        0.0, 20.0);
  t.add(prefix + "stop_repeats", &stopRepeats, "", "zero commands sent to every rover on exit", 1,
        100);
  t.add(prefix + "stop_spacing", &stopSpacing, "s", "wall time between the exit's zero commands",
        0.0, 1.0);
  t.add(prefix + "master_check_period", &masterCheckPeriod, "s",
        "wall time between two checks that the ROS master answers (lost, back: re-register)", 0.1,
        60.0);
  t.add(prefix + "master_timeout", &masterTimeout, "s",
        "wall time a check waits for the ROS master's answer before it counts the master as gone",
        0.1, 60.0);
  t.add(prefix + "clock_timeout", &clockTimeout, "s",
        "wall time of ROS time not advancing (simulated time: /clock stopped) that stops every "
        "rover until it moves again (longer than the wall time between two /clock messages)",
        0.2, 60.0);
}

void SwarmieParams::describe(ParameterTable& t, const std::string& prefix) {
  t.add(prefix + "skid_max", &skidMax, "", "driveControl cap in motor units (of 255)", 1.0, 255.0);
  t.add(prefix + "skid_full_speed", &skidFullSpeed, "m/s", "wheel speed at skid_max", 0.01, 10.0);
  t.add(prefix + "wheelbase", &wheelbase, "m", "track width of the skid steer", 0.01, 5.0);
  t.add(prefix + "finger_open", &fingerOpen, "rad", "fingerAngle of open fingers", -4.0, 4.0);
  t.add(prefix + "finger_closed", &fingerClosed, "rad", "fingerAngle of closed fingers", -4.0, 4.0);
  t.add(prefix + "wrist_down", &wristDown, "rad", "wristAngle lowered to grab", -4.0, 4.0);
  t.add(prefix + "wrist_up", &wristUp, "rad", "wristAngle lifted to carry", -4.0, 4.0);
  t.add(prefix + "lift_delay", &liftDelay, "s", "from closing the fingers to lifting the wrist",
        0.0, 10.0);
}

}  // namespace swarmplan::ros1
