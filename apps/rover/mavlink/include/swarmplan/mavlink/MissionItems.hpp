#pragma once
// The mission a rover's route becomes: seq 0 home (the datum), then an optional
// DO_CHANGE_SPEED (178, param2 m/s), then one NAV_WAYPOINT (16) per waypoint, all in frame 6
// (GLOBAL_RELATIVE_ALT_INT, altitude 0 above home), latitude and longitude as degrees x 1e7
// rounded to the nearest integer (about 1 cm).

#include <optional>
#include <vector>

#include "swarmplan/formats/LocalTangentPlane.hpp"
#include "swarmplan/mavlink/MavlinkMessages.hpp"

namespace swarmplan::mavlink {

/// Degrees to MAVLink's degrees x 1e7.
[[nodiscard]] std::int32_t toE7(double degrees);

/// Throws InputError when the route is empty (ArduPilot Rover refuses a mission of home
/// alone) or the speed is not finite and > 0.
[[nodiscard]] std::vector<MissionItemInt> missionItems(const std::vector<Vec2>& waypoints,
                                                       const LocalTangentPlane& plane,
                                                       std::optional<double> speed);

}  // namespace swarmplan::mavlink
