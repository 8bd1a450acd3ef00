#include "swarmplan/mavlink/MissionItems.hpp"

#include <cmath>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::mavlink {

std::int32_t toE7(double degrees) {
  return static_cast<std::int32_t>(std::llround(degrees * 1e7));
}

std::vector<MissionItemInt> missionItems(const std::vector<Vec2>& waypoints,
                                         const LocalTangentPlane& plane,
                                         std::optional<double> speed) {
  if (waypoints.empty())
    throw InputError(
        "the route has no waypoints (ArduPilot Rover refuses a mission of home alone)");
  if (speed && !(std::isfinite(*speed) && *speed > 0.0))
    throw InputError("--speed: must be a finite number > 0 m/s");
  std::vector<MissionItemInt> items;
  MissionItemInt home;  // seq 0: ArduPilot keeps its own home but expects the slot
  home.x = toE7(plane.datum().latitude);
  home.y = toE7(plane.datum().longitude);
  items.push_back(home);
  if (speed) {
    MissionItemInt s;
    s.command = 178;  // MAV_CMD_DO_CHANGE_SPEED
    s.param1 = 1.0F;  // ground speed
    s.param2 = static_cast<float>(*speed);
    s.param3 = -1.0F;  // throttle unchanged
    items.push_back(s);
  }
  for (const Vec2& w : waypoints) {
    const GeoPoint g = plane.toGeographic(w);
    MissionItemInt item;
    item.x = toE7(g.latitude);
    item.y = toE7(g.longitude);
    items.push_back(item);
  }
  for (std::size_t i = 0; i < items.size(); ++i) items[i].seq = static_cast<std::uint16_t>(i);
  return items;
}

}  // namespace swarmplan::mavlink
