// The JSON formats' reading helpers (GeoJSON, QGroundControl .plan).
#include "FormatJson.hpp"

#include <cmath>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::formatdetail {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what);
}

json parseJson(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
    fail(source, std::string("not valid JSON: ") + e.what());
  }
}

double jsonNumber(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_number()) fail(source, "key '" + key + "': expected a number, got " + v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(source, "key '" + key + "': expected a finite number");
  return d;
}

const json& jsonMember(const json& object, const std::string& name, const std::string& source,
                       const std::string& key) {
  if (!object.is_object()) fail(source, "key '" + key + "': expected an object");
  const auto it = object.find(name);
  if (it == object.end()) fail(source, "key '" + key + "." + name + "': missing");
  return *it;
}

int jsonInteger(const json& v, const std::string& source, const std::string& key) {
  if (!v.is_number_integer())
    fail(source, "key '" + key + "': expected an integer, got " + v.dump());
  return v.get<int>();
}

}  // namespace swarmplan::formatdetail
