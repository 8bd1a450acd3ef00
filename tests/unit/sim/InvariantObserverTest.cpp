// InvariantObserver: silent over real rounds (rocks, carried cubes, failures), and each
// invariant fails on a state broken on purpose, naming the tick, the rover or cube and what.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "WorldTestSupport.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/InvariantObserver.hpp"
#include "swarmplan/sim/Simulation.hpp"
#include "swarmplan/sim/World.hpp"

namespace swarmplan {
namespace {

using testing::ScriptedController;
using testing::squareField;

TEST(InvariantObserver, ARealRoundWithRocksAndFailuresBreaksNone) {
  Scenario s = loadScenario("swarmathon-prelim-rocks");
  s.seed = 4;
  s.rovers = 6;
  s.minutes = 3.0;
  s.distribution = "clustered";
  s.failures = {RoverFailure{1, 30.0}, RoverFailure{4, 90.0}};
  InvariantObserver checker;
  RunOptions options;
  options.recordTrace = false;
  options.observers.push_back(&checker);
  const RunResult run = runSimulation(s, builtinStrategies(), options);
  ASSERT_GT(run.roverStats[0].pickups + run.roverStats[2].pickups + run.roverStats[3].pickups, 0)
      << "the round should carry cubes, so that the carried invariants are exercised";
  EXPECT_EQ(checker.violationCount(), 0);
  for (const InvariantViolation& v : checker.violations()) ADD_FAILURE() << describeViolation(v);
  const long ticks = std::lround(s.minutes * 60.0 / s.world.tick);
  EXPECT_EQ(checker.ticksChecked(), ticks + 1);  // and once before the first tick
  EXPECT_EQ(checker.roverTicksChecked(), (ticks + 1) * s.rovers);
}

/// A world one tick into a round: rover 0 holds cube 0, rover 1 stands by, cube 1 on the
/// ground, cube 2 in the zone; a 1 m rock at (3, 3).
class BrokenState : public ::testing::Test {
 protected:
  BrokenState()
      : field_(squareField(12.0, {squareRing(Vec2(3.0, 3.0), 1.0)})),
        params_(testing::idealParams()),
        world_(field_, params_, {{Vec2(-2.0, 0.0), 0.0}, {Vec2(-2.0, 2.0), 0.0}},
               {Vec2(-2.0 + params_.body.gripperReach, 0.0), Vec2(4.0, -4.0), Vec2(0.1, 0.1)}, 1) {
    std::vector<std::unique_ptr<Controller>> cs;
    cs.push_back(std::make_unique<ScriptedController>(
        [](SimTime, RoverIO& io) { io.grip(GripperCommand::Close); }));
    cs.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO&) {}));
    world_.setControllers(std::move(cs));
    world_.runUntil(SimTime{3.0});  // closed and lifted
    rovers_ = world_.rovers();
    cubes_ = world_.cubes();
    checker_.afterTick(world_);
  }

  /// Checks the world's state after `breakIt` has changed a copy of it: the violations found.
  std::vector<InvariantViolation> broken(
      const std::function<void(std::vector<RoverTruth>&, std::vector<CubeTruth>&, TickTruth&)>&
          breakIt) {
    TickTruth truth = TickTruth::of(world_);
    breakIt(rovers_, cubes_, truth);
    truth.rovers = &rovers_;
    truth.cubes = &cubes_;
    checker_.check(world_.field(), world_.params(), truth);
    for (const InvariantViolation& v : checker_.violations()) {
      EXPECT_EQ(v.tick, world_.tickCount());
      EXPECT_FALSE(v.what.empty());
    }
    return checker_.violations();
  }

  Field field_;
  WorldParams params_;
  World world_;
  std::vector<RoverTruth> rovers_;
  std::vector<CubeTruth> cubes_;
  InvariantObserver checker_;
};

TEST_F(BrokenState, TheUnbrokenStateHasNoViolation) {
  ASSERT_EQ(world_.rovers()[0].carriedCube, 0);
  ASSERT_EQ(world_.collected(), 1);
  EXPECT_EQ(checker_.violationCount(), 0);
  EXPECT_TRUE(broken([](auto&, auto&, auto&) {}).empty());
  EXPECT_EQ(checker_.ticksChecked(), 2);
  EXPECT_EQ(checker_.roverTicksChecked(), 4);
}

TEST_F(BrokenState, ARoverInARock) {
  const auto v =
      broken([](auto& rovers, auto&, auto&) { rovers[1].pose.position = Vec2(2.35, 3.0); });
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].rover, 1);
  EXPECT_NE(v[0].what.find("wall or rock"), std::string::npos) << v[0].what;
}

TEST_F(BrokenState, ARoverReachingIntoAWallBeyondTheToleranceOnly) {
  const double r = params_.body.contactRadius;
  // 6 m is the wall: within the tolerance is a touch, beyond it a violation.
  EXPECT_TRUE(broken([r](auto& rovers, auto&, auto&) {
                rovers[1].pose.position = Vec2(6.0 - r + 0.5e-6, 0.0);
              }).empty());
  const auto v = broken(
      [r](auto& rovers, auto&, auto&) { rovers[1].pose.position = Vec2(6.0 - r + 2e-6, 0.0); });
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].rover, 1);
}

TEST_F(BrokenState, ARoverOutsideTheFieldOrNotFinite) {
  auto v = broken([](auto& rovers, auto&, auto&) { rovers[1].pose.position = Vec2(8.0, 0.0); });
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].what.find("outside"), std::string::npos) << v[0].what;
  v = broken([](auto& rovers, auto&, auto&) {
    rovers[1].pose.position = Vec2(-2.0, 2.0);
    rovers[1].pose.yaw = std::numeric_limits<double>::quiet_NaN();
  });
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1].rover, 1);
  EXPECT_NE(v[1].what.find("not finite"), std::string::npos) << v[1].what;
}

TEST_F(BrokenState, ACubeLostOrInARock) {
  auto v = broken([](auto&, auto& cubes, auto&) { cubes.pop_back(); });
  // 2 cubes of 3, and the World still counts the lost one as collected.
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NE(v[0].what.find("3 at the start"), std::string::npos) << v[0].what;
  EXPECT_NE(v[1].what.find("the World counts 1"), std::string::npos) << v[1].what;
  const long before = checker_.violationCount();
  v = broken([](auto&, auto& cubes, auto&) {
    cubes.push_back(CubeTruth{Vec2(0.1, 0.1), CubeState::Collected, -1});
    cubes[1].position = Vec2(3.2, 2.9);
  });
  ASSERT_EQ(checker_.violationCount(), before + 1);
  EXPECT_EQ(v.back().cube, 1);
  EXPECT_NE(v.back().what.find("in a rock"), std::string::npos) << v.back().what;
}

TEST_F(BrokenState, ACubeInTwoStatesOrMiscounted) {
  auto v = broken([](auto&, auto& cubes, auto&) { cubes[1].position = Vec2(0.2, 0.0); });
  ASSERT_EQ(v.size(), 1u);  // on the field, inside the zone
  EXPECT_EQ(v[0].cube, 1);
  EXPECT_NE(v[0].what.find("inside the zone"), std::string::npos) << v[0].what;
  v = broken([](auto&, auto& cubes, auto& truth) {
    cubes[1].position = Vec2(4.0, -4.0);
    truth.collected = 2;
  });
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NE(v[1].what.find("1 cubes collected, the World counts 2"), std::string::npos)
      << v[1].what;
}

TEST_F(BrokenState, ACarriedCubeAwayFromItsGripperOrItsCarrier) {
  auto v = broken([](auto&, auto& cubes, auto&) { cubes[0].position.x() += 0.01; });
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].rover, 0);
  EXPECT_EQ(v[0].cube, 0);
  EXPECT_NE(v[0].what.find("gripper point"), std::string::npos) << v[0].what;
  v = broken([](auto& rovers, auto& cubes, auto&) {
    cubes[0].position.x() -= 0.01;
    rovers[0].carriedCube = -1;  // the cube says carried by 0, the rover holds nothing
  });
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NE(v[1].what.find("which holds cube -1"), std::string::npos) << v[1].what;
  v = broken([](auto& rovers, auto&, auto&) {
    rovers[0].carriedCube = 0;
    rovers[1].carriedCube = 0;  // two rovers hold one cube
  });
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2].rover, 1);
  EXPECT_NE(v[2].what.find("carried by rover 0"), std::string::npos) << v[2].what;
}

}  // namespace
}  // namespace swarmplan
