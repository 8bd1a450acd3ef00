// `swarmplan-rover --strategy NAME --rovers A,B,...`: runs a swarmplan strategy live. Rover k
// of the list gets RoverId k, the scenario's start pose k, a RosRoverIO over its topics and a
// BehaviourController with the strategy, exactly as runSimulation builds them; the Bus is one
// shared topic. Each tick (driver.rate, ROS time) a rover with fresh odometry is stepped and a
// stale one is sent stop.
#include <iostream>
#include <memory>

#include "DriverLoop.hpp"
#include "DriverSetup.hpp"
#include "RosBus.hpp"
#include "RosModes.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/SeedOption.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

namespace swarmplan::ros1 {

int runRosStrategyMode(const RosStrategyOptions& o) {
  const TopicProfile profile = parseTopicProfile(o.profile);
  const std::vector<std::string> names = parseRoverNames(o.rovers, "--rovers");
  if (!(o.duration >= 0.0)) throw InputError("--duration: must be >= 0");
  if (o.busTopic.empty() || o.busTopic.front() != '/')
    throw InputError("--bus-topic '" + o.busTopic + "': a global topic name starts with '/'");
  StrategyRegistry strategies = builtinStrategies();
  StrategyEntry& entry = strategies.get(o.strategy);
  DriverSettings settings{loadScenario(o.scenario), {}, {}};
  settings.scenario.rovers = static_cast<int>(names.size());
  settings.scenario.strategy = o.strategy;
  if (!o.seed.empty()) settings.scenario.seed = parseSeedOption(o.seed);
  applyParams(o.params, settings, &entry);
  const Scenario& scenario = settings.scenario;
  const std::vector<Pose2> starts = scenario.resolvedStartPoses();
  const Field field = scenario.buildField();
  // What the strategies may know of the field, as in runSimulation: the walls and the zone,
  // and the rocks only when the scenario says they are known.
  const Field knownField = scenario.world.obstaclesKnown
                               ? field
                               : Field::create(field.name(), PolygonWithHoles{field.outer(), {}},
                                               field.zone(), field.name());

  RosNode node("swarmplan_rover_swarm");
  std::vector<RoverId> ids;
  for (std::size_t i = 0; i < names.size(); ++i) ids.push_back(RoverId{static_cast<int>(i)});
  RosBus bus(o.busTopic, ids);
  std::vector<std::unique_ptr<RosRoverIO>> ios;
  std::vector<std::unique_ptr<BehaviourController>> controllers;
  std::vector<RosRoverIO*> all;
  for (std::size_t i = 0; i < names.size(); ++i) {
    RosRoverConfig config;
    config.name = names[i];
    config.profile = profile;
    config.id = ids[i];
    config.swarmSize = static_cast<int>(names.size());
    config.driver = settings.driver;
    config.swarmie = settings.swarmie;
    ios.push_back(std::make_unique<RosRoverIO>(config, &bus));
    all.push_back(ios.back().get());
    StrategySetup setup;
    setup.id = ids[i];
    setup.swarmSize = static_cast<int>(names.size());
    setup.seed = scenario.seed;
    setup.field = &knownField;
    setup.start = starts[i];
    BehaviourEnvironment environment;
    environment.knownField = &knownField;
    controllers.push_back(std::make_unique<BehaviourController>(
        entry.make(setup), scenario.behaviour, starts[i], environment));
  }
  std::cout << "swarmplan-rover: strategy " << o.strategy << " on " << names.size() << " rovers ("
            << toString(profile) << " profile, bus " << o.busTopic << ", "
            << (node.simulatedTime() ? "simulated" : "wall") << " time)" << std::endl;

  bool ok = false;
  ControlTicker ticker(node, settings.driver);
  const double t0 = ticker.start(ok);
  std::vector<bool> wasStale(names.size(), false);
  double now = t0;
  while (ok && ticker.next(now)) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      RosRoverIO& io = *ios[i];
      io.beginTick(now);
      if (io.stale(now)) {
        if (io.hasOdometry() && !wasStale[i]) {
          std::cout << "watchdog: " << names[i] << " has no fresh odometry: stopped" << std::endl;
          wasStale[i] = true;
        }
        io.stop();
        continue;
      }
      if (wasStale[i]) std::cout << "watchdog: " << names[i] << " odometry is back" << std::endl;
      wasStale[i] = false;
      controllers[i]->step(SimTime{now}, io);
    }
    if (o.duration > 0.0 && now - t0 >= o.duration) break;
  }
  stopAll(node, all, settings.driver);
  std::cout << "swarmplan-rover: stopped " << names.size() << " rovers after " << now - t0 << " s; "
            << bus.heard() << " bus messages heard" << std::endl;
  for (std::size_t i = 0; i < names.size(); ++i)
    std::cout << "  " << names[i] << ": " << controllers[i]->stateName() << std::endl;
  return 0;
}

}  // namespace swarmplan::ros1
