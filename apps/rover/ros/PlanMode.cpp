// `swarmplan-rover --plan plan.json --rover NAME [--index I]`: drives one rover along its route
// with the PathFollower the simulator's behaviour uses, its pose estimated from odometry, IMU
// and GPS (PoseEstimator) from the scenario's start pose for rover I. On the swarmie profile
// the route's waypoints have ids 0..n-1; waypoints/cmd may add or remove waypoints on the way,
// and each reached waypoint is reported on the waypoints topic.
#include <iostream>

#include "DriverLoop.hpp"
#include "DriverSetup.hpp"
#include "RosModes.hpp"
#include "WaypointQueue.hpp"
#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/planners/plan/Plan.hpp"
#include "swarmplan/swarm/PathFollower.hpp"
#include "swarmplan/swarm/PoseEstimator.hpp"

namespace swarmplan::ros1 {

int runRosPlanMode(const RosPlanOptions& o) {
  validateRoverName(o.rover, "--rover");
  const TopicProfile profile = parseTopicProfile(o.profile);
  const Plan plan = planFromJson(readTextFile(o.plan), o.plan);
  if (o.index < 0 || o.index >= static_cast<int>(plan.routes.size()))
    throw InputError("--index " + std::to_string(o.index) + ": the plan has " +
                     std::to_string(plan.routes.size()) + " routes (0.." +
                     std::to_string(plan.routes.size() - 1) + ")");
  if (!(o.duration >= 0.0)) throw InputError("--duration: must be >= 0");
  ScenarioOverrides overrides;
  overrides.rovers = static_cast<int>(plan.routes.size());
  overrides.params = o.params;
  const DriverSettings settings = resolveDriverSettings(o.scenario, overrides, nullptr);
  const std::vector<Pose2> starts = settings.scenario.resolvedStartPoses();
  const Pose2 start = starts.at(static_cast<std::size_t>(o.index));
  const RoverRoute& route = plan.routes[static_cast<std::size_t>(o.index)];

  RosNode node("swarmplan_rover_" + o.rover);
  RosRoverConfig config;
  config.name = o.rover;
  config.profile = profile;
  config.id = RoverId{o.index};
  config.swarmSize = static_cast<int>(plan.routes.size());
  config.driver = settings.driver;
  config.swarmie = settings.swarmie;
  RosRoverIO io(config, nullptr);

  PoseEstimator estimator(settings.scenario.behaviour.localisation, start);
  PathFollower follower(settings.scenario.behaviour.drive);
  WaypointQueue queue(route.waypoints);
  follower.setPath(queue.points());
  const std::size_t total = route.waypoints.size();
  std::size_t reached = 0;
  std::cout << "swarmplan-rover: " << o.rover << " (" << toString(profile) << ") drives route "
            << o.index << " of " << o.plan << ": " << total << " waypoints, "
            << (node.simulatedTime() ? "simulated" : "wall") << " time" << std::endl;

  bool ok = false;
  ControlTicker ticker(node, settings.driver, {&io});
  const double t0 = ticker.start(ok);
  bool wasStale = false;
  bool waiting = false;
  bool finished = queue.remaining().empty();
  std::size_t passed = 0;  // waypoints of the follower's current path already reached
  double now = t0;
  while (ok && !finished && ticker.next(now)) {
    io.beginTick(now);
    const std::vector<WaypointCommand> commands = io.takeWaypointCommands();
    if (!commands.empty()) {
      // A new path starts from the first waypoint not yet reached.
      queue.reachedFront(passed);
      passed = 0;
      for (const WaypointCommand& c : commands) queue.apply(c);
      follower.setPath(queue.points());
    }
    if (io.stale(now)) {
      if (!io.hasOdometry()) {
        if (!waiting) std::cout << "waiting for " << o.rover << "'s odometry" << std::endl;
        waiting = true;
      } else if (!wasStale) {
        std::cout << "watchdog: " << o.rover << " has no fresh odometry: stopped" << std::endl;
        wasStale = true;
      }
      io.stop();
    } else {
      if (wasStale) std::cout << "watchdog: " << o.rover << " odometry is back" << std::endl;
      wasStale = false;
      estimator.update(SimTime{now}, io.odometry(), io.imu(), io.gps());
      const PathFollowResult r = follower.step(estimator.pose(), io);
      for (; passed < r.nextWaypoint && passed < queue.remaining().size(); ++passed) {
        const IdentifiedWaypoint& w = queue.remaining()[passed];
        io.reportReached(w.id, w.point);
        ++reached;
        std::cout << "reached waypoint " << w.id << " (" << w.point.x() << ", " << w.point.y()
                  << ") at t = " << now - t0 << " s" << std::endl;
      }
      finished = r.finished;
    }
    if (o.duration > 0.0 && now - t0 >= o.duration) break;
  }
  queue.reachedFront(passed);
  stopAll(node, {&io}, settings.driver);
  std::cout << "swarmplan-rover: " << o.rover << ": " << reached << " waypoints reached, "
            << queue.remaining().size() << " left; stopped" << std::endl;
  if (!ticker.failed().empty()) return 1;
  return finished ? 0 : (RosNode::stopRequested() ? 0 : 1);
}

}  // namespace swarmplan::ros1
