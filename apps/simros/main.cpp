// swarmplan-sim-ros: the kinematic simulator (sim/World) on ROS 1. Each simulated rover gets a
// SimRosBridge as its controller: its readings go out on its topics (per --profile) and its
// commands come in from them, so that swarmplan-rover (or any ROS node) drives it. /clock
// carries simulated time (the master's /use_sim_time is set), advancing at --rate times real
// time. /swarmplan/score has the score at 1 Hz. On the end of --duration, SIGINT or SIGTERM it
// writes --summary (JSON, all or nothing) and prints the score; cubes are conserved.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "DriverSetup.hpp"
#include "RosNode.hpp"
#include "SimLink.hpp"
#include "SimRosBridge.hpp"
#include "TopicProfile.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/SeedOption.hpp"
#include "swarmplan/sim/CubeLayout.hpp"
#include "swarmplan/sim/World.hpp"

namespace {

using namespace swarmplan;
using namespace swarmplan::ros1;

struct SimRosOptions {
  std::string scenario = "swarmathon-prelim";
  std::string seed;
  double rate = 1.0;
  int rovers = 0;
  std::string names;
  std::string profile = "generic";
  std::string noise;
  std::vector<std::string> params;
  double duration = 0.0;
  std::string summary;
  std::vector<std::string> cutOdometry;
  std::string pauseClock;
};

// "SECONDS", finite and >= 0, or -1.
double parseSeconds(const std::string& text) {
  try {
    std::size_t used = 0;
    const double t = std::stod(text, &used);
    return used == text.size() && t >= 0.0 && std::isfinite(t) ? t : -1.0;
  } catch (const std::exception&) {
    return -1.0;
  }
}

// "AFTER:FOR" -> (AFTER, FOR), simulated seconds.
std::pair<double, double> parsePause(const std::string& text) {
  const auto colon = text.find(':');
  const double after = colon == std::string::npos ? -1.0 : parseSeconds(text.substr(0, colon));
  const double length = colon == std::string::npos ? -1.0 : parseSeconds(text.substr(colon + 1));
  if (!(after >= 0.0) || !(length > 0.0))
    throw InputError("--pause-clock '" + text + "': expected AFTER:FOR (seconds, FOR > 0)");
  return {after, length};
}

// "NAME:SECONDS" -> (NAME, SECONDS)
std::pair<std::string, double> parseCut(const std::string& text) {
  const auto colon = text.rfind(':');
  const double t = colon == std::string::npos ? -1.0 : parseSeconds(text.substr(colon + 1));
  if (!(t >= 0.0))
    throw InputError("--cut-odometry '" + text + "': expected NAME:SECONDS (seconds >= 0)");
  return {text.substr(0, colon), t};
}

nlohmann::ordered_json summaryJson(const World& world, const Scenario& scenario,
                                   const std::string& profile,
                                   const std::vector<std::string>& names,
                                   const std::vector<SimRosBridge*>& bridges,
                                   const std::vector<std::vector<std::array<double, 3>>>& tracks,
                                   const std::optional<std::array<double, 2>>& clockPaused,
                                   bool interrupted) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["profile"] = profile;
  j["noise"] = scenario.profile;
  j["seed"] = scenario.seed;
  j["sim_seconds"] = world.now().seconds;
  j["interrupted"] = interrupted;
  if (clockPaused) j["clock_paused"] = {(*clockPaused)[0], (*clockPaused)[1]};  // [from, to] s
  j["cubes_total"] = static_cast<int>(world.cubes().size());
  j["collected"] = world.collected();
  j["carried"] = world.carried();
  j["in_field"] = world.inField();
  j["conserved"] = world.collected() + world.carried() + world.inField() ==
                   static_cast<int>(world.cubes().size());
  nlohmann::ordered_json rovers = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const RoverTruth& t = world.rovers()[i];
    nlohmann::ordered_json r;
    r["name"] = names[i];
    r["final_pose"] = {t.pose.position.x(), t.pose.position.y(), t.pose.yaw};
    r["distance_m"] = t.distance;
    r["pickups"] = t.pickups;
    r["dropoffs"] = t.dropoffs;
    r["commands_heard"] = bridges[i]->commandsHeard();
    if (const auto cut = bridges[i]->odometryCutAt()) r["odometry_cut_at"] = *cut;
    nlohmann::ordered_json changes = nlohmann::ordered_json::array();
    for (const CommandChange& c : bridges[i]->commandLog())
      changes.push_back({c.time, c.command.linear, c.command.angular});
    r["command_changes"] = changes;  // [t s, linear m/s, angular rad/s]
    nlohmann::ordered_json track = nlohmann::ordered_json::array();
    for (const auto& p : tracks[i]) track.push_back({p[0], p[1], p[2]});
    r["track"] = track;  // [t s, x m, y m], true positions every tick
    rovers.push_back(r);
  }
  j["rovers"] = rovers;
  return j;
}

int run(const SimRosOptions& o, const CLI::App& app) {
  const TopicProfile profile = parseTopicProfile(o.profile);
  if (!(o.rate > 0.0) || !std::isfinite(o.rate))
    throw InputError("--rate: must be > 0 (times real time)");
  if (!(o.duration >= 0.0)) throw InputError("--duration: must be >= 0");
  std::vector<std::string> names;
  if (!o.names.empty()) names = parseRoverNames(o.names, "--names");
  ScenarioOverrides overrides;
  if (app.count("--rovers") > 0) {
    overrides.rovers = o.rovers;
  } else if (!names.empty()) {
    overrides.rovers = static_cast<int>(names.size());
  }
  if (!o.seed.empty()) overrides.seed = parseSeedOption(o.seed);
  if (!o.noise.empty()) overrides.profile = o.noise;
  overrides.params = o.params;
  const DriverSettings settings = resolveDriverSettings(o.scenario, overrides, nullptr);
  const Scenario& scenario = settings.scenario;
  if (names.empty())
    for (int i = 0; i < scenario.rovers; ++i) names.push_back("rover" + std::to_string(i));
  if (static_cast<int>(names.size()) != scenario.rovers)
    throw InputError("--names '" + o.names + "': " + std::to_string(names.size()) + " names for " +
                     std::to_string(scenario.rovers) + " rovers");
  std::map<std::string, double> cuts;
  for (const std::string& c : o.cutOdometry) {
    const auto [name, t] = parseCut(c);
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw InputError("--cut-odometry '" + c + "': no rover named '" + name + "'");
    cuts[name] = t;
  }
  if (!o.summary.empty()) {
    const std::filesystem::path parent = std::filesystem::path(o.summary).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
      throw InputError("--summary '" + o.summary + "': no such directory");
  }
  const double seconds = o.duration > 0.0 ? o.duration : scenario.minutes * 60.0;
  std::optional<std::pair<double, double>> pause;
  if (!o.pauseClock.empty()) pause = parsePause(o.pauseClock);

  Field field = scenario.buildField();
  const std::vector<Pose2> starts = scenario.resolvedStartPoses();
  const CubeLayout layout = placeCubes(field, parseDistribution(scenario.distribution),
                                       scenario.world.cubes, starts, scenario.seed);
  World world(std::move(field), scenario.world, starts, layout.cubes, scenario.seed);

  RosNode node("swarmplan_sim_ros");
  ClockLink clock;
  std::vector<SimRosBridge*> bridges;
  {
    std::vector<std::unique_ptr<Controller>> controllers;
    for (const std::string& name : names) {
      BridgeConfig config;
      config.name = name;
      config.profile = profile;
      config.swarmie = settings.swarmie;
      config.sonar = scenario.world.sonar;
      if (cuts.count(name) > 0) config.cutOdometryAfter = cuts[name];
      auto bridge = std::make_unique<SimRosBridge>(config);
      bridges.push_back(bridge.get());
      controllers.push_back(std::move(bridge));
    }
    world.setControllers(std::move(controllers));
  }
  const auto publishScore = [&] {
    clock.score(WireScore{world.now().seconds, static_cast<std::int32_t>(world.cubes().size()),
                          world.collected(), world.carried(), world.inField()});
  };
  std::vector<std::vector<std::array<double, 3>>> tracks(names.size());
  const auto record = [&] {
    for (std::size_t i = 0; i < names.size(); ++i) {
      const Vec2& p = world.rovers()[i].pose.position;
      tracks[i].push_back({world.now().seconds, p.x(), p.y()});
    }
  };
  record();
  publishScore();
  std::cout << "swarmplan-sim-ros: " << scenario.name << ", " << names.size() << " rovers ("
            << toString(profile) << " profile), " << world.cubes().size() << " cubes, " << seconds
            << " s at " << o.rate << "x real time; master " << node.masterUri() << "\nready"
            << std::endl;

  const double tick = scenario.world.tick;
  // The only wall clock read: pacing simulated time to --rate (never in any result).
  const auto wallStart = std::chrono::steady_clock::now();
  double nextScore = 1.0;
  // --pause-clock: [from, to] of simulated time without /clock, once a rover has heard a command.
  std::optional<std::array<double, 2>> clockPaused;
  while (!RosNode::stopRequested() && world.now().seconds + 1e-9 < seconds) {
    node.spinOnce();
    world.tick();
    record();
    const double t = world.now().seconds;
    if (pause && !clockPaused &&
        std::any_of(bridges.begin(), bridges.end(),
                    [](const SimRosBridge* b) { return b->commandsHeard() > 0; }))
      clockPaused = std::array<double, 2>{t + pause->first, t + pause->first + pause->second};
    if (!clockPaused || t + 1e-9 < (*clockPaused)[0] || t + 1e-9 >= (*clockPaused)[1])
      clock.clock(t);
    if (world.now().seconds + 1e-9 >= nextScore) {
      publishScore();
      nextScore += 1.0;
    }
    const double due = static_cast<double>(world.tickCount()) * tick / o.rate;
    const double ahead =
        due - std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    if (ahead > 0.0) node.spinWall(ahead);
  }
  const bool interrupted = RosNode::stopRequested();
  publishScore();
  if (!o.summary.empty())
    writeFileAtomic(o.summary, summaryJson(world, scenario, toString(profile), names, bridges,
                                           tracks, clockPaused, interrupted)
                                       .dump(1) +
                                   "\n");
  std::cout << "swarmplan-sim-ros: " << world.now().seconds << " s simulated: collected "
            << world.collected() << ", carried " << world.carried() << ", in the field "
            << world.inField() << " of " << world.cubes().size() << " cubes" << std::endl;
  node.spinWall(0.1);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "swarmplan-sim-ros: the kinematic simulator on ROS 1. Each simulated rover publishes its\n"
      "sensors on /<name>/... and takes its commands from there (topics per --profile, see\n"
      "docs/ROVER_DRIVER.md); /clock carries simulated time and /use_sim_time is set, so that\n"
      "swarmplan-rover can drive the rovers faster than real time. Ends after --duration (or\n"
      "the scenario's round), on SIGINT or SIGTERM; writes --summary then."};
  app.name("swarmplan-sim-ros");
  SimRosOptions o;
  app.add_option("--scenario", o.scenario, "a preset name or a YAML scenario file")
      ->type_name("NAME|FILE")
      ->capture_default_str();
  app.add_option("--seed", o.seed, "run seed (default: the scenario's)")->type_name("S");
  app.add_option("--rate", o.rate, "simulated seconds per wall second")
      ->type_name("X")
      ->capture_default_str();
  app.add_option("--rovers", o.rovers, "number of rovers (default: the scenario's)")
      ->type_name("N");
  app.add_option("--names", o.names, "the rovers' ROS namespaces (default: rover0,rover1,...)")
      ->type_name("NAME,NAME,...");
  app.add_option("--profile", o.profile, "topic profile: generic or swarmie")
      ->type_name("NAME")
      ->capture_default_str();
  app.add_option("--noise", o.noise,
                 "world profile: swarmathon, ideal, gazebo or physical (`swarmplan scenarios "
                 "--profiles`; --profile here is the topic profile)")
      ->type_name("NAME");
  app.add_option("--param", o.params, "NAME=VALUE, repeatable: a scenario or swarmie.* parameter")
      ->type_name("NAME=VALUE");
  app.add_option("--duration", o.duration, "simulated seconds to run (0: the scenario's round)")
      ->type_name("S")
      ->capture_default_str();
  app.add_option("--summary", o.summary, "write the final score, commands and tracks here (JSON)")
      ->type_name("FILE");
  app.add_option("--cut-odometry", o.cutOdometry,
                 "NAME:SECONDS, repeatable: stop publishing that rover's odometry SECONDS after "
                 "its first command (a fault for testing watchdogs)")
      ->type_name("NAME:T");
  app.add_option("--pause-clock", o.pauseClock,
                 "AFTER:FOR: AFTER simulated seconds after the first command a rover hears, stop "
                 "publishing /clock for FOR simulated seconds while the world runs on (a fault for "
                 "testing the driver's clock timeout; the summary gives clock_paused)")
      ->type_name("AFTER:FOR");
  try {
    app.parse(argc, argv);
    return run(o, app);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarmplan-sim-ros: error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "swarmplan-sim-ros: error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const RosUnavailableError& e) {
    std::cerr << "swarmplan-sim-ros: error: " << oneLine(e.what()) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "swarmplan-sim-ros: internal error: " << oneLine(e.what()) << "\n";
    return 1;
  }
}
