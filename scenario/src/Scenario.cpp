#include "swarmplan/scenario/Scenario.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/WorkLimits.hpp"
#include "swarmplan/scenario/CubeDistribution.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

namespace swarmplan {

const std::vector<std::string>& behaviourNames() {
  static const std::vector<std::string> names = {"swarmplan", "base-code"};
  return names;
}

void requireBehaviour(const std::string& name, const std::string& who) {
  const std::vector<std::string>& names = behaviourNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  throw UnknownNameError(who + " '" + name + "': not a behaviour (known: " + known + ")");
}

void Scenario::describe(ParameterTable& table) {
  world.describe(table, "");
  behaviour.describe(table, "");
  table.add("behaviour", &controller, "the rovers' controller: swarmplan or base-code");
  basecode.describe(table, "basecode.");
  arena.describe(table, "arena.");
  layoutParams.describe(table, "layout.");
  table.add("rovers", &rovers, "", "rovers in the swarm", 1, limits::kMaxRovers);
  table.add("minutes", &minutes, "min", "length of the round", 1e-6, limits::kMaxMinutes);
}

Field Scenario::buildField() const {
  if (customField)
    return layout ? withLayoutRocks(*customField, *layout, layoutParams) : *customField;
  ArenaParams a = arena;
  a.startPoseCount = rovers;  // keep rocks clear of every rover that will start here
  if (!layout) return buildArena(a, seed, name);
  a.rocks = 0;  // the layout's rocks replace the seeded ones
  return withLayoutRocks(buildArena(a, seed, name), *layout, layoutParams);
}

std::vector<Vec2> Scenario::layoutCubeCentres(const Field& field) const {
  if (!layout) return {};
  return layoutCubes(*layout, field, layoutParams, world.cubes.size);
}

std::vector<Pose2> Scenario::resolvedStartPoses() const {
  if (!startPoses.empty()) return startPoses;
  return swarmathonStartPoses(rovers, arena.start);
}

void Scenario::validate() const {
  const std::string who = "scenario " + name;
  if (rovers < 1) throw InputError(who + ": rovers = " + std::to_string(rovers) + ", needs >= 1");
  if (!(minutes > 0.0) || !std::isfinite(minutes))
    throw InputError(who + ": minutes = " + std::to_string(minutes) + ", needs > 0");
  // The work of the round, before anything is built for it (WorkLimits.hpp).
  const double roverSeconds = static_cast<double>(rovers) * minutes * 60.0;
  const double steps = roverSeconds / world.tick;
  if (steps > limits::kMaxRoverSteps)
    throw InputError(who + ": " + std::to_string(rovers) + " rovers for " + formatNumber(minutes) +
                     " min at a " + formatNumber(world.tick) + " s tick are " +
                     formatNumber(steps) + " rover-steps; a round has at most " +
                     formatNumber(limits::kMaxRoverSteps));
  const double rows = roverSeconds / std::max(world.traceInterval, world.tick);
  if (rows > limits::kMaxTraceRows)
    throw InputError(who + ": a trace row every " + formatNumber(world.traceInterval) +
                     " s gives " + formatNumber(rows) + " rows; a round's trace has at most " +
                     formatNumber(limits::kMaxTraceRows) + " (raise world.trace_interval)");
  if (!startPoses.empty() && static_cast<int>(startPoses.size()) != rovers)
    throw InputError(who + ": start_poses has " + std::to_string(startPoses.size()) +
                     " poses for " + std::to_string(rovers) + " rovers");
  if (strategy.empty()) throw InputError(who + ": strategy is empty");
  for (const RoverFailure& f : failures) {
    if (f.rover < 0 || f.rover >= rovers)
      throw InputError(who + ": failures: rover " + std::to_string(f.rover) +
                       " does not exist (rovers are numbered 0.." + std::to_string(rovers - 1) +
                       ")");
    if (!(f.at >= 0.0) || !std::isfinite(f.at))
      throw InputError(who + ": failures: rover " + std::to_string(f.rover) + " at " +
                       std::to_string(f.at) + " s: the time must be a finite number >= 0");
  }
  if (layout.has_value() != (distribution == "layout"))
    throw InputError(who + ": distribution '" + distribution + "' and " +
                     (layout ? "a layout" : "no layout") +
                     ": a layout's scenario has the distribution 'layout'");
  if (!layout) (void)parseDistribution(distribution);
  requireBehaviour(controller, who + ": behaviour");
  (void)worldProfile(profile);

  const Field field = buildField();
  if (!field.hasZone())
    throw InputError(who + ": field " + field.name() +
                     " has no collection zone; a simulated round needs one inside the field "
                     "(properties.zone in GeoJSON, zone: in YAML; planning needs none)");
  // The field frame's origin is the zone's centre (docs/CONVENTIONS.md): the rules' start
  // poses and every controller's initial home estimate are at (0, 0), so a zone elsewhere
  // would send the rovers home to the wrong place.
  const Vec2 zoneCentre = field.zone().centre;
  if (zoneCentre.norm() > 1e-9)
    throw InputError(who + ": the collection zone of field " + field.name() + " is centred at (" +
                     std::to_string(zoneCentre.x()) + ", " + std::to_string(zoneCentre.y()) +
                     "); a simulated field must have its zone centred at the origin (0, 0)");
  const std::vector<Pose2> poses = resolvedStartPoses();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Vec2& p = poses[i].position;
    if (!field.contains(p))
      throw InputError(who + ": start pose " + std::to_string(i + 1) + " (" +
                       std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                       ") is outside the field " + field.name());
  }
  (void)layoutCubeCentres(field);
}

namespace {

namespace fs = std::filesystem;

const ArenaPreset* findPreset(const std::string& name) {
  for (const ArenaPreset& p : arenaPresets())
    if (p.name == name) return &p;
  return nullptr;
}

Scenario fromPreset(const ArenaPreset& preset) {
  Scenario s;
  s.name = preset.name;
  s.arena = preset.arena;
  s.rovers = preset.rovers;
  s.minutes = preset.minutes;
  return s;
}

/// Reads a scenario YAML file; `file` names every error.
class ScenarioReader {
 public:
  explicit ScenarioReader(std::string file) : file_(std::move(file)) {}

  ScenarioSource read(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      fail(std::string("malformed YAML: ") + e.what());
    }
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) fail("a scenario must be a YAML mapping");

    static const std::set<std::string> known = {
        "preset",  "name",  "rovers", "minutes", "seed",        "strategy", "distribution", "noise",
        "profile", "arena", "field",  "params",  "start_poses", "failures", "layout"};
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      if (!known.count(key)) fail("unknown key '" + key + "'");
    }

    // The preset is the base everything else overrides.
    const std::string presetName =
        root["preset"].IsDefined() ? scalar(root["preset"], "preset") : "swarmathon-prelim";
    const ArenaPreset* preset = nullptr;
    rethrow("preset", [&] { preset = &arenaPreset(presetName); });
    ScenarioSource source;
    source.origin = file_;
    source.isFile = true;
    Scenario& s = source.base;
    s = fromPreset(*preset);
    s.name =
        root["name"].IsDefined() ? scalar(root["name"], "name") : fs::path(file_).stem().string();

    if (root["seed"].IsDefined()) s.seed = parseSeed(scalar(root["seed"], "seed"));
    if (root["rovers"].IsDefined())
      source.parameters.push_back({"rovers", scalar(root["rovers"], "rovers"), "rovers"});
    if (root["minutes"].IsDefined())
      source.parameters.push_back({"minutes", scalar(root["minutes"], "minutes"), "minutes"});
    if (root["strategy"].IsDefined()) s.strategy = scalar(root["strategy"], "strategy");
    if (root["distribution"].IsDefined()) {
      s.distribution = scalar(root["distribution"], "distribution");
      rethrow("distribution", [&] { (void)parseDistribution(s.distribution); });
    }
    if (root["layout"].IsDefined()) {
      if (root["distribution"].IsDefined())
        fail("give either 'layout' (cubes and rocks from a file) or 'distribution', not both");
      // A relative path is relative to the scenario file's folder.
      fs::path path = scalar(root["layout"], "layout");
      if (path.is_relative()) path = fs::path(file_).parent_path() / path;
      rethrow("layout", [&] { s.layout = readLayout(path.lexically_normal().string()); });
      s.distribution = "layout";
    }
    if (root["noise"].IsDefined() && root["profile"].IsDefined())
      fail("give the world profile once: 'profile' (or its older name 'noise')");
    for (const char* key : {"profile", "noise"}) {
      if (!root[key].IsDefined()) continue;
      source.profile = scalar(root[key], key);
      rethrow(key, [&] { (void)worldProfile(source.profile); });
    }

    if (root["arena"].IsDefined()) {
      if (!root["arena"].IsMap()) fail("arena must be a mapping of arena parameters");
      for (const auto& [key, value] : flatten(root["arena"], "arena."))
        source.parameters.push_back({key, value, key});
    }
    if (root["params"].IsDefined()) {
      if (!root["params"].IsMap()) fail("params must be a mapping of parameter names to values");
      for (const auto& [key, value] : flatten(root["params"], "")) {
        if (key.rfind("strategy.", 0) == 0) {
          s.strategyParams.emplace_back(key, value);
        } else {
          source.parameters.push_back({key, value, "params." + key});
        }
      }
    }
    if (root["field"].IsDefined()) {
      const YAML::Node field = root["field"];
      if (!field.IsMap()) fail("field must be a mapping (preset, geojson or outer)");
      YAML::Emitter out;
      out << field;
      const std::string dir = fs::path(file_).parent_path().string();
      s.customField = parseYamlField(out.c_str(), file_ + ": field", dir, s.seed);
    }
    if (root["start_poses"].IsDefined()) s.startPoses = poses(root["start_poses"]);
    if (root["failures"].IsDefined()) s.failures = failures(root["failures"]);
    return source;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_ + ": " + what); }

  template <class F>
  void rethrow(const std::string& key, F&& f) const {
    try {
      f();
    } catch (const UnknownNameError& e) {
      throw UnknownNameError(file_ + ": " + key + ": " + e.what());
    } catch (const InputError& e) {
      throw InputError(file_ + ": " + key + ": " + e.what());
    }
  }

  std::string scalar(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail("key '" + key + "' must be a single value");
    return n.Scalar();
  }

  std::uint64_t parseSeed(const std::string& text) const {
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size())
      fail("seed '" + text + "' is not a non-negative integer");
    return v;
  }

  std::vector<std::pair<std::string, std::string>> flatten(const YAML::Node& n,
                                                           const std::string& prefix) const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& kv : n) {
      const std::string name = prefix + kv.first.as<std::string>();
      if (kv.second.IsMap()) {
        auto inner = flatten(kv.second, name + ".");
        out.insert(out.end(), inner.begin(), inner.end());
      } else if (kv.second.IsScalar()) {
        out.emplace_back(name, kv.second.Scalar());
      } else {
        fail("key '" + name + "' must be a value or a mapping");
      }
    }
    return out;
  }

  double number(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(what + " is not a number");
    double v = 0.0;
    const std::string& t = n.Scalar();
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v))
      fail(what + " '" + t + "' is not a number");
    return v;
  }

  std::vector<RoverFailure> failures(const YAML::Node& n) const {
    if (!n.IsSequence()) fail("failures must be a list of {rover: INDEX, at: SECONDS}");
    std::vector<RoverFailure> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string what = "failures[" + std::to_string(i) + "]";
      const YAML::Node f = n[i];
      if (!f.IsMap()) fail(what + " must be a mapping {rover: INDEX, at: SECONDS}");
      for (const auto& kv : f) {
        const std::string key = kv.first.as<std::string>();
        if (key != "rover" && key != "at") fail(what + ": unknown key '" + key + "'");
      }
      if (!f["rover"].IsDefined() || !f["at"].IsDefined())
        fail(what + " needs both 'rover' and 'at'");
      const double rover = number(f["rover"], what + " rover");
      if (rover != std::floor(rover) || rover < 0.0 || rover > 1e9)
        fail(what + " rover '" + f["rover"].Scalar() + "' is not a rover index (0, 1, ...)");
      const double at = number(f["at"], what + " at");
      if (at < 0.0) fail(what + " at '" + f["at"].Scalar() + "' must be >= 0 s");
      out.push_back(RoverFailure{static_cast<int>(rover), at});
    }
    return out;
  }

  std::vector<Pose2> poses(const YAML::Node& n) const {
    if (!n.IsSequence()) fail("start_poses must be a list of [x, y] or [x, y, yaw]");
    std::vector<Pose2> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string what = "start_poses[" + std::to_string(i) + "]";
      const YAML::Node p = n[i];
      if (!p.IsSequence() || p.size() < 2 || p.size() > 3)
        fail(what + " must be [x, y] or [x, y, yaw]");
      Pose2 pose;
      pose.position = Vec2(number(p[0], what + " x"), number(p[1], what + " y"));
      // Without a yaw the rover faces the centre, as the rules' start poses do.
      pose.yaw = p.size() == 3 ? number(p[2], what + " yaw")
                               : wrapAngle(std::atan2(-pose.position.y(), -pose.position.x()));
      out.push_back(pose);
    }
    return out;
  }

  std::string file_;
};

}  // namespace

RoverFailure parseRoverFailure(const std::string& text) {
  const std::size_t at = text.find('@');
  const std::string usage = "'" + text + "': expected ROVER@SECONDS, e.g. 1@600";
  if (at == std::string::npos) throw InputError(usage);
  const std::string roverText = text.substr(0, at);
  const std::string timeText = text.substr(at + 1);
  int rover = 0;
  {
    const auto [ptr, ec] =
        std::from_chars(roverText.data(), roverText.data() + roverText.size(), rover);
    if (roverText.empty() || ec != std::errc() || ptr != roverText.data() + roverText.size() ||
        rover < 0)
      throw InputError(usage + " (the rover is a 0-based index)");
  }
  double seconds = 0.0;
  {
    const auto [ptr, ec] =
        std::from_chars(timeText.data(), timeText.data() + timeText.size(), seconds);
    if (timeText.empty() || ec != std::errc() || ptr != timeText.data() + timeText.size() ||
        !std::isfinite(seconds) || seconds < 0.0)
      throw InputError(usage + " (the time is in seconds, >= 0)");
  }
  return RoverFailure{rover, seconds};
}

ScenarioSource readScenarioSource(const std::string& presetOrPath) {
  if (const ArenaPreset* preset = findPreset(presetOrPath)) {
    ScenarioSource source;
    source.origin = presetOrPath;
    source.base = fromPreset(*preset);
    return source;
  }
  std::error_code ec;
  if (!fs::is_regular_file(presetOrPath, ec)) {
    std::string names;
    for (const ArenaPreset& p : arenaPresets()) names += (names.empty() ? "" : ", ") + p.name;
    throw UnknownNameError("'" + presetOrPath + "' is neither a scenario preset (" + names +
                           ") nor a scenario file");
  }
  return parseScenarioSource(readTextFile(presetOrPath), presetOrPath);
}

ScenarioSource parseScenarioSource(const std::string& text, const std::string& file) {
  try {
    return ScenarioReader(file).read(text);
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp throws past the checks above (a mapping used as a key, ...).
    throw InputError(file + ": " + e.what());
  }
}

Scenario loadScenario(const std::string& presetOrPath) {
  return resolveScenario(readScenarioSource(presetOrPath), ScenarioOverrides{});
}

}  // namespace swarmplan
