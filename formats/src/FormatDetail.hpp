#pragma once
// Internals shared by the formats' sources (not installed): number text, route lookup, the
// datum check, the line readers' helpers, and each format's writer and reader, which
// Export.cpp dispatches to (one source file per format).

#include <optional>
#include <string>
#include <vector>

#include "swarmplan/formats/Export.hpp"

namespace swarmplan::formatdetail {

/// Decimals of a degree in kml and qgc-wpl: 0.1 mm of latitude.
inline constexpr int kDegreeDecimals = 9;

/// Shortest decimal text that reads back to the same double ("0.1", "1e-09", "12").
[[nodiscard]] std::string shortestText(double v);
/// Fixed-point text with `decimals` digits, trailing zeros after the point trimmed (one kept),
/// "-0" written as "0".
[[nodiscard]] std::string fixedText(double v, int decimals);
/// `v` rounded to `decimals` places, -0 as 0 (for JSON writers that print shortest doubles).
[[nodiscard]] double roundTo(double v, int decimals);
/// Heading in radians of the route at waypoint i: towards the next waypoint, the last one
/// keeps the previous leg's heading; 0 for a single waypoint.
[[nodiscard]] double headingAt(const std::vector<Vec2>& waypoints, std::size_t i);
/// The route of rover `rover` (plan.routes is sorted by rover).
[[nodiscard]] const RoverRoute& routeOf(const Plan& plan, int rover);
/// Throws InputError (naming the format) when no datum is given.
[[nodiscard]] LocalTangentPlane requireDatum(const std::optional<Datum>& datum,
                                             const std::string& what);

// The line-oriented readers (qgc-wpl, kml, csv).
/// Throws InputError "SOURCE: line N: WHAT".
[[noreturn]] void failLine(const std::string& source, std::size_t line, const std::string& what);
/// The lines of `text`, without their '\r'.
[[nodiscard]] std::vector<std::string> splitLines(const std::string& text);
/// Splits on any run of tabs or spaces.
[[nodiscard]] std::vector<std::string> splitWhitespace(const std::string& line);
/// Splits on commas; a trailing comma gives an empty last item.
[[nodiscard]] std::vector<std::string> splitComma(const std::string& line);
/// A whole item as a finite double, or nullopt.
[[nodiscard]] std::optional<double> parseNumber(const std::string& s);
/// parseNumber, or failLine naming `what`.
[[nodiscard]] double lineNumber(const std::string& s, const std::string& source, std::size_t line,
                                const std::string& what);
/// lineNumber, which must also be an integer within +-1e9.
[[nodiscard]] int lineInteger(const std::string& s, const std::string& source, std::size_t line,
                              const std::string& what);

std::string writeGeoJson(const Plan& plan, const std::vector<int>& rovers,
                         const ExportOptions& options);
std::string writeQgcPlan(const Plan& plan, int rover, const ExportOptions& options);
std::string writeQgcWpl(const Plan& plan, int rover, const ExportOptions& options);
std::string writeKml(const Plan& plan, const std::vector<int>& rovers,
                     const ExportOptions& options);
std::string writeCsv(const Plan& plan, const std::vector<int>& rovers);
std::string writeRosPath(const Plan& plan, int rover);

ExportedPlan readGeoJson(const std::string& text, const std::optional<Datum>& datum,
                         const std::string& source);
ExportedPlan readQgcPlan(const std::string& text, const std::optional<Datum>& datum,
                         const std::string& source);
ExportedPlan readQgcWpl(const std::string& text, const std::optional<Datum>& datum,
                        const std::string& source);
ExportedPlan readKml(const std::string& text, const std::optional<Datum>& datum,
                     const std::string& source);
ExportedPlan readCsv(const std::string& text, const std::string& source);
ExportedPlan readRosPath(const std::string& text, const std::string& source);

}  // namespace swarmplan::formatdetail
