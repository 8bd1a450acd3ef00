// Exporters: format names, the datum, number formatting, and the dispatch to the writers and
// readers of each format (ExportJson.cpp, ExportText.cpp).
#include "swarmplan/planners/plan/Export.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "ExportDetail.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

namespace {

struct FormatInfo {
  ExportFormat format;
  const char* name;
  const char* extension;
  bool manyRovers;
  bool datum;
};

constexpr std::array<FormatInfo, 6> kFormats{{
    {ExportFormat::GeoJson, "geojson", ".geojson", true, false},
    {ExportFormat::QgcPlan, "qgc-plan", ".plan", false, true},
    {ExportFormat::QgcWpl, "qgc-wpl", ".waypoints", false, true},
    {ExportFormat::Kml, "kml", ".kml", true, true},
    {ExportFormat::Csv, "csv", ".csv", true, false},
    {ExportFormat::RosPath, "ros-path", ".yaml", false, false},
}};

const FormatInfo& info(ExportFormat format) {
  for (const FormatInfo& f : kFormats)
    if (f.format == format) return f;
  throw InputError("unknown export format");
}

std::string datumText(const std::string& text, const std::string& what) {
  return "--datum '" + text + "': " + what;
}

// Parses one number of the datum: the whole item must be a finite decimal number.
double datumNumber(const std::string& text, const std::string& item, const char* name) {
  const char* begin = item.data();
  const char* end = begin + item.size();
  while (begin < end && *begin == ' ') ++begin;
  while (end > begin && end[-1] == ' ') --end;
  if (begin < end && *begin == '+') ++begin;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (begin == end || ec != std::errc() || ptr != end)
    throw InputError(datumText(text, std::string(name) + " '" + item + "' is not a number"));
  return v;
}

}  // namespace

const std::vector<ExportFormat>& exportFormats() {
  static const std::vector<ExportFormat> all = [] {
    std::vector<ExportFormat> v;
    for (const FormatInfo& f : kFormats) v.push_back(f.format);
    return v;
  }();
  return all;
}

std::string toString(ExportFormat format) {
  return info(format).name;
}

ExportFormat parseExportFormat(const std::string& name) {
  std::string known;
  for (const FormatInfo& f : kFormats) {
    if (name == f.name) return f.format;
    known += (known.empty() ? "" : ", ") + std::string(f.name);
  }
  throw UnknownNameError("unknown export format '" + name + "' (known: " + known + ")");
}

std::string fileExtension(ExportFormat format) {
  return info(format).extension;
}

bool holdsManyRovers(ExportFormat format) {
  return info(format).manyRovers;
}

bool needsDatum(ExportFormat format) {
  return info(format).datum;
}

Datum parseDatum(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) items.push_back(item);
  if (!text.empty() && text.back() == ',') items.emplace_back();
  if (items.size() < 2 || items.size() > 3)
    throw InputError(datumText(text, "expected LAT,LON or LAT,LON,ALT (degrees, degrees, metres)"));
  Datum d;
  d.latitude = datumNumber(text, items[0], "latitude");
  d.longitude = datumNumber(text, items[1], "longitude");
  if (items.size() == 3) d.altitude = datumNumber(text, items[2], "altitude");
  try {
    validateDatum(d);
  } catch (const InputError& e) {
    throw InputError(datumText(text, e.what()));
  }
  return d;
}

void validateDatum(const Datum& d) {
  if (!std::isfinite(d.latitude) || d.latitude < -90.0 || d.latitude > 90.0)
    throw InputError("latitude " + exportdetail::shortestText(d.latitude) +
                     " is outside [-90, 90] degrees");
  if (!std::isfinite(d.longitude) || d.longitude < -180.0 || d.longitude > 180.0)
    throw InputError("longitude " + exportdetail::shortestText(d.longitude) +
                     " is outside [-180, 180] degrees");
  if (!std::isfinite(d.altitude))
    throw InputError("altitude " + exportdetail::shortestText(d.altitude) + " is not finite");
}

std::string exportPlan(const Plan& plan, ExportFormat format, const std::vector<int>& rovers,
                       const ExportOptions& options) {
  using namespace exportdetail;
  if (rovers.empty()) throw InputError("--rover: no rover selected");
  std::set<int> seen;
  for (int r : rovers) {
    (void)routeOf(plan, r);  // throws for an unknown rover
    if (!seen.insert(r).second) throw InputError("--rover: rover " + std::to_string(r) + " twice");
  }
  if (!holdsManyRovers(format) && rovers.size() != 1)
    throw InputError(toString(format) + " holds one rover's route; got " +
                     std::to_string(rovers.size()) + " rovers");
  if (needsDatum(format) && !options.datum)
    throw InputError(toString(format) + " needs --datum LAT,LON[,ALT] (the field origin)");
  if (options.datum) validateDatum(*options.datum);
  if (options.speed && !(std::isfinite(*options.speed) && *options.speed > 0.0))
    throw InputError("--speed: must be a finite number > 0 m/s, got " +
                     shortestText(*options.speed));
  switch (format) {
    case ExportFormat::GeoJson: return writeGeoJson(plan, rovers, options);
    case ExportFormat::QgcPlan: return writeQgcPlan(plan, rovers.front(), options);
    case ExportFormat::QgcWpl: return writeQgcWpl(plan, rovers.front(), options);
    case ExportFormat::Kml: return writeKml(plan, rovers, options);
    case ExportFormat::Csv: return writeCsv(plan, rovers);
    case ExportFormat::RosPath: return writeRosPath(plan, rovers.front());
  }
  throw InputError("unknown export format");
}

ExportedPlan readExport(const std::string& text, ExportFormat format,
                        const std::optional<Datum>& datum, const std::string& source) {
  using namespace exportdetail;
  switch (format) {
    case ExportFormat::GeoJson: return readGeoJson(text, datum, source);
    case ExportFormat::QgcPlan: return readQgcPlan(text, datum, source);
    case ExportFormat::QgcWpl: return readQgcWpl(text, datum, source);
    case ExportFormat::Kml: return readKml(text, datum, source);
    case ExportFormat::Csv: return readCsv(text, source);
    case ExportFormat::RosPath: return readRosPath(text, source);
  }
  throw InputError(source + ": unknown export format");
}

std::array<double, 2> geoJsonPosition(const LocalTangentPlane& plane, const Vec2& enu) {
  const GeoPoint g = plane.toGeographic(enu);
  return {exportdetail::roundTo(g.longitude, kGeoJsonDecimals),
          exportdetail::roundTo(g.latitude, kGeoJsonDecimals)};
}

namespace exportdetail {

std::string shortestText(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  std::array<char, 32> buf{};
  const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc()) return "nan";
  return std::string(buf.data(), ptr);
}

std::string fixedText(double v, int decimals) {
  v = roundTo(v, decimals);
  std::array<char, 64> buf{};
  std::snprintf(buf.data(), buf.size(), "%.*f", decimals, v);
  std::string s(buf.data());
  const auto dot = s.find('.');
  if (dot != std::string::npos) {
    while (s.size() > dot + 2 && s.back() == '0') s.pop_back();
  }
  if (s == "-0.0") s = "0.0";
  return s;
}

double roundTo(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  double r = std::round(v * scale) / scale;
  if (r == 0.0) r = 0.0;
  return r;
}

double headingAt(const std::vector<Vec2>& w, std::size_t i) {
  if (w.size() < 2) return 0.0;
  const std::size_t a = i + 1 < w.size() ? i : i - 1;
  const Vec2 d = w[a + 1] - w[a];
  return std::atan2(d.y(), d.x());
}

const RoverRoute& routeOf(const Plan& plan, int rover) {
  for (const RoverRoute& r : plan.routes)
    if (r.rover == rover) return r;
  throw InputError("--rover: no rover " + std::to_string(rover) + " in the plan (it has " +
                   std::to_string(plan.routes.size()) + " rovers: 0 to " +
                   std::to_string(static_cast<int>(plan.routes.size()) - 1) + ")");
}

LocalTangentPlane requireDatum(const std::optional<Datum>& datum, const std::string& what) {
  if (!datum) throw InputError(what + ": geographic coordinates need the datum (--datum)");
  return LocalTangentPlane(*datum);
}

}  // namespace exportdetail
}  // namespace swarmplan
