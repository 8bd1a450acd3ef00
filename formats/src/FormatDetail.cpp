// What the formats share: number text, route lookup, the datum check, and the line-oriented
// readers' splitting and number parsing.
#include "FormatDetail.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::formatdetail {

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

[[noreturn]] void failLine(const std::string& source, std::size_t line, const std::string& what) {
  throw InputError(source + ": line " + std::to_string(line) + ": " + what);
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// Splits on any run of tabs or spaces (QGC WPL files are tab-separated; hand-edited ones
// sometimes use spaces).
std::vector<std::string> splitWhitespace(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string item;
  while (in >> item) out.push_back(item);
  return out;
}

std::vector<std::string> splitComma(const std::string& line) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(line);
  while (std::getline(in, item, ',')) out.push_back(item);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// A whole item as a finite double, or nullopt.
std::optional<double> parseNumber(const std::string& s) {
  const char* b = s.data();
  const char* e = b + s.size();
  while (b < e && (*b == ' ' || *b == '\t')) ++b;
  while (e > b && (e[-1] == ' ' || e[-1] == '\t')) --e;
  if (b < e && *b == '+') ++b;
  double v = 0.0;
  const auto [p, ec] = std::from_chars(b, e, v);
  if (b == e || ec != std::errc() || p != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

double lineNumber(const std::string& s, const std::string& source, std::size_t line,
                  const std::string& what) {
  const auto v = parseNumber(s);
  if (!v) failLine(source, line, what + " '" + s + "' is not a finite number");
  return *v;
}

int lineInteger(const std::string& s, const std::string& source, std::size_t line,
                const std::string& what) {
  const double v = lineNumber(s, source, line, what);
  if (v != std::floor(v) || std::abs(v) > 1e9)
    failLine(source, line, what + " '" + s + "' is not an integer");
  return static_cast<int>(v);
}

}  // namespace swarmplan::formatdetail
