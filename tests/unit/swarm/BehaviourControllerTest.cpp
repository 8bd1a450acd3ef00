#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "swarm/FakeRoverIO.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

using namespace swarmplan;

namespace {
struct Rig {
  explicit Rig(const test::FakeWorldOptions& o, const Pose2& start, std::vector<Vec2> wps,
               const BehaviourParams& bp = {})
      : io(o, start) {
    auto s = std::make_unique<test::ScriptedStrategy>(std::move(wps));
    strategy = s.get();
    controller = std::make_unique<BehaviourController>(std::move(s), bp, start);
  }
  // Runs, recording each change of state (and when it happened).
  void run(double seconds, const std::function<bool(double)>& stop = {}) {
    test::run(*controller, io, seconds, [&](double t) {
      const std::string name(controller->stateName());
      if (states.empty() || states.back() != name) {
        states.push_back(name);
        times.push_back(t);
      }
      return !stop || !stop(t);
    });
  }
  test::FakeRoverIO io;
  test::ScriptedStrategy* strategy = nullptr;
  std::unique_ptr<BehaviourController> controller;
  std::vector<std::string> states;
  std::vector<double> times;
};

bool containsInOrder(const std::vector<std::string>& seq, const std::vector<std::string>& want) {
  std::size_t k = 0;
  for (const auto& s : seq)
    if (k < want.size() && s == want[k]) ++k;
  return k == want.size();
}
int count(const std::vector<GripperCommand>& v, GripperCommand c) {
  return static_cast<int>(std::count(v.begin(), v.end(), c));
}
}  // namespace

TEST(BehaviourController, StateNames) {
  EXPECT_EQ(toString(BehaviourState::Search), "search");
  EXPECT_EQ(toString(BehaviourState::Dropoff), "dropoff");
  EXPECT_EQ(toString(BehaviourState::Avoid), "avoid");
}

// A cube in view of a rover that starts east of home facing east: it is picked up, carried
// home, released inside the zone, and the rover goes to the resume target and searches on.
TEST(BehaviourController, FullForagingCycleDeliversACubeIntoTheZone) {
  test::FakeWorldOptions o;
  Rig rig(o, Pose2{{1.3, 0.0}, 0.0}, {{4.0, 0.0}, {4.0, 2.0}});
  rig.io.cubes = {{1.95, 0.08}};
  rig.strategy->resume = Vec2(2.5, 1.0);
  rig.run(120.0, [&](double) {
    return rig.strategy->dropoffs > 0 && rig.controller->state() == BehaviourState::Search;
  });
  EXPECT_TRUE(containsInOrder(
      rig.states, {"search", "approach", "pickup", "return", "dropoff", "resume", "search"}))
      << ::testing::PrintToString(rig.states);
  EXPECT_TRUE(rig.io.inZone(rig.io.cubes[0])) << rig.io.cubes[0].transpose();
  EXPECT_EQ(rig.io.carried, -1);
  EXPECT_EQ(rig.io.gripper(), GripperState::Open);
  EXPECT_EQ(rig.strategy->pickups.size(), 1u);
  EXPECT_LT((rig.strategy->pickups[0] - Vec2(1.95, 0.08)).norm(), 0.1);
  EXPECT_FALSE(rig.strategy->cubesSeen.empty());
  EXPECT_EQ(rig.strategy->dropoffs, 1);
  EXPECT_EQ(rig.strategy->resumeAsked, 1);
  // The resume target was reached before searching again.
  EXPECT_LT((rig.io.truth.position - Vec2(2.5, 1.0)).norm(), 0.2);
  // Poses were broadcast about once a second, and a pickup was announced.
  int poses = 0, pickups = 0;
  for (const Message& m : rig.io.sent) {
    poses += std::holds_alternative<PoseMessage>(m);
    pickups += std::holds_alternative<PickupMessage>(m);
  }
  EXPECT_EQ(pickups, 1);
  EXPECT_NEAR(poses, rig.times.back() + 1, 2);
}

// The drop-off ends as the competition rovers' does: the gripper opens, then the rover backs
// straight out at back_out_speed for back_out_time (the spec: 0.3 m/s for about 5 s) before it
// resumes; the cube stays in the zone.
TEST(BehaviourController, DropoffBacksOutAtTheSpecSpeedForTheSpecTime) {
  test::FakeWorldOptions o;
  const BehaviourParams bp;
  ASSERT_DOUBLE_EQ(bp.dropoff.backOutSpeed, 0.3);  // the spec's values are the defaults
  ASSERT_DOUBLE_EQ(bp.dropoff.backOutTime, 5.0);
  Rig rig(o, Pose2{{1.3, 0.0}, 0.0}, {{4.0, 0.0}, {4.0, 2.0}}, bp);
  rig.io.cubes = {{1.95, 0.08}};
  // Run until the drop-off is over (released and backed out).
  rig.run(120.0, [&](double) {
    return rig.strategy->dropoffs > 0 && rig.controller->state() != BehaviourState::Dropoff;
  });
  ASSERT_EQ(rig.strategy->dropoffs, 1);
  ASSERT_FALSE(rig.io.grips.empty());
  EXPECT_EQ(rig.io.grips.back(), GripperCommand::Open);
  // The longest run of straight reversing commands, one per 0.1 s tick.
  int run = 0, longest = 0;
  for (const VelocityCommand& c : rig.io.commands) {
    const bool reversing = std::abs(c.linear + bp.dropoff.backOutSpeed) < 1e-9 && c.angular == 0.0;
    run = reversing ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  EXPECT_NEAR(longest * 0.1, bp.dropoff.backOutTime, 0.1 + 1e-9);
  EXPECT_TRUE(rig.io.inZone(rig.io.cubes[0])) << rig.io.cubes[0].transpose();
}

// The zone is really 0.4 m off the origin: the zone tags correct the home estimate and the
// cube still ends inside the true zone.
TEST(BehaviourController, ZoneTagsCorrectAWrongHomeEstimate) {
  test::FakeWorldOptions o;
  o.zoneCentre = Vec2(0.3, 0.25);
  Rig rig(o, Pose2{{1.6, 0.25}, 0.0}, {{4.0, 0.25}});
  rig.io.cubes = {{2.25, 0.25}};
  rig.run(120.0, [&](double) { return rig.strategy->dropoffs > 0; });
  ASSERT_EQ(rig.strategy->dropoffs, 1);
  rig.run(8.0);  // let the back-out finish (time restarts; only the world matters here)
  EXPECT_TRUE(rig.io.inZone(rig.io.cubes[0])) << rig.io.cubes[0].transpose();
  // Seen head-on from the east, the east edge fixes x; y is only bounded by the tags seen.
  EXPECT_LT(std::abs(rig.controller->homeEstimate().x() - o.zoneCentre.x()), 0.05)
      << rig.controller->homeEstimate().transpose();
}

// Cubes already inside the zone are never approached (zone avoidance off, so that the rover
// drives right over them).
TEST(BehaviourController, CubesInsideTheZoneAreIgnored) {
  test::FakeWorldOptions o;
  BehaviourParams bp;
  bp.avoidance.avoidZone = false;
  Rig rig(o, Pose2{{1.0, 0.0}, kPi}, {{-3.0, 0.0}}, bp);
  rig.io.cubes = {{0.3, 0.0}, {0.0, 0.2}, {-0.3, -0.3}};
  rig.run(20.0);
  EXPECT_EQ(std::count(rig.states.begin(), rig.states.end(), "approach"), 0)
      << ::testing::PrintToString(rig.states);
  EXPECT_TRUE(rig.strategy->cubesSeen.empty());
  EXPECT_LT(rig.io.truth.position.x(), -2.5);  // it drove across, searching
}

// With zone avoidance (the default), a searching rover whose waypoint lies beyond the zone
// turns away at the zone's edge instead of driving over the cubes delivered there; with it off,
// the same rover drives straight across.
TEST(BehaviourController, SearchingRoversKeepOutOfTheZone) {
  auto entersZone = [](bool avoidZone) {
    test::FakeWorldOptions o;
    BehaviourParams bp;
    bp.avoidance.avoidZone = avoidZone;
    Rig rig(o, Pose2{{1.5, 0.1}, kPi}, {{-3.0, 0.1}}, bp);
    bool entered = false;
    rig.run(30.0, [&](double) {
      entered = entered || (std::abs(rig.io.truth.position.x()) < 0.5 &&
                            std::abs(rig.io.truth.position.y()) < 0.5);
      return false;
    });
    return std::pair{entered, rig.states};
  };
  const auto [enteredWith, statesWith] = entersZone(true);
  EXPECT_FALSE(enteredWith) << ::testing::PrintToString(statesWith);
  EXPECT_NE(std::find(statesWith.begin(), statesWith.end(), "avoid"), statesWith.end());
  const auto [enteredWithout, statesWithout] = entersZone(false);
  EXPECT_TRUE(enteredWithout) << ::testing::PrintToString(statesWithout);
}

// Every grab fails: the grab is retried maxRetries times, then abandoned and the rover backs
// off and searches again.
TEST(BehaviourController, FailedGrabIsRetriedThenAbandoned) {
  test::FakeWorldOptions o;
  o.closeTime = 0.6;  // fast fingers so that the retries, not the clock, run out first
  o.liftTime = 0.2;
  BehaviourParams bp;
  bp.pickup.maxRetries = 2;
  Rig rig(o, Pose2{{1.3, 0.0}, 0.0}, {{4.0, 0.0}}, bp);
  rig.io.cubes = {{1.95, 0.0}};
  rig.io.grabOutcomes = {false, false, false, false, false, false};
  double pickupStart = -1.0, pickupEnd = -1.0;
  rig.run(60.0, [&](double t) {
    const bool inPickup = rig.controller->state() == BehaviourState::Pickup;
    if (inPickup && pickupStart < 0.0) pickupStart = t;
    if (!inPickup && pickupStart >= 0.0 && pickupEnd < 0.0) pickupEnd = t;
    return pickupEnd >= 0.0;
  });
  ASSERT_GE(pickupStart, 0.0);
  ASSERT_GE(pickupEnd, 0.0);
  EXPECT_EQ(count(rig.io.grips, GripperCommand::Close), 1 + bp.pickup.maxRetries);
  EXPECT_EQ(rig.controller->state(), BehaviourState::Search);
  EXPECT_TRUE(rig.strategy->pickups.empty());
  EXPECT_LE(pickupEnd - pickupStart, bp.pickup.giveUpTime + bp.pickup.backOffTime + 0.2);
  EXPECT_EQ(rig.io.gripper(), GripperState::Open);
}

TEST(BehaviourController, SlowGrabsAreAbandonedAtGiveUpTime) {
  test::FakeWorldOptions o;  // 2 s per grab: only one retry fits in 4.8 s
  BehaviourParams bp;
  bp.pickup.maxRetries = 10;
  Rig rig(o, Pose2{{1.3, 0.0}, 0.0}, {{4.0, 0.0}}, bp);
  rig.io.cubes = {{1.95, 0.0}};
  rig.io.grabOutcomes = std::deque<bool>(20, false);
  double pickupStart = -1.0, backingOff = -1.0;
  rig.run(60.0, [&](double t) {
    const bool inPickup = rig.controller->state() == BehaviourState::Pickup;
    if (inPickup && pickupStart < 0.0) pickupStart = t;
    if (inPickup && backingOff < 0.0 && rig.io.command.linear < 0.0) backingOff = t;
    return pickupStart >= 0.0 && !inPickup;
  });
  ASSERT_GE(backingOff, 0.0);
  EXPECT_NEAR(backingOff - pickupStart, bp.pickup.giveUpTime, 0.25);
  const int closes = count(rig.io.grips, GripperCommand::Close);
  EXPECT_GE(closes, 2);
  EXPECT_LE(closes, 3);
  EXPECT_TRUE(rig.strategy->pickups.empty());
}

// A rock ahead and to the left: the rover turns right in place, reports the obstacle, drives
// clear and searches on without touching it.
TEST(BehaviourController, AvoidanceTurnsAwayFromTheNearerSideAndResumes) {
  test::FakeWorldOptions o;
  Rig rig(o, Pose2{{1.3, 0.0}, 0.0}, {{6.0, 0.0}, {6.0, -3.0}});
  rig.io.obstacles = {{{2.7, 0.6}, 0.3}};  // seen by the left and centre sonars only
  bool turnedRight = false, turnedLeft = false;
  double minClearance = 1e9;
  rig.run(60.0, [&](double) {
    // Turning in place at the avoidance turn rate (the escape leg steers by the driver).
    if (rig.controller->state() == BehaviourState::Avoid && rig.io.command.linear == 0.0 &&
        std::abs(std::abs(rig.io.command.angular) - BehaviourParams{}.avoidance.turnRate) < 1e-12) {
      turnedRight = turnedRight || rig.io.command.angular < 0.0;
      turnedLeft = turnedLeft || rig.io.command.angular > 0.0;
    }
    minClearance = std::min(minClearance, (rig.io.truth.position - Vec2(2.7, 0.6)).norm() - 0.3);
    return false;
  });
  EXPECT_TRUE(containsInOrder(rig.states, {"search", "avoid", "search"}))
      << ::testing::PrintToString(rig.states);
  EXPECT_TRUE(turnedRight);
  EXPECT_FALSE(turnedLeft);
  EXPECT_GT(minClearance, 0.3);
  ASSERT_FALSE(rig.strategy->obstacles.empty());
  EXPECT_LT((rig.strategy->obstacles[0] - Vec2(2.7, 0.6)).norm(), 0.45);
  int obstacleMessages = 0;
  for (const Message& m : rig.io.sent)
    obstacleMessages += std::holds_alternative<ObstacleMessage>(m);
  EXPECT_GE(obstacleMessages, 1);
  // The rover got past the rock: a new waypoint was asked after the escape.
  EXPECT_GE(rig.strategy->asked.size(), 2u);
}

// Rovers all round: in front and at the sides 0.4 m off, behind two more 0.47 m off with a gap
// between them. Whichever way the rover turns, some sonar reads under the 0.5 m trigger, so
// plain avoidance turns in place for ever; after crowd_turn_time the rover escapes toward its
// widest sonar (it has the crowd range, 0.45 m, of room there) and leaves the avoid state.
TEST(BehaviourController, ARoverInACrowdStopsTurningAndEscapes) {
  const auto crowdRun = [](double crowdTurnTime) {
    test::FakeWorldOptions o;
    BehaviourParams bp;
    bp.avoidance.crowdTurnTime = crowdTurnTime;
    const Vec2 start(5.0, 5.0);
    Rig rig(o, Pose2{start, 0.0}, {{10.0, 5.0}, {10.0, 6.0}}, bp);
    for (const double deg : {0.0, 45.0, -45.0, 90.0, -90.0, 135.0, -135.0}) {
      const double a = deg * kPi / 180.0;
      const double r = std::abs(deg) > 100.0 ? 0.67 : 0.6;
      rig.io.obstacles.push_back({start + r * Vec2(std::cos(a), std::sin(a)), 0.2});
    }
    rig.run(30.0);
    return rig.states;
  };
  EXPECT_EQ(crowdRun(1e9), std::vector<std::string>{"avoid"});  // turning for ever
  const std::vector<std::string> escaped = crowdRun(BehaviourParams{}.avoidance.crowdTurnTime);
  ASSERT_GE(escaped.size(), 2u);
  EXPECT_EQ(escaped[0], "avoid");
  EXPECT_EQ(escaped[1], "search");
}

TEST(BehaviourController, SameInputsGiveTheSameCommands) {
  auto once = [] {
    test::FakeWorldOptions o;
    o.gpsSigma = 0.45;
    o.odometryDriftVelocity = {0.01, -0.005};
    Rig rig(o, Pose2{{1.3, 0.0}, 0.0}, {{4.0, 0.0}, {4.0, 3.0}, {0.0, 3.0}});
    rig.io.cubes = {{1.95, 0.05}, {3.5, 2.0}};
    rig.io.obstacles = {{{4.0, 1.5}, 0.3}};
    rig.run(90.0);
    return rig.io.commands;
  };
  const auto a = once();
  const auto b = once();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].linear, b[i].linear) << i;
    ASSERT_EQ(a[i].angular, b[i].angular) << i;
  }
}

// A strategy with nothing left to search leaves the rover standing, asked again now and then.
TEST(BehaviourController, FinishedStrategyStopsTheRover) {
  test::FakeWorldOptions o;
  Rig rig(o, Pose2{{1.3, 0.0}, 0.0}, {});
  rig.run(10.0);
  EXPECT_LT((rig.io.truth.position - Vec2(1.3, 0.0)).norm(), 1e-9);
  EXPECT_GE(rig.strategy->asked.size(), 9u);
  EXPECT_LE(rig.strategy->asked.size(), 11u);
}

// A biased GPS that jumps: it reads 0.6 m west of the truth until the rover starts carrying
// the cube home, then 0.6 m east, so the pose estimate re-anchors by about 1.2 m around the
// time the rover drives in. A drop-off aimed at the home estimate in the field frame lands
// outside the zone; one aimed at the zone tags in view (odometry since capture compensated,
// re-anchors undone on the target) releases the cube inside. Also, an edge seen from beside a
// corner must not put the home estimate on the wrong side of that edge.
TEST(BehaviourController, DropoffSurvivesABiasedJumpingGps) {
  test::FakeWorldOptions o;
  o.gpsOffset = Vec2(-0.6, 0.0);
  BehaviourParams bp;
  bp.localisation.gpsAverageCount = 3;
  Rig rig(o, Pose2{{1.3, 0.45}, 0.0}, {{4.0, 0.45}});
  rig.io.cubes = {{1.95, 0.5}};
  bool jumped = false;
  rig.run(120.0, [&](double) {
    if (!jumped && rig.controller->state() == BehaviourState::Return) {
      rig.io.opt.gpsOffset = Vec2(0.6, 0.0);
      jumped = true;
    }
    return rig.strategy->dropoffs > 0;
  });
  ASSERT_TRUE(jumped);
  ASSERT_EQ(rig.strategy->dropoffs, 1);
  rig.run(8.0);
  EXPECT_TRUE(rig.io.inZone(rig.io.cubes[0])) << rig.io.cubes[0].transpose();
}
