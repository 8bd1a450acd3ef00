// Rover failures: from its failure time a rover's controller is no longer stepped, it stays
// where it is (an obstacle others cannot push), keeps what it holds and sends nothing; the
// schedule is checked, and scenarios and the CLI form parse into it.

#include <gtest/gtest.h>

#include <cmath>

#include "TempFolderTest.hpp"
#include "WorldTestSupport.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/Simulation.hpp"
#include "swarmplan/sim/World.hpp"

namespace swarmplan {
namespace {

using testing::idealParams;
using testing::ScriptedController;
using testing::squareField;

TEST(WorldFailure, AStoppedRoverIsNotSteppedStaysAndSendsNothing) {
  // Rover 0 drives east and broadcasts every tick; rover 1 listens. Rover 0 fails at 2 s.
  World world(squareField(20.0), idealParams(), {Pose2{{-5.0, 3.0}, 0.0}, Pose2{{-5.0, -3.0}, 0.0}},
              {}, 1);
  int steps0 = 0;
  int heard = 0;
  double lastHeardSent = -1.0;
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.push_back(std::make_unique<ScriptedController>([&](SimTime, RoverIO& io) {
    ++steps0;
    io.drive(VelocityCommand{0.3, 0.0});
    io.broadcast(PoseMessage{});
  }));
  controllers.push_back(std::make_unique<ScriptedController>([&](SimTime, RoverIO& io) {
    for (const Envelope& e : io.inbox()) {
      ++heard;
      lastHeardSent = e.sent.seconds;
    }
  }));
  world.setControllers(std::move(controllers));
  world.setFailures({RoverFailure{0, 2.0}});
  world.runUntil(SimTime{2.0});
  const Vec2 at = world.rovers()[0].pose.position;
  EXPECT_TRUE(world.rovers()[0].stopped);  // stepped at 0 .. 1.9 s, stopped from 2 s
  EXPECT_EQ(steps0, 20);
  world.runUntil(SimTime{10.0});
  EXPECT_TRUE(world.rovers()[0].stopped);
  EXPECT_EQ(steps0, 20);  // never stepped again
  EXPECT_NEAR((world.rovers()[0].pose.position - at).norm(), 0.0, 1e-12);
  EXPECT_EQ(world.rovers()[0].linearVelocity, 0.0);
  EXPECT_EQ(heard, 20);  // ticks 0 .. 1.9 s
  EXPECT_NEAR(lastHeardSent, 1.9, 1e-9);
}

TEST(WorldFailure, AStoppedRoverCannotBePushedAndKeepsItsCube) {
  // Rover 0 holds a cube and fails at once; rover 1 drives into it from the west.
  WorldParams p = idealParams();
  World world(squareField(20.0), p, {Pose2{{0.0, 5.0}, 0.0}, Pose2{{-3.0, 5.0}, 0.0}},
              {Vec2(0.2, 5.0)}, 1);
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.push_back(std::make_unique<ScriptedController>([](SimTime now, RoverIO& io) {
    if (now.seconds < 1e-9) io.grip(GripperCommand::Close);
  }));
  controllers.push_back(std::make_unique<ScriptedController>([](SimTime now, RoverIO& io) {
    if (now.seconds >= 3.0) io.drive(VelocityCommand{0.4, 0.0});
  }));
  world.setControllers(std::move(controllers));
  world.setFailures({RoverFailure{0, 2.5}});
  world.runUntil(SimTime{2.5});
  ASSERT_EQ(world.carried(), 1);  // grabbed at 1.5 s, lifted by 2 s
  const Vec2 at = world.rovers()[0].pose.position;
  world.runUntil(SimTime{20.0});
  EXPECT_TRUE(world.rovers()[0].stopped);
  EXPECT_NEAR((world.rovers()[0].pose.position - at).norm(), 0.0, 1e-12);
  EXPECT_EQ(world.carried(), 1);
  EXPECT_GT(world.contacts().rover, 0);
  // The other rover is held off: never closer than two contact radii.
  const double gap = (world.rovers()[1].pose.position - at).norm();
  EXPECT_GE(gap, 2.0 * p.body.contactRadius - 1e-6);
  EXPECT_LT(world.rovers()[1].pose.position.x(), at.x());
}

TEST(WorldFailure, ScheduleIsChecked) {
  World world(squareField(20.0), idealParams(), {Pose2{{-5.0, 3.0}, 0.0}}, {}, 1);
  EXPECT_THROW(world.setFailures({RoverFailure{1, 5.0}}), InputError);
  EXPECT_THROW(world.setFailures({RoverFailure{-1, 5.0}}), InputError);
  EXPECT_THROW(world.setFailures({RoverFailure{0, -1.0}}), InputError);
  EXPECT_THROW(world.setFailures({RoverFailure{0, std::nan("")}}), InputError);
  EXPECT_NO_THROW(world.setFailures({RoverFailure{0, 0.0}}));
}

TEST(WorldFailure, RunShowsStoppedRoversInTraceAndStats) {
  Scenario s;
  s.minutes = 0.5;
  s.failures = {RoverFailure{2, 10.0}};
  const RunResult r = runSimulation(s, builtinStrategies());
  ASSERT_EQ(r.roverStats.size(), 3u);
  EXPECT_EQ(r.roverStats[2].finalState, "stopped");
  EXPECT_NE(r.roverStats[0].finalState, "stopped");
  EXPECT_NE(r.trace.find(",2,"), std::string::npos);
  EXPECT_NE(r.trace.find(",stopped,"), std::string::npos);
  // The first "stopped" row is the one at t = 10 s.
  const std::size_t first = r.trace.find(",stopped,");
  const std::size_t lineStart = r.trace.rfind('\n', first) + 1;
  EXPECT_DOUBLE_EQ(std::stod(r.trace.substr(lineStart)), 10.0);
}

TEST(RoverFailureText, ParsesRoverAtSeconds) {
  const RoverFailure f = parseRoverFailure("1@600");
  EXPECT_EQ(f.rover, 1);
  EXPECT_DOUBLE_EQ(f.at, 600.0);
  EXPECT_DOUBLE_EQ(parseRoverFailure("0@12.5").at, 12.5);
  for (const char* bad : {"", "1", "@5", "1@", "x@5", "1@x", "-1@5", "1@-5", "1@5@6", "1@inf"})
    EXPECT_THROW((void)parseRoverFailure(bad), InputError) << bad;
}

class FailureScenarioFiles : public testing::TempFolderTest {};

TEST_F(FailureScenarioFiles, FailuresKeyParsesAndIsChecked) {
  const Scenario s =
      loadScenario(write("f.yaml", "failures: [{rover: 1, at: 600}, {rover: 0, at: 5}]\n"));
  ASSERT_EQ(s.failures.size(), 2u);
  EXPECT_EQ(s.failures[0].rover, 1);
  EXPECT_DOUBLE_EQ(s.failures[0].at, 600.0);
  EXPECT_EQ(s.failures[1].rover, 0);
  for (const char* bad :
       {"failures: {rover: 1, at: 5}\n", "failures: [{rover: 1}]\n",
        "failures: [{rover: 1, at: 5, when: 3}]\n", "failures: [{rover: 3, at: 5}]\n",
        "failures: [{rover: 1.5, at: 5}]\n", "failures: [{rover: 1, at: -2}]\n",
        "failures: [{rover: 1, at: soon}]\n", "failures: [5]\n"}) {
    const std::string path = write("bad.yaml", bad);
    try {
      (void)loadScenario(path);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("failures"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace swarmplan
