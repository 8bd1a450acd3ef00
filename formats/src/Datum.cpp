// The datum as the CLI takes it ("LAT,LON[,ALT]") and its range checks.
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "FormatDetail.hpp"
#include "swarmplan/formats/LocalTangentPlane.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

namespace {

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
    throw InputError("latitude " + formatdetail::shortestText(d.latitude) +
                     " is outside [-90, 90] degrees");
  if (!std::isfinite(d.longitude) || d.longitude < -180.0 || d.longitude > 180.0)
    throw InputError("longitude " + formatdetail::shortestText(d.longitude) +
                     " is outside [-180, 180] degrees");
  if (!std::isfinite(d.altitude))
    throw InputError("altitude " + formatdetail::shortestText(d.altitude) + " is not finite");
}

}  // namespace swarmplan
