// KML 2.2: the field, the parts and every rover's route as Placemarks, and the reader.
#include <algorithm>
#include <cmath>
#include <map>

#include "FormatDetail.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::formatdetail {

namespace {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string kmlCoordinates(const LocalTangentPlane& plane, const std::vector<Vec2>& points) {
  std::string out;
  for (const Vec2& p : points) {
    const GeoPoint g = plane.toGeographic(p);
    if (!out.empty()) out += ' ';
    out += fixedText(g.longitude, kDegreeDecimals) + "," + fixedText(g.latitude, kDegreeDecimals) +
           ",0";
  }
  return out;
}

std::string kmlRing(const LocalTangentPlane& plane, Ring ring, bool counterClockwise) {
  if ((signedArea(ring) > 0.0) != counterClockwise) std::reverse(ring.begin(), ring.end());
  if (!ring.empty()) ring.push_back(ring.front());
  return "<LinearRing><coordinates>" + kmlCoordinates(plane, ring) + "</coordinates></LinearRing>";
}

std::string kmlPolygon(const LocalTangentPlane& plane, const PolygonWithHoles& p) {
  std::string out =
      "<Polygon><outerBoundaryIs>" + kmlRing(plane, p.outer, true) + "</outerBoundaryIs>";
  for (const Ring& h : p.holes)
    out += "<innerBoundaryIs>" + kmlRing(plane, h, false) + "</innerBoundaryIs>";
  return out + "</Polygon>";
}

std::string kmlData(const std::string& name, const std::string& value) {
  return "<Data name=\"" + name + "\"><value>" + xmlEscape(value) + "</value></Data>";
}

// The text between <tag> (or <tag ...>) and </tag> from `from`; npos-safe.
std::optional<std::string> xmlElement(const std::string& text, const std::string& tag,
                                      std::size_t from = 0, std::size_t* end = nullptr) {
  std::size_t open = from;
  while (true) {
    open = text.find("<" + tag, open);
    if (open == std::string::npos) return std::nullopt;
    const char next = open + tag.size() + 1 < text.size() ? text[open + tag.size() + 1] : '\0';
    if (next == '>' || next == ' ' || next == '\t' || next == '\n') break;
    ++open;
  }
  const std::size_t contentStart = text.find('>', open);
  if (contentStart == std::string::npos) return std::nullopt;
  const std::size_t close = text.find("</" + tag + ">", contentStart);
  if (close == std::string::npos) return std::nullopt;
  if (end) *end = close + tag.size() + 3;
  return text.substr(contentStart + 1, close - contentStart - 1);
}

std::string lineOf(const std::string& text, std::size_t offset) {
  return std::to_string(1 +
                        std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// KML 2.2

std::string writeKml(const Plan& plan, const std::vector<int>& rovers,
                     const ExportOptions& options) {
  const LocalTangentPlane plane = requireDatum(options.datum, "kml");
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>" +
      xmlEscape(plan.fieldName) + "</name>\n";
  out += "<Placemark><name>field</name><ExtendedData>" + kmlData("kind", "field") +
         "</ExtendedData>" + kmlPolygon(plane, plan.fieldRegion) + "</Placemark>\n";
  for (int rover : rovers) {
    const RoverRoute& route = routeOf(plan, rover);
    for (const Part& part : plan.partition.parts) {
      if (part.rover != rover) continue;
      out += "<Placemark><name>part " + std::to_string(part.index) + "</name><ExtendedData>" +
             kmlData("kind", "part") + kmlData("part", std::to_string(part.index)) +
             kmlData("rover", std::to_string(rover)) + "</ExtendedData><MultiGeometry>";
      for (const PolygonWithHoles& piece : part.pieces) out += kmlPolygon(plane, piece);
      out += "</MultiGeometry></Placemark>\n";
    }
    out += "<Placemark><name>rover " + std::to_string(rover) + "</name><ExtendedData>" +
           kmlData("kind", "route") + kmlData("rover", std::to_string(rover)) +
           kmlData("part", std::to_string(route.part)) + "</ExtendedData>";
    // KML has no empty LineString; a route of one waypoint is a Point.
    if (route.waypoints.size() == 1)
      out += "<Point><coordinates>" + kmlCoordinates(plane, route.waypoints) +
             "</coordinates></Point>";
    else if (route.waypoints.size() > 1)
      out +=
          "<LineString><tessellate>1</tessellate><altitudeMode>clampToGround</altitudeMode>"
          "<coordinates>" +
          kmlCoordinates(plane, route.waypoints) + "</coordinates></LineString>";
    out += "</Placemark>\n";
  }
  out += "</Document>\n</kml>\n";
  return out;
}

ExportedPlan readKml(const std::string& text, const std::optional<Datum>& datum,
                     const std::string& source) {
  if (text.find("<kml") == std::string::npos) failLine(source, 1, "no <kml> element");
  const LocalTangentPlane plane = requireDatum(datum, source);
  ExportedPlan out;
  std::size_t at = 0;
  std::size_t end = 0;
  while (const auto placemark = xmlElement(text, "Placemark", at, &end)) {
    const std::size_t start = text.find("<Placemark", at);
    at = end;
    std::map<std::string, std::string> data;
    std::size_t d = 0;
    std::size_t dEnd = 0;
    while (true) {
      const std::size_t open = placemark->find("<Data name=\"", d);
      if (open == std::string::npos) break;
      const std::size_t nameEnd = placemark->find('"', open + 12);
      const auto value = xmlElement(*placemark, "value", open, &dEnd);
      if (nameEnd == std::string::npos || !value) break;
      data[placemark->substr(open + 12, nameEnd - open - 12)] = *value;
      d = dEnd;
    }
    if (data["kind"] != "route") continue;
    ExportedRoute route;
    const auto rover = parseNumber(data["rover"]);
    const auto part = parseNumber(data["part"]);
    if (!rover || !part)
      failLine(source, std::stoul(lineOf(text, start)), "a route without rover and part data");
    route.rover = static_cast<int>(*rover);
    route.part = static_cast<int>(*part);
    if (const auto coords = xmlElement(*placemark, "coordinates")) {
      std::istringstream in(*coords);
      std::string tuple;
      while (in >> tuple) {
        const std::vector<std::string> c = splitComma(tuple);
        const auto lon = c.size() >= 2 ? parseNumber(c[0]) : std::nullopt;
        const auto lat = c.size() >= 2 ? parseNumber(c[1]) : std::nullopt;
        if (!lon || !lat)
          failLine(source, std::stoul(lineOf(text, start)), "bad coordinate '" + tuple + "'");
        route.waypoints.push_back(plane.toLocal({*lat, *lon, 0.0}));
      }
    }
    out.routes.push_back(std::move(route));
  }
  return out;
}

}  // namespace swarmplan::formatdetail
