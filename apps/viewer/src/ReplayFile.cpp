#include "swarmplan/viewer/ReplayFile.hpp"

#include <cmath>

#include "ReplayColumns.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::viewer {

namespace {

std::int32_t ms(double t) {
  return static_cast<std::int32_t>(std::llround(t * 1000.0));
}
std::int32_t cm(double v) {
  return static_cast<std::int32_t>(std::llround(v * 100.0));
}

template <class Event, class Get>
std::vector<std::int32_t> columnOf(const std::vector<Event>& events, Get get) {
  std::vector<std::int32_t> out;
  out.reserve(events.size());
  for (const Event& e : events) out.push_back(static_cast<std::int32_t>(get(e)));
  return out;
}

}  // namespace

void addEventColumns(PageColumns& p, const ReplayLog& log,
                     const std::function<std::int32_t(double)>& when) {
  p.add("cube0x", columnOf(log.initialCubes, [](const Vec2& v) { return cm(v.x()); }), false);
  p.add("cube0y", columnOf(log.initialCubes, [](const Vec2& v) { return cm(v.y()); }), false);
  using CE = ReplayLog::CubeEvent;
  p.add("ct", columnOf(log.cubes, [&](const CE& e) { return when(e.t); }), true);
  p.add("cc", columnOf(log.cubes, [](const CE& e) { return e.cube; }), false);
  p.add("cs", columnOf(log.cubes, [](const CE& e) { return static_cast<int>(e.state); }), false);
  p.add("cx", columnOf(log.cubes, [](const CE& e) { return cm(e.position.x()); }), false);
  p.add("cy", columnOf(log.cubes, [](const CE& e) { return cm(e.position.y()); }), false);
  p.add("cr", columnOf(log.cubes, [](const CE& e) { return e.carrier; }), false);
  using KE = ReplayLog::CounterEvent;
  p.add("kt", columnOf(log.counters, [&](const KE& e) { return when(e.t); }), true);
  p.add("kr", columnOf(log.counters, [](const KE& e) { return e.rover; }), false);
  p.add("kp", columnOf(log.counters, [](const KE& e) { return e.pickups; }), false);
  p.add("kg", columnOf(log.counters, [](const KE& e) { return e.failedGrabs; }), false);
  p.add("kd", columnOf(log.counters, [](const KE& e) { return e.dropoffs; }), false);
  using LE = ReplayLog::CellEvent;
  for (const auto& [prefix, events] :
       {std::pair{"m", &log.mapCells}, std::pair{"v", &log.coverage}}) {
    const std::string s(prefix);
    p.add(s + "t", columnOf(*events, [&](const LE& e) { return when(e.t); }), true);
    p.add(s + "l", columnOf(*events, [](const LE& e) { return e.layer; }), false);
    p.add(s + "c", columnOf(*events, [](const LE& e) { return e.col; }), true);
    p.add(s + "r", columnOf(*events, [](const LE& e) { return e.row; }), true);
    p.add(s + "v", columnOf(*events, [](const LE& e) { return e.value; }), false);
  }
}

std::string encodeReplay(const ReplayLog& log) {
  PageColumns p;
  p.header() = {{"format", "swarmplan-replay"},
                {"version", 1},
                {"tick", log.tick},
                {"map_resolution", log.mapResolution},
                {"coverage",
                 {{"origin", {log.coverageOrigin.x(), log.coverageOrigin.y()}},
                  {"resolution", log.coverageResolution},
                  {"cols", log.coverageCols},
                  {"rows", log.coverageRows}}}};
  std::vector<std::int32_t> frames;
  for (double t : log.frames) frames.push_back(ms(t));
  p.add("frames", std::move(frames), true);
  addEventColumns(p, log, ms);
  return p.bytes();
}

ReplayLog decodeReplay(const std::string& bytes, const std::string& source) {
  const PageColumns p = PageColumns::parse(bytes, source);
  const auto& h = p.header();
  if (h.value("format", "") != "swarmplan-replay" || h.value("version", 0) != 1)
    throw InputError(source + ": not a swarmplan-replay file of version 1");
  ReplayLog log;
  try {
    log.tick = h.at("tick").get<double>();
    log.mapResolution = h.at("map_resolution").get<double>();
    const auto& c = h.at("coverage");
    log.coverageOrigin =
        Vec2(c.at("origin").at(0).get<double>(), c.at("origin").at(1).get<double>());
    log.coverageResolution = c.at("resolution").get<double>();
    log.coverageCols = c.at("cols").get<int>();
    log.coverageRows = c.at("rows").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": header: " + e.what());
  }
  auto sameLength = [&](std::initializer_list<const char*> names) {
    std::size_t n = p.column(*names.begin()).size();
    for (const char* name : names)
      if (p.column(name).size() != n)
        throw InputError(source + ": column '" + name + "' has another length");
    return n;
  };
  for (std::int32_t t : p.column("frames")) log.frames.push_back(t / 1000.0);
  const std::size_t cubes = sameLength({"cube0x", "cube0y"});
  for (std::size_t i = 0; i < cubes; ++i)
    log.initialCubes.emplace_back(p.column("cube0x")[i] / 100.0, p.column("cube0y")[i] / 100.0);
  const std::size_t ce = sameLength({"ct", "cc", "cs", "cx", "cy", "cr"});
  for (std::size_t i = 0; i < ce; ++i) {
    const int cube = p.column("cc")[i], state = p.column("cs")[i];
    if (cube < 0 || static_cast<std::size_t>(cube) >= cubes || state < 0 || state > 3)
      throw InputError(source + ": cube event " + std::to_string(i) + " out of range");
    log.cubes.push_back({p.column("ct")[i] / 1000.0, cube, static_cast<ReplayLog::CubeCode>(state),
                         Vec2(p.column("cx")[i] / 100.0, p.column("cy")[i] / 100.0),
                         p.column("cr")[i]});
  }
  const std::size_t ke = sameLength({"kt", "kr", "kp", "kg", "kd"});
  for (std::size_t i = 0; i < ke; ++i)
    log.counters.push_back({p.column("kt")[i] / 1000.0, p.column("kr")[i], p.column("kp")[i],
                            p.column("kg")[i], p.column("kd")[i]});
  for (const auto& [prefix, events] :
       {std::pair{"m", &log.mapCells}, std::pair{"v", &log.coverage}}) {
    const std::string s(prefix);
    const std::size_t n = sameLength({(s + "t").c_str(), (s + "l").c_str(), (s + "c").c_str(),
                                      (s + "r").c_str(), (s + "v").c_str()});
    for (std::size_t i = 0; i < n; ++i)
      events->push_back({p.column(s + "t")[i] / 1000.0, p.column(s + "l")[i], p.column(s + "c")[i],
                         p.column(s + "r")[i], p.column(s + "v")[i]});
  }
  for (const auto& e : log.coverage)
    if (e.col < 0 || e.row < 0 || e.col >= log.coverageCols || e.row >= log.coverageRows)
      throw InputError(source + ": coverage cell out of the grid");
  return log;
}

}  // namespace swarmplan::viewer
