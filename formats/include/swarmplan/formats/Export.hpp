#pragma once
// Plan exporters (one source file per format in formats/src/): the waypoint formats that rovers,
// ground stations and GIS tools load (docs/EXPORT.md), and a reader for each, so that what is
// written can be checked to read back to the same waypoints.
//
// Contract:
// - Positions in a Plan are field-frame ENU metres (docs/CONVENTIONS.md). Geographic formats
//   convert them through a Datum (WGS84 latitude and longitude in degrees and ellipsoidal
//   height in metres of the field origin) with a local tangent plane (GeographicLib's
//   LocalCartesian, behind swarmplan/formats/LocalTangentPlane.hpp). Waypoints are on the ground:
//   up = 0.
// - qgc-plan, qgc-wpl and kml need a datum; geojson is WGS84 with one and local metres
//   without; csv and ros-path are always local metres (a datum is not used).
// - qgc-plan, qgc-wpl and ros-path hold one rover's route; geojson, kml and csv hold any set
//   of rovers in one file.
// - Writers are pure functions of their inputs (byte-identical output for the same inputs);
//   bad requests (missing datum, unknown rover, several rovers for a single-rover format)
//   throw InputError naming the option or value. Readers throw InputError naming the source
//   and the line or key.
// - Precision: geojson writes 7 decimals (RFC 7946's advice; about 1 cm in degrees, 0.1 µm
//   in metres); kml and qgc-wpl 9 decimals of a degree (0.1 mm); qgc-plan, csv and ros-path
//   the shortest text that reads back to the same double.
// Thread-safe: no shared state.

#include <optional>
#include <string>
#include <vector>

#include "swarmplan/formats/LocalTangentPlane.hpp"
#include "swarmplan/planners/plan/Plan.hpp"

namespace swarmplan {

enum class ExportFormat { GeoJson, QgcPlan, QgcWpl, Kml, Csv, RosPath };

/// All formats, in the order --help lists them.
[[nodiscard]] const std::vector<ExportFormat>& exportFormats();
/// "geojson", "qgc-plan", "qgc-wpl", "kml", "csv", "ros-path".
[[nodiscard]] std::string toString(ExportFormat format);
/// Throws UnknownNameError listing the known names.
[[nodiscard]] ExportFormat parseExportFormat(const std::string& name);
/// The usual file extension, with the dot (".geojson", ".plan", ".waypoints", ...).
[[nodiscard]] std::string fileExtension(ExportFormat format);
/// True when one file can hold the routes of several rovers.
[[nodiscard]] bool holdsManyRovers(ExportFormat format);
/// True when the format cannot be written without a datum.
[[nodiscard]] bool needsDatum(ExportFormat format);

struct ExportOptions {
  std::optional<Datum> datum;
  /// Commanded ground speed in m/s (qgc-plan: cruiseSpeed and a DO_CHANGE_SPEED item;
  /// qgc-wpl: a DO_CHANGE_SPEED item). Must be finite and > 0 when given.
  std::optional<double> speed;
  /// The cruiseSpeed a qgc-plan states when no speed is given (QGroundControl uses it only
  /// for time estimates); the CLI passes the behaviour's waypoint-driving speed.
  double plannedSpeed = 0.35;
};

/// Writes the routes of `rovers` (rover indices of plan.routes, in the order given) in
/// `format`. Throws InputError when a rover does not exist, when the list is empty, when a
/// single-rover format gets more than one rover, when a needed datum is missing, or when the
/// speed is invalid.
[[nodiscard]] std::string exportPlan(const Plan& plan, ExportFormat format,
                                     const std::vector<int>& rovers, const ExportOptions& options);

/// One route as read back from an exported file, in field-frame metres.
struct ExportedRoute {
  int rover = -1;  ///< -1 when the format does not record it (qgc-plan, qgc-wpl, ros-path)
  int part = -1;   ///< -1 when the format does not record it
  std::vector<Vec2> waypoints;
};

struct ExportedPlan {
  std::vector<ExportedRoute> routes;  ///< in file order
  std::optional<double> speed;        ///< the DO_CHANGE_SPEED value, when there is one
  std::optional<GeoPoint> home;       ///< qgc-plan's plannedHomePosition, qgc-wpl's line 0
};

/// Reads what exportPlan writes. Geographic coordinates are converted back through `datum`,
/// which must then be given (the same one the file was written with); `source` is named in
/// errors.
[[nodiscard]] ExportedPlan readExport(const std::string& text, ExportFormat format,
                                      const std::optional<Datum>& datum, const std::string& source);

}  // namespace swarmplan
