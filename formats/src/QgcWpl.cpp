// QGC WPL 110: one rover's mission as a tab-separated waypoint list, and its reader.
#include <algorithm>
#include <cmath>

#include "FormatDetail.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::formatdetail {

// ---------------------------------------------------------------------------------------------
// QGC WPL 110

std::string writeQgcWpl(const Plan& plan, int rover, const ExportOptions& options) {
  const LocalTangentPlane plane = requireDatum(options.datum, "qgc-wpl");
  const RoverRoute& route = routeOf(plan, rover);
  if (route.waypoints.empty())
    throw InputError("qgc-wpl: rover " + std::to_string(rover) +
                     " has no waypoints (ArduPilot Rover refuses a mission of home alone)");
  const Datum& d = plane.datum();
  // INDEX CURRENT FRAME COMMAND P1 P2 P3 P4 LAT LON ALT AUTOCONTINUE, tab-separated.
  auto line = [](int index, int current, int frame, int command, const std::string& p1,
                 const std::string& p2, const std::string& p3, double lat, double lon,
                 const std::string& alt) {
    return std::to_string(index) + "\t" + std::to_string(current) + "\t" + std::to_string(frame) +
           "\t" + std::to_string(command) + "\t" + p1 + "\t" + p2 + "\t" + p3 + "\t0\t" +
           fixedText(lat, kDegreeDecimals) + "\t" + fixedText(lon, kDegreeDecimals) + "\t" + alt +
           "\t1\n";
  };
  std::string out = "QGC WPL 110\n";
  // Line 0 is home: frame 0 (GLOBAL, altitude above mean sea level), marked current.
  out += line(0, 1, 0, 16, "0", "0", "0", d.latitude, d.longitude, shortestText(d.altitude));
  int index = 1;
  if (options.speed)  // DO_CHANGE_SPEED: ground speed (1), m/s, throttle unchanged (-1)
    out += line(index++, 0, 3, 178, "1", shortestText(*options.speed), "-1", 0.0, 0.0, "0");
  for (const Vec2& w : route.waypoints) {
    const GeoPoint g = plane.toGeographic(w);
    out += line(index++, 0, 3, 16, "0", "0", "0", g.latitude, g.longitude, "0");
  }
  return out;
}

ExportedPlan readQgcWpl(const std::string& text, const std::optional<Datum>& datum,
                        const std::string& source) {
  const std::vector<std::string> lines = splitLines(text);
  if (lines.empty() || lines[0].rfind("QGC WPL 110", 0) != 0)
    failLine(source, 1, "expected the header 'QGC WPL 110'");
  const LocalTangentPlane plane = requireDatum(datum, source);
  ExportedPlan out;
  ExportedRoute route;
  int expected = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t n = i + 1;
    const std::vector<std::string> f = splitWhitespace(lines[i]);
    if (f.empty()) continue;
    if (f.size() != 12) failLine(source, n, "expected 12 fields, got " + std::to_string(f.size()));
    const int index = lineInteger(f[0], source, n, "index");
    if (index != expected)
      failLine(source, n,
               "index " + f[0] + " out of order (expected " + std::to_string(expected) + ")");
    ++expected;
    const int command = lineInteger(f[3], source, n, "command");
    const double lat = lineNumber(f[8], source, n, "latitude");
    const double lon = lineNumber(f[9], source, n, "longitude");
    const double alt = lineNumber(f[10], source, n, "altitude");
    if (index == 0) {
      out.home = GeoPoint{lat, lon, alt};
    } else if (command == 178) {
      out.speed = lineNumber(f[5], source, n, "speed");
    } else if (command == 16) {
      route.waypoints.push_back(plane.toLocal({lat, lon, alt}));
    }
  }
  if (!out.home) failLine(source, 2, "missing the home line (index 0)");
  out.routes.push_back(std::move(route));
  return out;
}

}  // namespace swarmplan::formatdetail
