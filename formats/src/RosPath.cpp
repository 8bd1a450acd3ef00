// nav_msgs/Path as YAML (the layout of `rostopic echo`), and the reader.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "FormatDetail.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::formatdetail {

namespace {

// YAML floats keep a decimal point ("1.0", not "1"), so that the fields read as float64.
std::string yamlFloat(double v) {
  std::string s = shortestText(v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// nav_msgs/Path as YAML (the layout of `rostopic echo`, loadable with `rostopic pub -f`)

std::string writeRosPath(const Plan& plan, int rover) {
  const RoverRoute& route = routeOf(plan, rover);
  std::string out = "# nav_msgs/Path: swarmplan rover " + std::to_string(rover) + ", part " +
                    std::to_string(route.part) +
                    "; field-frame ENU metres (REP-103), orientation along the route\n"
                    "header:\n  seq: 0\n  stamp:\n    secs: 0\n    nsecs: 0\n  frame_id: \"map\"\n";
  if (route.waypoints.empty()) return out + "poses: []\n";
  out += "poses:\n";
  for (std::size_t i = 0; i < route.waypoints.size(); ++i) {
    const Vec2& w = route.waypoints[i];
    const double yaw = headingAt(route.waypoints, i);
    out += "  - header:\n      seq: " + std::to_string(i) +
           "\n      stamp:\n        secs: 0\n        nsecs: 0\n      frame_id: \"map\"\n"
           "    pose:\n      position:\n        x: " +
           yamlFloat(w.x()) + "\n        y: " + yamlFloat(w.y()) +
           "\n        z: 0.0\n      orientation:\n        x: 0.0\n        y: 0.0\n        z: " +
           yamlFloat(std::sin(yaw / 2.0)) + "\n        w: " + yamlFloat(std::cos(yaw / 2.0)) + "\n";
  }
  return out;
}

ExportedPlan readRosPath(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML: " + e.what());
  }
  auto number = [&](const YAML::Node& n, const std::string& key) {
    if (!n || !n.IsScalar()) throw InputError(source + ": key '" + key + "': missing");
    const auto v = parseNumber(n.Scalar());
    if (!v) throw InputError(source + ": key '" + key + "': not a finite number");
    return *v;
  };
  if (!root.IsMap() || !root["header"] || !root["poses"] || !root["poses"].IsSequence())
    throw InputError(source + ": expected a nav_msgs/Path (header and poses)");
  if (!root["header"]["frame_id"] || root["header"]["frame_id"].as<std::string>() != "map")
    throw InputError(source + ": key 'header.frame_id': expected \"map\"");
  ExportedPlan out;
  ExportedRoute route;
  const YAML::Node poses = root["poses"];
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string key = "poses[" + std::to_string(i) + "].pose.position";
    const YAML::Node p = poses[i]["pose"]["position"];
    route.waypoints.emplace_back(number(p["x"], key + ".x"), number(p["y"], key + ".y"));
  }
  out.routes.push_back(std::move(route));
  return out;
}

}  // namespace swarmplan::formatdetail
