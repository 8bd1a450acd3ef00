// GripperModel on its own: a grab takes the nearest cube in reach once the fingers have closed
// and the wrist lifted; a grab on nothing ends Empty and counts a failed grab; a release puts
// the cube on the ground and counts a drop-off when it lands in the zone.

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "WorldTestSupport.hpp"
#include "world/CubeStore.hpp"
#include "world/GripperModel.hpp"
#include "world/StaticObstacles.hpp"

namespace swarmplan {
namespace {

using testing::squareField;

struct GripperScene {
  Field field;
  GripperParams params;
  double graspRadius = 0.08, cubeSize = 0.05, tick = 0.1;
  detail::StaticObstacles statics;
  detail::CubeStore cubes;
  detail::GripperModel gripper;
  RoverTruth rover;
  double t = 0.0;

  GripperScene(const std::vector<Vec2>& cubePositions, const Pose2& pose)
      : field(squareField(10.0)) {
    params.successProbability = 1.0;
    const Box2 box = testing::worldBox(field);
    const detail::UniformGrid grid(box, 1.0);
    statics = detail::StaticObstacles(field, grid);
    cubes = detail::CubeStore(field, grid, cubePositions);
    gripper = detail::GripperModel(params, graspRadius, cubeSize, 1, 1);
    rover.pose = pose;
  }
  /// Ticks until `seconds` have passed, sending `command` on the first tick.
  void run(std::optional<GripperCommand> command, double seconds) {
    const Vec2 g =
        rover.pose.position + 0.2 * Vec2(std::cos(rover.pose.yaw), std::sin(rover.pose.yaw));
    for (double end = t + seconds; t < end - 1e-9; t += tick) {
      gripper.step(0, command, t, t + tick, rover, g, cubes, statics);
      command.reset();
    }
  }
};

TEST(GripperModel, AGrabTakesTheNearestCubeInReachAfterCloseAndLift) {
  // The gripper point at (2.2, 0): cube 1 is nearer than cube 0, cube 2 out of reach.
  GripperScene s({Vec2(2.25, 0.0), Vec2(2.21, 0.0), Vec2(2.4, 0.0)}, Pose2{Vec2(2.0, 0.0), 0.0});
  s.run(GripperCommand::Close, s.params.closeTime - 0.1);
  EXPECT_EQ(s.gripper.state(0), GripperState::Closing);
  EXPECT_EQ(s.cubes.carried(), 0);
  s.run(std::nullopt, 0.1 + s.params.liftTime);
  EXPECT_EQ(s.gripper.state(0), GripperState::Holding);
  EXPECT_EQ(s.rover.carriedCube, 1);
  EXPECT_EQ(s.rover.pickups, 1);
  EXPECT_EQ(s.cubes.cubes()[1].state, CubeState::Carried);
  EXPECT_EQ(s.cubes.carried(), 1);
}

TEST(GripperModel, AGrabOnNothingEndsEmptyAndCountsAFailedGrab) {
  GripperScene s({Vec2(3.0, 0.0)}, Pose2{Vec2(2.0, 0.0), 0.0});
  s.run(GripperCommand::Close, s.params.closeTime + s.params.liftTime);
  EXPECT_EQ(s.gripper.state(0), GripperState::Empty);
  EXPECT_EQ(s.rover.failedGrabs, 1);
  EXPECT_EQ(s.rover.carriedCube, -1);
  // Open from Empty goes back to Open.
  s.run(GripperCommand::Open, s.params.openTime);
  EXPECT_EQ(s.gripper.state(0), GripperState::Open);
}

TEST(GripperModel, AReleaseInsideTheZoneCountsADropOff) {
  // The zone is the 1 m square at the origin: the gripper point (0.2, 0) is inside it.
  GripperScene s({Vec2(0.21, 0.0)}, Pose2{Vec2(0.0, 0.0), 0.0});
  EXPECT_EQ(s.cubes.collected(), 1);
  s.run(GripperCommand::Close, s.params.closeTime + s.params.liftTime);
  ASSERT_EQ(s.rover.carriedCube, 0);
  EXPECT_EQ(s.cubes.collected(), 0);  // a carried cube does not score
  s.run(GripperCommand::Open, s.params.openTime);
  EXPECT_EQ(s.gripper.state(0), GripperState::Open);
  EXPECT_EQ(s.rover.carriedCube, -1);
  EXPECT_EQ(s.rover.dropoffs, 1);
  EXPECT_EQ(s.cubes.collected(), 1);
  EXPECT_EQ(s.cubes.cubes()[0].position, Vec2(0.2, 0.0));
}

}  // namespace
}  // namespace swarmplan
