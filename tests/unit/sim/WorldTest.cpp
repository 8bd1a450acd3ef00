// World: ground truth invariants (conservation, containment, contacts), kinematics, gripper,
// scoring and determinism, driven by scripted controllers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <variant>

#include "WorldTestSupport.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/sim/TraceRecorder.hpp"
#include "swarmplan/sim/World.hpp"

namespace swarmplan {
namespace {

using testing::idealParams;
using testing::idle;
using testing::scripted;
using testing::ScriptedController;
using testing::squareField;

/// Drives at random speeds and turn rates (beyond the limits on purpose) and toggles the
/// gripper every few seconds; its randomness is its own stream, not the world's.
std::vector<std::unique_ptr<Controller>> wanderers(int n, std::uint64_t seed) {
  std::vector<std::unique_ptr<Controller>> out;
  for (int i = 0; i < n; ++i) {
    auto rng = std::make_shared<Rng>(seed, RngCategory::Strategy, static_cast<std::uint64_t>(i));
    auto cmd = std::make_shared<VelocityCommand>();
    out.push_back(std::make_unique<ScriptedController>([rng, cmd](SimTime now, RoverIO& io) {
      if (rng->bernoulli(0.05)) *cmd = {rng->uniform(-0.2, 0.8), rng->uniform(-4.0, 4.0)};
      io.drive(*cmd);
      const long tick = std::lround(now.seconds * 10.0);
      if (tick % 37 == 5) io.grip(GripperCommand::Close);
      if (tick % 37 == 30 && rng->bernoulli(0.8)) io.grip(GripperCommand::Open);
    }));
  }
  return out;
}

std::vector<Pose2> gridStarts(int n, double spacing, double yaw = 0.0) {
  std::vector<Pose2> starts;
  const int cols = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i)
    starts.push_back({Vec2((i % cols - 0.5 * (cols - 1)) * spacing,
                           (i / cols - 0.5 * (cols - 1)) * spacing + 2.0),
                      yaw + 0.3 * i});
  return starts;
}

/// Uniform cubes in [-half, half]^2, on free ground at least 0.1 m from walls and rocks.
std::vector<Vec2> randomCubes(const Field& field, int n, double half, std::uint64_t seed) {
  Rng rng(seed, RngCategory::Layout, 7);
  std::vector<Vec2> cubes;
  while (static_cast<int>(cubes.size()) < n) {
    const Vec2 p(rng.uniform(-half, half), rng.uniform(-half, half));
    if (field.contains(p) && field.clearance(p) > 0.1) cubes.push_back(p);
  }
  return cubes;
}

std::vector<Ring> someRocks() {
  return {regularPolygon(Vec2(2.5, 2.5), 0.25, 12), regularPolygon(Vec2(-2.5, 1.5), 0.2, 12),
          regularPolygon(Vec2(1.5, -2.5), 0.4, 7)};
}

TEST(World, CubesAreConservedEveryTickAndStayInTheField) {
  const Field field = squareField(8.0, someRocks());
  World world(field, idealParams(), gridStarts(20, 0.6), randomCubes(field, 400, 3.0, 3), 11);
  world.setControllers(wanderers(20, 5));
  const int total = static_cast<int>(world.cubes().size());
  long grabs = 0;
  for (int k = 0; k < 3000; ++k) {
    world.tick();
    int field_ = 0, carried = 0, collected = 0;
    for (std::size_t c = 0; c < world.cubes().size(); ++c) {
      const CubeTruth& cube = world.cubes()[c];
      switch (cube.state) {
        case CubeState::Field:
          ++field_;
          EXPECT_FALSE(field.zone().contains(cube.position));
          break;
        case CubeState::Collected:
          ++collected;
          EXPECT_TRUE(field.zone().contains(cube.position));
          break;
        case CubeState::Carried:
          ++carried;
          ASSERT_GE(cube.carrier, 0);
          EXPECT_EQ(world.rovers()[static_cast<std::size_t>(cube.carrier)].carriedCube,
                    static_cast<int>(c));
          break;
      }
      if (cube.state != CubeState::Carried) {
        ASSERT_TRUE(field.contains(cube.position)) << c;
      }
    }
    ASSERT_EQ(field_ + carried + collected, total);
    ASSERT_EQ(world.inField(), field_);
    ASSERT_EQ(world.carried(), carried);
    ASSERT_EQ(world.collected(), collected);
  }
  for (const RoverTruth& r : world.rovers()) grabs += r.pickups;
  EXPECT_GT(grabs, 10) << "the scenario must exercise grabs and releases";
}

TEST(World, NoRoverEverOverlapsAWallOrRock) {
  const Field field = squareField(6.0, someRocks());
  const double r = WorldParams{}.body.contactRadius;
  World world(field, idealParams(), gridStarts(16, 0.5), {}, 2);
  world.setControllers(wanderers(16, 9));
  for (int k = 0; k < 4000; ++k) {
    world.tick();
    for (const RoverTruth& rover : world.rovers()) {
      ASSERT_TRUE(field.contains(rover.pose.position)) << "tick " << k;
      ASSERT_GE(field.clearance(rover.pose.position), r - 1e-9) << "tick " << k;
    }
  }
  EXPECT_GT(world.contacts().wall, 0);
  EXPECT_GT(world.contacts().rock, 0);
  EXPECT_GT(world.contacts().rover, 0);
}

TEST(World, RoversPushingHeadOnNeverOverlap) {
  const double r = WorldParams{}.body.contactRadius;
  World world(squareField(10.0), idealParams(), {{Vec2(-1.0, 3.0), 0.0}, {Vec2(1.0, 3.0), kPi}}, {},
              1);
  world.setControllers(scripted(2, [](SimTime, RoverIO& io) { io.drive({0.46, 0.0}); }));
  for (int k = 0; k < 100; ++k) {
    world.tick();
    const double d = (world.rovers()[0].pose.position - world.rovers()[1].pose.position).norm();
    ASSERT_GE(d, 2.0 * r - 1e-9) << "tick " << k;
  }
  // They met (about 1.2 m to close at 0.92 m/s) and kept pushing.
  EXPECT_GT(world.contacts().rover, 50);
  // Equal pushes: the pair stays centred where it met.
  EXPECT_NEAR(world.rovers()[0].pose.position.x() + world.rovers()[1].pose.position.x(), 0.0, 1e-9);
}

TEST(World, ACrowdConvergingOnOnePointIsSpreadOut) {
  // 24 rovers on a ring all drive to the centre: overlaps are resolved to within a small
  // residue even in the crush, and never into a wall.
  const double r = WorldParams{}.body.contactRadius;
  std::vector<Pose2> starts;
  for (int i = 0; i < 24; ++i) {
    const double a = 2.0 * kPi * i / 24;
    starts.push_back({Vec2(3.0 * std::cos(a), 3.0 * std::sin(a)), a + kPi});
  }
  const Field field = squareField(8.0);
  World world(field, idealParams(), starts, {}, 4);
  world.setControllers(scripted(24, [](SimTime, RoverIO& io) { io.drive({0.46, 0.0}); }));
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    world.tick();
    const auto& rv = world.rovers();
    for (std::size_t i = 0; i < rv.size(); ++i)
      for (std::size_t j = i + 1; j < rv.size(); ++j)
        worst = std::max(worst, 2.0 * r - (rv[i].pose.position - rv[j].pose.position).norm());
  }
  EXPECT_LT(worst, 0.25 * r) << "largest rover-rover overlap after a tick";
  EXPECT_GT(world.contacts().rover, 100);
}

TEST(World, KinematicsRespectSpeedAndTurnLimits) {
  const WorldParams p = idealParams();
  const double dt = p.tick;
  // Rover 0 asks for far too much of both; rover 1 only turns; rover 2 drives an arc.
  World world(squareField(40.0), p,
              {{Vec2(-5.0, 5.0), 0.0}, {Vec2(5.0, 5.0), 0.0}, {Vec2(0.0, -5.0), 0.0}}, {}, 1);
  std::vector<std::unique_ptr<Controller>> c;
  c.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO& io) {
    io.drive({5.0, 50.0});
  }));
  c.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO& io) {
    io.drive({0.0, -50.0});
  }));
  c.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO& io) {
    io.drive({0.2, 0.5});
  }));
  world.setControllers(std::move(c));
  const Vec2 arcCentre = Vec2(0.0, -5.0) + Vec2(0.0, 0.2 / 0.5);
  for (int k = 0; k < 300; ++k) {
    std::vector<Pose2> before;
    for (const RoverTruth& r : world.rovers()) before.push_back(r.pose);
    world.tick();
    for (std::size_t i = 0; i < 3; ++i) {
      const RoverTruth& r = world.rovers()[i];
      EXPECT_LE((r.pose.position - before[i].position).norm(), p.body.maxSpeed * dt + 1e-12);
      EXPECT_LE(std::abs(wrapAngle(r.pose.yaw - before[i].yaw)), p.body.maxTurnRate * dt + 1e-12);
      // Each wheel within its limit.
      const double half = 0.5 * p.body.wheelbase;
      EXPECT_LE(std::abs(r.linearVelocity - half * r.angularVelocity), p.body.maxSpeed + 1e-12);
      EXPECT_LE(std::abs(r.linearVelocity + half * r.angularVelocity), p.body.maxSpeed + 1e-12);
    }
    // Pure turn: at the turn-rate limit (its wheels, 3.3 * 0.139 m/s, stay under 0.46 m/s).
    EXPECT_NEAR(world.rovers()[1].angularVelocity, -p.body.maxTurnRate, 1e-12);
    EXPECT_NEAR((world.rovers()[1].pose.position - Vec2(5.0, 5.0)).norm(), 0.0, 1e-12);
    // Exact arcs: the rover stays on its circle of radius v / w.
    EXPECT_NEAR((world.rovers()[2].pose.position - arcCentre).norm(), 0.4, 1e-9);
  }
}

TEST(World, GripperTakesCloseAndLiftTimeToHold) {
  WorldParams p = idealParams();
  const Vec2 start(-3.0, 0.0);
  World world(squareField(10.0), p, {{start, 0.0}}, {start + Vec2(p.body.gripperReach, 0.0)}, 1);
  std::vector<std::pair<double, GripperState>> seen;
  world.setControllers(scripted(1, [&](SimTime now, RoverIO& io) {
    seen.emplace_back(now.seconds, io.gripper());
    if (std::abs(now.seconds - 1.0) < 1e-9) io.grip(GripperCommand::Close);
  }));
  world.runUntil(SimTime{5.0});
  const double holdAt = 1.0 + p.gripper.closeTime + p.gripper.liftTime;
  for (const auto& [t, s] : seen) {
    const GripperState expected = t < 1.0 + 0.05      ? GripperState::Open
                                  : t < holdAt - 1e-6 ? GripperState::Closing
                                                      : GripperState::Holding;
    EXPECT_EQ(s, expected) << "t = " << t;
  }
  EXPECT_EQ(world.carried(), 1);
  EXPECT_EQ(world.rovers()[0].pickups, 1);
  EXPECT_EQ(world.cubes()[0].state, CubeState::Carried);
}

TEST(World, GripperFailsAtTheConfiguredRateAndFindsNothingWithoutACube) {
  WorldParams p = idealParams();
  p.gripper.successProbability = 0.7;
  std::vector<Pose2> starts;
  std::vector<Vec2> cubes;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const Vec2 at(-9.0 + (i % 20) * 0.9, -9.0 + (i / 20) * 0.9);
    starts.push_back({at, 0.0});
    if (i % 2 == 0) cubes.push_back(at + Vec2(p.body.gripperReach + 0.03, 0.02));  // in reach
  }
  World world(squareField(22.0), p, starts, cubes, 21);
  world.setControllers(scripted(n, [](SimTime now, RoverIO& io) {
    if (now.seconds == 0.0) io.grip(GripperCommand::Close);
  }));
  world.runUntil(SimTime{3.0});
  int held = 0, withCube = 0;
  for (int i = 0; i < n; ++i) {
    const RoverTruth& r = world.rovers()[static_cast<std::size_t>(i)];
    if (i % 2 == 1) {
      EXPECT_EQ(r.carriedCube, -1);
      EXPECT_EQ(r.failedGrabs, 1);
      continue;
    }
    ++withCube;
    held += r.carriedCube >= 0 ? 1 : 0;
    EXPECT_EQ(r.pickups + r.failedGrabs, 1);
  }
  const double rate = static_cast<double>(held) / withCube;
  const double sigma = std::sqrt(0.7 * 0.3 / withCube);
  EXPECT_NEAR(rate, 0.7, 4.0 * sigma);
  EXPECT_EQ(world.carried(), held);
}

TEST(World, DropOffInsideTheZoneScoresAndOutsideDoesNot) {
  WorldParams p = idealParams();
  const double reach = p.body.gripperReach;
  // Both grab a cube 1.8 m from where they will open; rover 0 heads for the zone's centre,
  // rover 1 drives the same distance parallel to it, 2.5 m north (outside the zone).
  const Vec2 a(-2.0, 0.0), b(-2.0, 2.5);
  World world(squareField(10.0), p, {{a, 0.0}, {b, 0.0}},
              {a + Vec2(reach, 0.0), b + Vec2(reach, 0.0)}, 1);
  world.setControllers(scripted(2, [](SimTime now, RoverIO& io) {
    const double t = now.seconds;
    if (t < 1e-9) io.grip(GripperCommand::Close);
    // Held by t = 2; drive 0.2 m/s for 9 s = 1.8 m; then open.
    io.drive({(t > 2.0 - 1e-9 && t < 11.0 - 1e-9) ? 0.2 : 0.0, 0.0});
    if (std::abs(t - 12.0) < 1e-9) io.grip(GripperCommand::Open);
  }));
  world.runUntil(SimTime{11.5});
  EXPECT_EQ(world.carried(), 2);
  EXPECT_EQ(world.collected(), 0) << "a carried cube never counts, even over the zone";
  EXPECT_TRUE(world.field().zone().contains(world.cubes()[0].position));
  world.runUntil(SimTime{13.0});
  EXPECT_EQ(world.carried(), 0);
  EXPECT_EQ(world.collected(), 1);
  EXPECT_EQ(world.cubes()[0].state, CubeState::Collected);
  EXPECT_EQ(world.cubes()[1].state, CubeState::Field);
  EXPECT_EQ(world.rovers()[0].dropoffs, 1);
  EXPECT_EQ(world.rovers()[1].dropoffs, 0);
  EXPECT_NEAR(world.cubes()[0].position.x(), 0.0, 1e-9);
}

TEST(World, BodiesPushLooseCubesOutOfTheWayUnlessDisabled) {
  for (bool push : {true, false}) {
    WorldParams p = idealParams();
    p.pushCubes = push;
    const Vec2 cube(0.0, 3.0);
    World world(squareField(10.0), p, {{Vec2(-1.0, 3.02), 0.0}}, {cube}, 1);
    world.setControllers(scripted(1, [](SimTime, RoverIO& io) { io.drive({0.3, 0.0}); }));
    bool wasUnder = false;
    for (int k = 0; k < 60; ++k) {
      world.tick();
      const Pose2& pose = world.rovers()[0].pose;
      const Vec2 d = world.cubes()[0].position - pose.position;
      const bool under =
          std::abs(d.x()) < 0.5 * p.body.length && std::abs(d.y()) < 0.5 * p.body.width;
      wasUnder = wasUnder || under;
      if (push) {
        ASSERT_FALSE(under) << "tick " << k;
      }
    }
    if (push) {
      EXPECT_GT((world.cubes()[0].position - cube).norm(), 0.05);
    } else {
      EXPECT_TRUE(wasUnder);
      EXPECT_EQ(world.cubes()[0].position, cube);
    }
  }
}

std::string runTrace(std::uint64_t worldSeed) {
  WorldParams p;  // swarmathon noise: the seed matters through the sensors
  const Field field = squareField(8.0, someRocks());
  World world(field, p, gridStarts(6, 0.7), randomCubes(field, 100, 3.0, 1), worldSeed);
  // Steer by the GPS error so that the trajectories depend on the sensor streams.
  world.setControllers(scripted(6, [](SimTime, RoverIO& io) {
    const auto fix = io.gps();
    const double e = fix ? fix->position.y() - io.odometry().pose.position.y() : 0.0;
    io.drive({0.3, std::clamp(3.0 * e, -2.0, 2.0)});
    if (io.sonar().range[1] < 0.5) io.drive({0.0, 1.0});
  }));
  TraceRecorder trace(0.0);
  world.addObserver(&trace);
  trace.record(world);
  world.runUntil(SimTime{60.0});
  return trace.take();
}

TEST(World, SameInputsGiveAByteIdenticalTraceAndSeedsDiffer) {
  const std::string a = runTrace(1), b = runTrace(1), c = runTrace(2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(a.rfind("t,rover,x,y,yaw,state,carrying,collected\n", 0), 0u);
  // Every tick from 0 to 60 s inclusive, six rovers, plus the header.
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 1 + 6 * 601);
}

TEST(World, RejectsBadInputNamingIt) {
  WorldParams p;
  p.tick = 0.0;
  EXPECT_THROW(World(squareField(5.0), p, {{Vec2(1.5, 0), 0}}, {}, 1), InputError);
  try {
    World(squareField(5.0), WorldParams{}, {{Vec2(2.45, 0), 0}}, {}, 1);
    FAIL() << "a start pose overlapping the wall must be rejected";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("start pose 0"), std::string::npos);
  }
  EXPECT_THROW(World(squareField(5.0), WorldParams{}, {}, {Vec2(9.0, 0.0)}, 1), InputError);
  World w(squareField(5.0), WorldParams{}, {{Vec2(1.5, 0), 0}}, {}, 1);
  EXPECT_THROW(w.setControllers(idle(2)), InputError);
  EXPECT_THROW(w.tick(), InputError);
}

}  // namespace
}  // namespace swarmplan

namespace swarmplan {
namespace {
using namespace swarmplan::testing;

TEST(World, PushedCubesNeverEndUpOnTopOfEachOther) {
  // A rover driving straight along a row of cubes (the row of a pile, aligned with its heading)
  // bulldozes them: each must stay at least a cube's side from every other.
  WorldParams p = idealParams();
  std::vector<Vec2> cubes;
  for (int k = 0; k < 4; ++k) cubes.emplace_back(1.0 + 0.1 * k, 2.0);
  World world(squareField(10.0), p, {{Vec2(0.0, 2.0), 0.0}}, cubes, 1);
  world.setControllers(scripted(1, [](SimTime, RoverIO& io) { io.drive({0.3, 0.0}); }));
  for (int k = 0; k < 80; ++k) {
    world.tick();
    const auto& cs = world.cubes();
    for (std::size_t a = 0; a < cs.size(); ++a)
      for (std::size_t b = a + 1; b < cs.size(); ++b)
        ASSERT_GE((cs[a].position - cs[b].position).norm(), p.cubes.size - 1e-9)
            << "cubes " << a << " and " << b << " at tick " << k;
  }
  int moved = 0;
  for (std::size_t c = 0; c < cubes.size(); ++c)
    moved += (world.cubes()[c].position - cubes[c]).norm() > 0.05 ? 1 : 0;
  EXPECT_EQ(moved, 4);
}

}  // namespace
}  // namespace swarmplan

namespace swarmplan {
namespace {
using namespace swarmplan::testing;

TEST(World, BadParametersAreNamedAsTheParameterTableNamesThem) {
  // Each case breaks one value; the message must start with the name a user would set.
  const std::vector<std::pair<std::string, std::function<void(WorldParams&)>>> cases = {
      {"world.tick", [](WorldParams& p) { p.tick = -1.0; }},
      {"body.length", [](WorldParams& p) { p.body.length = 0.0; }},
      {"body.max_speed", [](WorldParams& p) { p.body.maxSpeed = -1.0; }},
      {"sonar.half_cone", [](WorldParams& p) { p.sonar.halfCone = 2.0; }},
      {"sonar.min_range", [](WorldParams& p) { p.sonar.minRange = 5.0; }},
      {"camera.far_range", [](WorldParams& p) { p.camera.farRange = 0.01; }},
      {"gripper.success_probability", [](WorldParams& p) { p.gripper.successProbability = 2.0; }},
      {"gps.noise_sigma", [](WorldParams& p) { p.gps.noiseSigma = -0.1; }},
      {"cubes.size", [](WorldParams& p) { p.cubes.size = 0.0; }},
      {"sonar.rate", [](WorldParams& p) { p.sonar.rate = 0.0; }},
  };
  for (const auto& [name, breakIt] : cases) {
    WorldParams p = idealParams();
    ParameterTable table;
    p.describe(table);
    ASSERT_TRUE(table.has(name)) << name;
    breakIt(p);
    try {
      World(squareField(5.0), p, {{Vec2(1.5, 0), 0}}, {}, 1);
      ADD_FAILURE() << name << ": no exception";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(name + ":", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace swarmplan

namespace swarmplan {
namespace {
using namespace swarmplan::testing;

TEST(World, RefusesEveryValueTheParameterTableRefuses) {
  // One table of ranges: a value just outside any numeric parameter's range, set in code, is
  // refused by the World as `--param` would refuse it, and the message names the parameter.
  ParameterTable names;
  WorldParams reference;
  reference.describe(names);
  int checked = 0;
  for (const ParameterTable::Entry& entry : names.entries()) {
    for (const bool below : {true, false}) {
      const double bound = below ? entry.min : entry.max;
      if (std::abs(bound) >= 1e300) continue;
      WorldParams p = idealParams();
      ParameterTable table;
      p.describe(table);
      const double outside = below ? bound - std::max(1.0, std::abs(bound)) : bound * 2.0 + 1.0;
      for (const ParameterTable::Entry& e : table.entries()) {
        if (e.name != entry.name) continue;
        if (auto* d = std::get_if<double*>(&e.value))
          **d = outside;
        else if (auto* i = std::get_if<int*>(&e.value))
          **i = static_cast<int>(outside);
      }
      EXPECT_THROW(table.set(entry.name, table.get(entry.name)), InputError) << entry.name;
      try {
        World(squareField(5.0), p, {{Vec2(1.5, 0), 0}}, {}, 1);
        ADD_FAILURE() << entry.name << " = " << outside << ": no exception";
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(entry.name + ":", 0), 0u) << e.what();
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace swarmplan
