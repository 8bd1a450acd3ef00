#include <gtest/gtest.h>

#include <cmath>

#include "swarm/FakeRoverIO.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"
#include "swarmplan/swarm/WaypointDriver.hpp"

using namespace swarmplan;

namespace {
// Integrates unicycle kinematics under the driver until it reports the target reached.
struct DriveTrace {
  bool reached = false;
  double finalDistance = 0.0;
  int violations = 0;  ///< ticks that drove forward against the heading rules
  int ticks = 0;
};

DriveTrace driveTo(const DriveParams& p, Pose2 pose, const Vec2& target, int maxTicks) {
  WaypointDriver driver(p);
  DriveTrace tr;
  bool wasDriving = false;
  const double dt = 0.1;
  for (; tr.ticks < maxTicks; ++tr.ticks) {
    const WaypointDriveResult r = driver.step(pose, target);
    if (r.reached) {
      tr.reached = true;
      EXPECT_EQ(r.command.linear, 0.0);
      break;
    }
    const double err = std::abs(r.headingError);
    if (r.command.linear > 0.0) {
      // Driving starts only under headingTolerance and never continues past reTurnThreshold.
      if (!wasDriving && err >= p.headingTolerance) ++tr.violations;
      if (err > p.reTurnThreshold) ++tr.violations;
      if (r.command.linear > p.cruiseSpeed + 1e-12) ++tr.violations;
    }
    if (std::abs(r.command.angular) > p.maxTurnRate + 1e-12) ++tr.violations;
    wasDriving = r.command.linear > 0.0;
    const double mid = pose.yaw + 0.5 * r.command.angular * dt;
    pose.position += r.command.linear * dt * Vec2(std::cos(mid), std::sin(mid));
    pose.yaw = wrapAngle(pose.yaw + r.command.angular * dt);
  }
  tr.finalDistance = (target - pose.position).norm();
  return tr;
}
}  // namespace

TEST(WaypointDriver, TurnsInPlaceFirstThenDrivesAndReachesWithinTolerance) {
  DriveParams p;
  Rng rng(7, RngCategory::Strategy, 0);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose2 start{{rng.uniform(-3, 3), rng.uniform(-3, 3)}, rng.uniform(-kPi, kPi)};
    const Vec2 target(rng.uniform(-3, 3), rng.uniform(-3, 3));
    const DriveTrace tr = driveTo(p, start, target, 2000);
    ASSERT_TRUE(tr.reached) << "trial " << trial;
    EXPECT_LE(tr.finalDistance, p.waypointTolerance + 1e-9);
    EXPECT_EQ(tr.violations, 0) << "trial " << trial;
  }
}

TEST(WaypointDriver, ReTurnsWhenTheTargetFallsBehind) {
  DriveParams p;
  WaypointDriver d(p);
  Pose2 pose{{0, 0}, 0.0};
  auto r = d.step(pose, {2.0, 0.0});
  EXPECT_GT(r.command.linear, 0.0);  // aligned from the start: drive
  EXPECT_FALSE(d.turning());
  r = d.step(pose, {-2.0, 0.1});  // now the target is behind: stop and turn
  EXPECT_EQ(r.command.linear, 0.0);
  EXPECT_GT(std::abs(r.command.angular), 0.0);
  EXPECT_TRUE(d.turning());
  // A moderate error (under reTurnThreshold) while driving is steered out, not stopped for.
  WaypointDriver d2(p);
  d2.step(pose, {2.0, 0.0});
  r = d2.step(pose, {2.0, 1.0});
  EXPECT_GT(r.command.linear, 0.0);
  EXPECT_GT(r.command.angular, 0.0);  // target to the left: turn counter-clockwise
}

// Through the whole controller: each scripted search waypoint is reached (in ground truth,
// with ideal sensors) within the tolerance before the next one is asked for.
TEST(WaypointDriver, ControllerReachesSearchWaypointsWithinTolerance) {
  test::FakeWorldOptions o;
  const Pose2 start{{1.3, 0.0}, 0.0};
  test::FakeRoverIO io(o, start);
  const std::vector<Vec2> wps{{3.0, 0.5}, {3.0, 3.0}, {1.5, 2.0}, {-2.0, 2.5}, {-2.5, -2.0}};
  auto strategy = std::make_unique<test::ScriptedStrategy>(wps);
  auto* s = strategy.get();
  BehaviourParams bp;
  BehaviourController c(std::move(strategy), bp, start);
  std::vector<Vec2> truthAtAsk;
  std::size_t seen = 0;
  test::run(c, io, 200.0, [&](double) {
    if (s->asked.size() > seen) {
      seen = s->asked.size();
      truthAtAsk.push_back(io.truth.position);
    }
    EXPECT_NE(c.state(), BehaviourState::Avoid);
    return seen <= wps.size();
  });
  ASSERT_GT(truthAtAsk.size(), wps.size());
  for (std::size_t i = 0; i < wps.size(); ++i)
    EXPECT_LE((truthAtAsk[i + 1] - wps[i]).norm(), bp.drive.waypointTolerance + 0.02) << i;
}
