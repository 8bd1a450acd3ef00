// The export formats' names and traits, and the dispatch to each format's writer and reader
// (one file per format: GeoJson.cpp, QgcPlan.cpp, QgcWpl.cpp, Kml.cpp, Csv.cpp, RosPath.cpp).
#include "swarmplan/formats/Export.hpp"

#include <array>
#include <cmath>
#include <set>

#include "FormatDetail.hpp"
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
std::string exportPlan(const Plan& plan, ExportFormat format, const std::vector<int>& rovers,
                       const ExportOptions& options) {
  using namespace formatdetail;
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
    case ExportFormat::GeoJson:
      return writeGeoJson(plan, rovers, options);
    case ExportFormat::QgcPlan:
      return writeQgcPlan(plan, rovers.front(), options);
    case ExportFormat::QgcWpl:
      return writeQgcWpl(plan, rovers.front(), options);
    case ExportFormat::Kml:
      return writeKml(plan, rovers, options);
    case ExportFormat::Csv:
      return writeCsv(plan, rovers);
    case ExportFormat::RosPath:
      return writeRosPath(plan, rovers.front());
  }
  throw InputError("unknown export format");
}

ExportedPlan readExport(const std::string& text, ExportFormat format,
                        const std::optional<Datum>& datum, const std::string& source) {
  using namespace formatdetail;
  switch (format) {
    case ExportFormat::GeoJson:
      return readGeoJson(text, datum, source);
    case ExportFormat::QgcPlan:
      return readQgcPlan(text, datum, source);
    case ExportFormat::QgcWpl:
      return readQgcWpl(text, datum, source);
    case ExportFormat::Kml:
      return readKml(text, datum, source);
    case ExportFormat::Csv:
      return readCsv(text, source);
    case ExportFormat::RosPath:
      return readRosPath(text, source);
  }
  throw InputError(source + ": unknown export format");
}

}  // namespace swarmplan
