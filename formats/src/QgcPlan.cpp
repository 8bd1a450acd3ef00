// QGroundControl's .plan (JSON): one rover's mission, and its reader.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include "FormatJson.hpp"

#include "FormatDetail.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::formatdetail {

std::string writeQgcPlan(const Plan& plan, int rover, const ExportOptions& options) {
  const LocalTangentPlane plane = requireDatum(options.datum, "qgc-plan");
  const RoverRoute& route = routeOf(plan, rover);
  if (route.waypoints.empty())
    throw InputError("qgc-plan: rover " + std::to_string(rover) +
                     " has no waypoints (ArduPilot Rover refuses a mission of home alone)");
  const Datum& d = plane.datum();
  json items = json::array();
  int jump = 1;
  if (options.speed) {
    // DO_CHANGE_SPEED: param1 speed type (1 = ground speed), param2 m/s, param3 throttle
    // (-1 = unchanged). Frame 2 (MAV_FRAME_MISSION): a command without a position.
    items.push_back({{"autoContinue", true},
                     {"command", 178},
                     {"doJumpId", jump++},
                     {"frame", 2},
                     {"params", json::array({1, *options.speed, -1, 0, 0, 0, 0})},
                     {"type", "SimpleItem"}});
  }
  for (const Vec2& w : route.waypoints) {
    const GeoPoint g = plane.toGeographic(w);
    // NAV_WAYPOINT (16) in frame 3 (GLOBAL_RELATIVE_ALT): altitude 0 above home; param4 (yaw)
    // null: the vehicle chooses.
    items.push_back({{"AMSLAltAboveTerrain", nullptr},
                     {"Altitude", 0},
                     {"AltitudeMode", 1},
                     {"autoContinue", true},
                     {"command", 16},
                     {"doJumpId", jump++},
                     {"frame", 3},
                     {"params", json::array({0, 0, 0, nullptr, g.latitude, g.longitude, 0})},
                     {"type", "SimpleItem"}});
  }
  json fence = json::array();
  auto fencePolygon = [&](const Ring& ring, bool inclusion) {
    json vertices = json::array();
    for (const Vec2& p : ring) {
      const GeoPoint g = plane.toGeographic(p);
      vertices.push_back(json::array({g.latitude, g.longitude}));
    }
    fence.push_back({{"inclusion", inclusion}, {"polygon", vertices}, {"version", 1}});
  };
  fencePolygon(plan.fieldRegion.outer, true);
  for (const Ring& hole : plan.fieldRegion.holes) fencePolygon(hole, false);
  const double speed = options.speed.value_or(options.plannedSpeed);
  const json root = {
      {"fileType", "Plan"},
      {"geoFence", {{"circles", json::array()}, {"polygons", fence}, {"version", 2}}},
      {"groundStation", "swarmplan"},
      {"mission",
       {{"cruiseSpeed", speed},
        {"firmwareType", 3},
        {"globalPlanAltitudeMode", 1},
        {"hoverSpeed", speed},
        {"items", items},
        {"plannedHomePosition", json::array({d.latitude, d.longitude, d.altitude})},
        {"vehicleType", 10},
        {"version", 2}}},
      {"rallyPoints", {{"points", json::array()}, {"version", 2}}},
      {"version", 1}};
  return root.dump(4) + "\n";
}

ExportedPlan readQgcPlan(const std::string& text, const std::optional<Datum>& datum,
                         const std::string& source) {
  const json root = parseJson(text, source);
  if (jsonMember(root, "fileType", source, "(root)") != "Plan")
    fail(source, "key 'fileType': expected \"Plan\"");
  const json& mission = jsonMember(root, "mission", source, "(root)");
  const json& items = jsonMember(mission, "items", source, "mission");
  if (!items.is_array()) fail(source, "key 'mission.items': expected an array");
  const LocalTangentPlane plane = requireDatum(datum, source);
  ExportedPlan out;
  const json& home = jsonMember(mission, "plannedHomePosition", source, "mission");
  if (!home.is_array() || home.size() != 3)
    fail(source, "key 'mission.plannedHomePosition': expected [lat, lon, alt]");
  out.home = GeoPoint{jsonNumber(home[0], source, "mission.plannedHomePosition[0]"),
                      jsonNumber(home[1], source, "mission.plannedHomePosition[1]"),
                      jsonNumber(home[2], source, "mission.plannedHomePosition[2]")};
  ExportedRoute route;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string key = "mission.items[" + std::to_string(i) + "]";
    const int command =
        jsonInteger(jsonMember(items[i], "command", source, key), source, key + ".command");
    const json& params = jsonMember(items[i], "params", source, key);
    if (!params.is_array() || params.size() != 7)
      fail(source, "key '" + key + ".params': expected 7 parameters");
    if (command == 178) {
      out.speed = jsonNumber(params[1], source, key + ".params[1]");
    } else if (command == 16) {
      const double lat = jsonNumber(params[4], source, key + ".params[4]");
      const double lon = jsonNumber(params[5], source, key + ".params[5]");
      route.waypoints.push_back(plane.toLocal({lat, lon, 0.0}));
    }
  }
  out.routes.push_back(std::move(route));
  return out;
}

}  // namespace swarmplan::formatdetail
