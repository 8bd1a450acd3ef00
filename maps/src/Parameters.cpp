#include "swarmplan/maps/Parameters.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

void ParameterTable::add(std::string name, double* v, std::string unit, std::string help,
                         double min, double max) {
  entries_.push_back({std::move(name), v, std::move(unit), std::move(help), min, max});
}
void ParameterTable::add(std::string name, int* v, std::string unit, std::string help, double min,
                         double max) {
  entries_.push_back({std::move(name), v, std::move(unit), std::move(help), min, max});
}
void ParameterTable::add(std::string name, bool* v, std::string help) {
  entries_.push_back({std::move(name), v, "", std::move(help)});
}
void ParameterTable::add(std::string name, std::string* v, std::string help) {
  entries_.push_back({std::move(name), v, "", std::move(help)});
}

const ParameterTable::Entry* ParameterTable::find(const std::string& name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

bool ParameterTable::has(const std::string& name) const {
  return find(name) != nullptr;
}

namespace {
template <class T>
T parseNumber(const std::string& name, const std::string& text) {
  T value{};
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last)
    throw InputError("parameter '" + name + "': '" + text + "' is not a number");
  return value;
}
}  // namespace

void ParameterTable::set(const std::string& name, const std::string& text) {
  const Entry* e = find(name);
  if (e == nullptr) throw UnknownNameError("unknown parameter '" + name + "'");
  auto checkRange = [&](double v) {
    if (!(v >= e->min && v <= e->max)) {
      std::ostringstream os;
      os << "parameter '" << name << "' = " << text << " is out of range [" << e->min << ", "
         << e->max << "]";
      throw InputError(os.str());
    }
  };
  if (auto* d = std::get_if<double*>(&e->value)) {
    const double v = parseNumber<double>(name, text);
    checkRange(v);
    **d = v;
  } else if (auto* i = std::get_if<int*>(&e->value)) {
    const int v = parseNumber<int>(name, text);
    checkRange(v);
    **i = v;
  } else if (auto* b = std::get_if<bool*>(&e->value)) {
    if (text == "true" || text == "1" || text == "yes" || text == "on") {
      **b = true;
    } else if (text == "false" || text == "0" || text == "no" || text == "off") {
      **b = false;
    } else {
      throw InputError("parameter '" + name + "': '" + text + "' is not a boolean");
    }
  } else if (auto* s = std::get_if<std::string*>(&e->value)) {
    **s = text;
  }
}

void ParameterTable::requireInRange() const {
  for (const Entry& e : entries_) {
    double v = 0.0;
    if (auto* d = std::get_if<double*>(&e.value))
      v = **d;
    else if (auto* i = std::get_if<int*>(&e.value))
      v = **i;
    else
      continue;
    if (v >= e.min && v <= e.max) continue;
    std::ostringstream os;
    os << e.name << ": must be in [" << e.min << ", " << e.max << "], got " << v;
    throw InputError(os.str());
  }
}

std::string ParameterTable::get(const std::string& name) const {
  const Entry* e = find(name);
  if (e == nullptr) throw UnknownNameError("unknown parameter '" + name + "'");
  if (auto* d = std::get_if<double*>(&e->value)) {
    char buf[64];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, **d);
    (void)ec;
    return std::string(buf, ptr);
  }
  if (auto* i = std::get_if<int*>(&e->value)) return std::to_string(**i);
  if (auto* b = std::get_if<bool*>(&e->value)) return **b ? "true" : "false";
  return *std::get<std::string*>(e->value);
}

std::pair<std::string, std::string> splitAssignment(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("'" + text + "' is not of the form name=value");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace swarmplan
