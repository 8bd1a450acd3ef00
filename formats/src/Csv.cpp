// CSV: x,y,rover,part,index rows in field-frame metres, and the reader.
#include <algorithm>
#include <cmath>
#include <map>

#include "FormatDetail.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::formatdetail {

// ---------------------------------------------------------------------------------------------
// CSV: x,y,rover,part,index (field-frame metres)

std::string writeCsv(const Plan& plan, const std::vector<int>& rovers) {
  std::string out = "x,y,rover,part,index\n";
  for (int rover : rovers) {
    const RoverRoute& route = routeOf(plan, rover);
    for (std::size_t i = 0; i < route.waypoints.size(); ++i) {
      const Vec2& w = route.waypoints[i];
      out += shortestText(w.x()) + "," + shortestText(w.y()) + "," + std::to_string(rover) + "," +
             std::to_string(route.part) + "," + std::to_string(i) + "\n";
    }
  }
  return out;
}

ExportedPlan readCsv(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = splitLines(text);
  if (lines.empty()) failLine(source, 1, "empty file (expected a header row)");
  const std::vector<std::string> header = splitComma(lines[0]);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* name : {"x", "y", "rover"})
    if (!column.count(name)) failLine(source, 1, std::string("no column '") + name + "'");
  ExportedPlan out;
  std::map<int, std::size_t> routeOfRover;  // rover -> index in out.routes
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::vector<std::string> f = splitComma(lines[i]);
    if (f.size() != header.size())
      failLine(
          source, i + 1,
          "expected " + std::to_string(header.size()) + " fields, got " + std::to_string(f.size()));
    const int rover = lineInteger(f[column["rover"]], source, i + 1, "rover");
    auto [it, added] = routeOfRover.emplace(rover, out.routes.size());
    if (added) {
      out.routes.emplace_back();
      out.routes.back().rover = rover;
      if (column.count("part"))
        out.routes.back().part = lineInteger(f[column["part"]], source, i + 1, "part");
    }
    ExportedRoute& route = out.routes[it->second];
    if (column.count("index")) {
      const int index = lineInteger(f[column["index"]], source, i + 1, "index");
      if (index != static_cast<int>(route.waypoints.size()))
        failLine(source, i + 1, "index " + std::to_string(index) + " out of order");
    }
    route.waypoints.emplace_back(lineNumber(f[column["x"]], source, i + 1, "x"),
                                 lineNumber(f[column["y"]], source, i + 1, "y"));
  }
  return out;
}

}  // namespace swarmplan::formatdetail
