#include "TraceTable.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <string_view>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::viewer {

namespace {

constexpr std::string_view kHeader = "t,rover,x,y,yaw,state,carrying,collected";

struct Row {
  double t, x, y, yaw;
  long rover, carrying, collected;
  std::string state;
};

double number(std::string_view field, const std::string& where, const char* name) {
  const std::string text(field);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw InputError(where + ": " + name + " '" + text + "' is not a number");
  return v;
}

long integer(std::string_view field, const std::string& where, const char* name) {
  const double v = number(field, where, name);
  if (v != std::floor(v) || v < 0 || v > 1e9)
    throw InputError(where + ": " + name + " '" + std::string(field) + "' is not a count");
  return static_cast<long>(v);
}

std::int32_t scaled(double v, double factor) {
  return static_cast<std::int32_t>(std::lround(v * factor));
}

}  // namespace

TraceTable parseTrace(const std::string& csv, const std::string& source) {
  if (csv.empty()) throw InputError(source + ": empty file");
  if (csv.back() != '\n') throw InputError(source + ": truncated (the last line has no newline)");
  std::vector<Row> rows;
  std::size_t at = 0;
  long line = 0;
  while (at < csv.size()) {
    const std::size_t end = csv.find('\n', at);
    const std::string_view text(csv.data() + at, end - at);
    at = end + 1;
    ++line;
    const std::string where = source + ": line " + std::to_string(line);
    if (line == 1) {
      if (text != kHeader)
        throw InputError(where + ": expected the header '" + std::string(kHeader) + "'");
      continue;
    }
    std::vector<std::string_view> f;
    std::size_t s = 0;
    for (std::size_t i = 0; i <= text.size(); ++i)
      if (i == text.size() || text[i] == ',') {
        f.push_back(text.substr(s, i - s));
        s = i + 1;
      }
    if (f.size() != 8)
      throw InputError(where + ": " + std::to_string(f.size()) + " fields, expected 8");
    if (f[5].empty()) throw InputError(where + ": empty state");
    rows.push_back({number(f[0], where, "t"), number(f[2], where, "x"), number(f[3], where, "y"),
                    number(f[4], where, "yaw"), integer(f[1], where, "rover"),
                    integer(f[6], where, "carrying"), integer(f[7], where, "collected"),
                    std::string(f[5])});
  }
  if (rows.empty()) throw InputError(source + ": no rows after the header");
  TraceTable out;
  while (out.rovers < static_cast<int>(rows.size()) &&
         rows[static_cast<std::size_t>(out.rovers)].t == rows[0].t)
    ++out.rovers;
  const std::size_t n = static_cast<std::size_t>(out.rovers);
  if (rows.size() % n != 0)
    throw InputError(source + ": truncated (the last frame has " + std::to_string(rows.size() % n) +
                     " of " + std::to_string(n) + " rovers)");
  const std::size_t frames = rows.size() / n;
  for (auto* v : {&out.x, &out.y, &out.yaw, &out.state, &out.carrying}) v->resize(rows.size());
  std::map<std::string, int> stateIndex;
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t r = 0; r < n; ++r) {
      const Row& row = rows[f * n + r];
      const std::string where = source + ": line " + std::to_string(f * n + r + 2);
      if (row.rover != static_cast<long>(r) || row.t != rows[f * n].t)
        throw InputError(where + ": expected rover " + std::to_string(r) +
                         " at t = " + std::to_string(rows[f * n].t));
      if (f > 0 && !(row.t > out.times.back()))
        throw InputError(where + ": time does not increase");
      auto [it, added] = stateIndex.emplace(row.state, static_cast<int>(out.states.size()));
      if (added) out.states.push_back(row.state);
      const std::size_t k = r * frames + f;
      out.x[k] = scaled(row.x, 100.0);
      out.y[k] = scaled(row.y, 100.0);
      out.yaw[k] = scaled(row.yaw, 1000.0);
      out.state[k] = it->second;
      out.carrying[k] = static_cast<std::int32_t>(row.carrying);
    }
    out.times.push_back(rows[f * n].t);
    out.collected.push_back(static_cast<std::int32_t>(rows[f * n].collected));
  }
  return out;
}

}  // namespace swarmplan::viewer
