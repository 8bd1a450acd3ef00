// The JSON exporters: GeoJSON (RFC 7946) and QGroundControl's .plan, with their readers.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "ExportDetail.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::exportdetail {

namespace {

using json = nlohmann::ordered_json;

constexpr const char* kFrameWgs84 = "WGS84 longitude, latitude in degrees";
constexpr const char* kFrameLocal = "local ENU metres, origin at the zone centre (no datum)";

// Positions of a GeoJSON file: [lon, lat] through the datum, else local [x, y].
class Positions {
 public:
  explicit Positions(const std::optional<Datum>& datum) {
    if (datum) plane_.emplace(*datum);
  }
  [[nodiscard]] json operator()(const Vec2& p) const {
    if (!plane_) return json::array({roundTo(p.x(), kGeoJsonDecimals), roundTo(p.y(), kGeoJsonDecimals)});
    const std::array<double, 2> g = geoJsonPosition(*plane_, p);
    return json::array({g[0], g[1]});
  }
  [[nodiscard]] json line(const std::vector<Vec2>& points) const {
    json a = json::array();
    for (const Vec2& p : points) a.push_back((*this)(p));
    return a;
  }
  // A closed ring in the requested orientation (RFC 7946: outer counter-clockwise, holes
  // clockwise). The local-to-geographic map keeps orientation (east and north stay east and
  // north), so orienting in metres is enough.
  [[nodiscard]] json ring(Ring r, bool counterClockwise) const {
    if ((signedArea(r) > 0.0) != counterClockwise) std::reverse(r.begin(), r.end());
    if (!r.empty()) r.push_back(r.front());
    return line(r);
  }
  [[nodiscard]] json polygon(const PolygonWithHoles& p) const {
    json rings = json::array({ring(p.outer, true)});
    for (const Ring& h : p.holes) rings.push_back(ring(h, false));
    return rings;
  }
  [[nodiscard]] bool geographic() const { return plane_.has_value(); }

 private:
  std::optional<LocalTangentPlane> plane_;
};

json feature(json geometry, json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

std::string joinFeatures(const std::vector<json>& features) {
  std::string out = "{\"type\":\"FeatureCollection\",\"features\":[\n";
  for (std::size_t i = 0; i < features.size(); ++i)
    out += features[i].dump() + (i + 1 < features.size() ? ",\n" : "\n");
  out += "]}\n";
  return out;
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what);
}

json parseJson(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
    fail(source, std::string("not valid JSON: ") + e.what());
  }
}

double jsonNumber(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_number()) fail(source, "key '" + key + "': expected a number, got " + v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(source, "key '" + key + "': expected a finite number");
  return d;
}

const json& jsonMember(const json& object, const std::string& name, const std::string& source,
                       const std::string& key) {
  if (!object.is_object()) fail(source, "key '" + key + "': expected an object");
  const auto it = object.find(name);
  if (it == object.end()) fail(source, "key '" + key + "." + name + "': missing");
  return *it;
}

int jsonInteger(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_number_integer()) fail(source, "key '" + key + "': expected an integer, got " + v.dump());
  return v.get<int>();
}

}  // namespace

std::string writeGeoJson(const Plan& plan, const std::vector<int>& rovers,
                         const ExportOptions& options) {
  const Positions pos(options.datum);
  const std::string frame = pos.geographic() ? kFrameWgs84 : kFrameLocal;
  std::vector<json> features;
  json fieldProps = {{"kind", "field"}, {"name", plan.fieldName}, {"frame", frame}};
  if (options.datum)
    fieldProps["datum"] = json::array(
        {options.datum->latitude, options.datum->longitude, options.datum->altitude});
  features.push_back(
      feature({{"type", "Polygon"}, {"coordinates", pos.polygon(plan.fieldRegion)}}, fieldProps));
  for (int rover : rovers) {
    const RoverRoute& route = routeOf(plan, rover);
    for (const Part& part : plan.partition.parts) {
      if (part.rover != rover) continue;
      json geometry;
      if (part.pieces.size() == 1) {
        geometry = {{"type", "Polygon"}, {"coordinates", pos.polygon(part.pieces.front())}};
      } else {
        json polys = json::array();
        for (const PolygonWithHoles& piece : part.pieces) polys.push_back(pos.polygon(piece));
        geometry = {{"type", "MultiPolygon"}, {"coordinates", polys}};
      }
      features.push_back(feature(geometry, {{"kind", "part"},
                                            {"part", part.index},
                                            {"rover", rover},
                                            {"area_m2", part.area},
                                            {"frame", frame}}));
    }
    json geometry = nullptr;  // RFC 7946 allows a Feature without geometry (an empty route)
    if (route.waypoints.size() == 1)
      geometry = {{"type", "Point"}, {"coordinates", pos(route.waypoints.front())}};
    else if (route.waypoints.size() > 1)
      geometry = {{"type", "LineString"}, {"coordinates", pos.line(route.waypoints)}};
    features.push_back(feature(geometry, {{"kind", "route"},
                                          {"rover", rover},
                                          {"part", route.part},
                                          {"waypoints", route.waypoints.size()},
                                          {"frame", frame}}));
  }
  return joinFeatures(features);
}

ExportedPlan readGeoJson(const std::string& text, const std::optional<Datum>& datum,
                         const std::string& source) {
  const json root = parseJson(text, source);
  const json& features = jsonMember(root, "features", source, "(root)");
  if (!features.is_array()) fail(source, "key 'features': expected an array");
  std::optional<LocalTangentPlane> plane;
  ExportedPlan out;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const std::string key = "features[" + std::to_string(i) + "]";
    const json& props = jsonMember(features[i], "properties", source, key);
    if (!props.is_object() || props.value("kind", std::string()) != "route") continue;
    const bool geographic = jsonMember(props, "frame", source, key + ".properties") == kFrameWgs84;
    if (geographic && !plane) plane = requireDatum(datum, source);
    ExportedRoute route;
    route.rover = jsonInteger(jsonMember(props, "rover", source, key + ".properties"), source,
                              key + ".properties.rover");
    route.part = jsonInteger(jsonMember(props, "part", source, key + ".properties"), source,
                             key + ".properties.part");
    const json& geometry = jsonMember(features[i], "geometry", source, key);
    if (!geometry.is_null()) {
      const json& type = jsonMember(geometry, "type", source, key + ".geometry");
      const json& coords = jsonMember(geometry, "coordinates", source, key + ".geometry");
      json positions = json::array();
      if (type == "Point") positions.push_back(coords);
      else if (type == "LineString") positions = coords;
      else fail(source, "key '" + key + ".geometry.type': expected Point or LineString");
      for (std::size_t k = 0; k < positions.size(); ++k) {
        const std::string pk = key + ".geometry.coordinates[" + std::to_string(k) + "]";
        const json& p = positions[k];
        if (!p.is_array() || p.size() < 2) fail(source, "key '" + pk + "': expected a position");
        const double a = jsonNumber(p[0], source, pk);
        const double b = jsonNumber(p[1], source, pk);
        route.waypoints.push_back(geographic ? plane->toLocal({b, a, 0.0}) : Vec2(a, b));
      }
    }
    out.routes.push_back(std::move(route));
  }
  return out;
}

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
    const int command = jsonInteger(jsonMember(items[i], "command", source, key), source,
                                    key + ".command");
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

}  // namespace swarmplan::exportdetail
