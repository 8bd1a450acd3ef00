// `swarmplan-rover --strategy NAME --rovers A,B,...`: runs a swarmplan strategy live. Rover k
// of the list gets RoverId k, the scenario's start pose k, a RosRoverIO over its topics and a
// BehaviourController built by buildControllers (RoverAssembly.hpp), as the simulator builds
// them: the run's seed for its strategy and path planner, the shared map. The Bus is one
// shared topic; the shared map listens on it as one more recipient and is updated once per
// tick. Each tick (driver.rate, ROS time) a rover with fresh odometry is stepped and a stale one
// is sent stop.
#include <iostream>
#include <memory>
#include <string>

#include "DriverLoop.hpp"
#include "DriverSetup.hpp"
#include "RosBus.hpp"
#include "RosModes.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/SeedOption.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/scenario/RoverAssembly.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"
#include "swarmplan/swarm/FrameCalibrator.hpp"
#include "swarmplan/swarm/SharedMapFeed.hpp"

namespace swarmplan::ros1 {

int runRosStrategyMode(const RosStrategyOptions& o) {
  const TopicProfile profile = parseTopicProfile(o.profile);
  const std::vector<std::string> names = parseRoverNames(o.rovers, "--rovers");
  if (!(o.duration >= 0.0)) throw InputError("--duration: must be >= 0");
  if (o.busTopic.empty() || o.busTopic.front() != '/')
    throw InputError("--bus-topic '" + o.busTopic + "': a global topic name starts with '/'");
  const StrategyRegistry strategies = builtinStrategies();
  ScenarioOverrides overrides;
  overrides.strategy = o.strategy;
  overrides.rovers = static_cast<int>(names.size());
  if (!o.seed.empty()) overrides.seed = parseSeedOption(o.seed);
  overrides.params = o.params;
  const DriverSettings settings = resolveDriverSettings(o.scenario, overrides, &strategies);
  const Scenario& scenario = settings.scenario;
  const std::vector<Pose2> starts = scenario.resolvedStartPoses();
  const Field knownField = knownFieldOf(scenario.buildField(), scenario.world.obstaclesKnown);
  SharedMap map(scenario.world.map.resolution);
  std::vector<std::unique_ptr<Controller>> controllers =
      buildControllers(scenario, strategies, starts, SwarmEnvironment{&knownField, &map, nullptr});

  RosNode node("swarmplan_rover_swarm");
  std::vector<RoverId> ids;
  for (std::size_t i = 0; i < names.size(); ++i) ids.push_back(RoverId{static_cast<int>(i)});
  // The shared map hears the bus as one more local recipient, with an id no rover has.
  const RoverId mapListener{static_cast<int>(names.size())};
  std::vector<RoverId> recipients = ids;
  recipients.push_back(mapListener);
  RosBus bus(o.busTopic, recipients);
  SharedMapFeed mapFeed(bus, mapListener, map, scenario.world.map.writer, &knownField);
  std::vector<std::unique_ptr<RosRoverIO>> ios;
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
  }
  std::cout << "swarmplan-rover: strategy " << o.strategy << " on " << names.size() << " rovers ("
            << toString(profile) << " profile, bus " << o.busTopic << ", "
            << (node.simulatedTime() ? "simulated" : "wall") << " time)" << std::endl;

  bool ok = false;
  ControlTicker ticker(node, settings.driver, all);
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
    mapFeed.update(SimTime{now});
    if (o.duration > 0.0 && now - t0 >= o.duration) break;
  }
  stopAll(node, all, settings.driver);
  std::cout << "swarmplan-rover: stopped " << names.size() << " rovers after " << now - t0 << " s; "
            << bus.heard() << " bus messages heard" << std::endl;
  std::cout << "shared map: " << map.visitedCells() << " visited cells, " << map.obstacleCells()
            << " obstacle cells; run seed " << scenario.seed << std::endl;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::cout << "  " << names[i] << ": " << controllers[i]->stateName();
    // The field's frame as the rover ended with it (docs/BEHAVIOUR.md "Calibration").
    if (const auto* b = dynamic_cast<const BehaviourController*>(controllers[i].get())) {
      const FrameCalibrator& c = b->calibration();
      constexpr double kDegrees = 180.0 / kPi;
      std::cout << "; calibration "
                << (c.estimated() ? "estimated (team " + std::to_string(c.teamHeard()) + ")"
                                  : std::string("told or assumed"))
                << ": compass offset " << c.compassOffset() * kDegrees << " deg, GPS rotation "
                << c.gpsRotation() * kDegrees << " deg";
    }
    std::cout << std::endl;
  }
  return ticker.failed().empty() ? 0 : 1;
}

}  // namespace swarmplan::ros1
