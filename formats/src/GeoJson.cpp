// GeoJSON (RFC 7946): the writer and reader of exported routes, and the one conversion of a
// field-frame point to a GeoJSON position that every WGS84 GeoJSON writer uses.
#include "swarmplan/formats/GeoJsonPosition.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "FormatDetail.hpp"
#include "FormatJson.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

std::array<double, 2> geoJsonPosition(const LocalTangentPlane& plane, const Vec2& enu) {
  const GeoPoint g = plane.toGeographic(enu);
  return {formatdetail::roundTo(g.longitude, kGeoJsonDecimals),
          formatdetail::roundTo(g.latitude, kGeoJsonDecimals)};
}

namespace formatdetail {

namespace {

constexpr const char* kFrameWgs84 = "WGS84 longitude, latitude in degrees";
constexpr const char* kFrameLocal = "local ENU metres, origin at the zone centre (no datum)";

// Positions of a GeoJSON file: [lon, lat] through the datum, else local [x, y].
class Positions {
 public:
  explicit Positions(const std::optional<Datum>& datum) {
    if (datum) plane_.emplace(*datum);
  }
  [[nodiscard]] json operator()(const Vec2& p) const {
    if (!plane_)
      return json::array({roundTo(p.x(), kGeoJsonDecimals), roundTo(p.y(), kGeoJsonDecimals)});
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
  return {{"type", "Feature"},
          {"geometry", std::move(geometry)},
          {"properties", std::move(properties)}};
}

std::string joinFeatures(const std::vector<json>& features) {
  std::string out = "{\"type\":\"FeatureCollection\",\"features\":[\n";
  for (std::size_t i = 0; i < features.size(); ++i)
    out += features[i].dump() + (i + 1 < features.size() ? ",\n" : "\n");
  out += "]}\n";
  return out;
}

}  // namespace

std::string writeGeoJson(const Plan& plan, const std::vector<int>& rovers,
                         const ExportOptions& options) {
  const Positions pos(options.datum);
  const std::string frame = pos.geographic() ? kFrameWgs84 : kFrameLocal;
  std::vector<json> features;
  json fieldProps = {{"kind", "field"}, {"name", plan.fieldName}, {"frame", frame}};
  if (options.datum)
    fieldProps["datum"] =
        json::array({options.datum->latitude, options.datum->longitude, options.datum->altitude});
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
      if (type == "Point")
        positions.push_back(coords);
      else if (type == "LineString")
        positions = coords;
      else
        fail(source, "key '" + key + ".geometry.type': expected Point or LineString");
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

}  // namespace formatdetail
}  // namespace swarmplan
