// The models of the `gazebo` world profile, each checked directly: the pinhole camera (a tag
// beyond the frame or under min_tag_pixels is never seen), nest tags in rows, the ray sonars
// (blind to cubes), GPS white noise without drift, the slip and pile hazards, the start delay,
// and the profile tables themselves.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "WorldTestSupport.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"
#include "swarmplan/sim/PinholeCamera.hpp"
#include "swarmplan/sim/World.hpp"

namespace swarmplan {
namespace {

using testing::ScriptedController;
using testing::squareField;

WorldParams quietGazebo() {
  return testing::quietGazeboParams();
}

/// The camera frames rover 0 receives, and what it commands.
struct FrameLog {
  std::vector<CameraFrame> frames;
  std::vector<SonarReadings> sonar;
};

std::unique_ptr<Controller> logging(FrameLog& log, VelocityCommand command = {}) {
  return std::make_unique<ScriptedController>([&log, command](SimTime, RoverIO& io) {
    if (log.frames.empty() || io.camera().captured.seconds != log.frames.back().captured.seconds)
      log.frames.push_back(io.camera());
    log.sonar.push_back(io.sonar());
    io.drive(command);
  });
}

int countTags(const CameraFrame& f, TagKind kind) {
  int n = 0;
  for (const TagDetection& t : f.tags) n += t.kind == kind ? 1 : 0;
  return n;
}

// ------------------------------------------------------------------------------- camera

TEST(PinholeCamera, ATagIsSeenOnlyWhenAllOfItIsInTheImage) {
  CameraParams p;
  p.pinhole = true;
  const PinholeCamera cam(p);
  const double z = 0.025;  // a cube face tag's centre
  const auto foot = cam.footprint(z);
  const double nearX = 0.5 * (foot[0].x() + foot[1].x());
  const double farX = 0.5 * (foot[2].x() + foot[3].x());
  // The spec's derived footprint for a cube face tag: about 0.24 to 0.78 m ahead.
  EXPECT_NEAR(nearX, 0.24, 0.04);
  EXPECT_NEAR(farX, 0.78, 0.06);
  const double size = p.cubeTagSize;
  // Centred in the frame: seen. Straddling the far or near edge, or the side: never.
  EXPECT_TRUE(cam.seesFlatTag(Vec2(0.5 * (nearX + farX), p.mountY), z, size));
  EXPECT_TRUE(cam.seesUprightTag(Vec2(0.5 * (nearX + farX), p.mountY), z, size));
  for (double x = nearX - 0.5 * size + 1e-4; x < nearX + 0.5 * size - 1e-4; x += 0.002)
    EXPECT_FALSE(cam.seesFlatTag(Vec2(x, p.mountY), z, size)) << x;
  for (double x = farX - 0.5 * size + 1e-3; x < farX + 1.0; x += 0.01)
    EXPECT_FALSE(cam.seesFlatTag(Vec2(x, p.mountY), z, size)) << x;
  // An upright tag sticks up and down by half its side: beyond the far edge it is never seen.
  for (double x = farX; x < farX + 1.0; x += 0.01)
    EXPECT_FALSE(cam.seesUprightTag(Vec2(x, p.mountY), z, size)) << x;
  // Every tag seen projects wholly into the image.
  for (double x = 0.0; x < 1.2; x += 0.01)
    for (double y = -0.6; y <= 0.6; y += 0.01) {
      if (!cam.seesFlatTag(Vec2(x, y), z, size)) continue;
      for (double dx : {-0.5, 0.5})
        for (double dy : {-0.5, 0.5}) {
          const auto q = cam.project(x + dx * size, y + dy * size, z);
          ASSERT_TRUE(q.has_value());
          EXPECT_GE(q->u, 0.0);
          EXPECT_LE(q->u, p.imageWidth);
          EXPECT_GE(q->v, 0.0);
          EXPECT_LE(q->v, p.imageHeight);
        }
    }
}

TEST(PinholeCamera, ATagUnderTheMinimumEdgeIsNeverSeen) {
  CameraParams p;
  p.pinhole = true;
  const PinholeCamera cam(p);
  // A tag whose every projected edge is shorter than min_tag_pixels is never seen, anywhere.
  const double tiny = 0.002;
  int seenLarge = 0;
  for (double x = 0.1; x < 1.5; x += 0.01)
    for (double y = -0.6; y <= 0.6; y += 0.02) {
      EXPECT_FALSE(cam.seesFlatTag(Vec2(x, y), 0.025, tiny)) << x << " " << y;
      EXPECT_FALSE(cam.seesUprightTag(Vec2(x, y), 0.025, tiny)) << x << " " << y;
      seenLarge += cam.seesUprightTag(Vec2(x, y), 0.025, 0.038) ? 1 : 0;
    }
  EXPECT_GT(seenLarge, 100);
  // Raising the threshold shrinks what is seen: a tag seen at 40 px is seen at 6 px.
  CameraParams strict = p;
  strict.minTagPixels = 14.0;
  const PinholeCamera strictCam(strict);
  int seenStrict = 0;
  for (double x = 0.1; x < 1.5; x += 0.01) {
    const bool s = strictCam.seesFlatTag(Vec2(x, p.mountY), 0.0, 0.04);
    if (s) {
      EXPECT_TRUE(cam.seesFlatTag(Vec2(x, p.mountY), 0.0, 0.04));
    }
    seenStrict += s ? 1 : 0;
  }
  EXPECT_GT(seenStrict, 0);
}

TEST(PinholeCamera, WorldFramesHoldOnlyTheCubesTheCameraSees) {
  WorldParams p = quietGazebo();
  const PinholeCamera cam(p.camera);
  // Cubes on a grid ahead of a rover at the origin of a field whose zone is far away.
  std::vector<Vec2> cubes;
  for (double x = 0.1; x < 1.2; x += 0.07)
    for (double y = -0.6; y <= 0.6; y += 0.07) cubes.push_back(Vec2(4.0 + x, y));
  PolygonWithHoles region;
  region.outer = squareRing(Vec2::Zero(), 12.0);
  Field field = Field::create("t", region, CollectionZone{Vec2(-4.0, -4.0), 1.0}, "t");
  p.body.pileStuckProbability = 0.0;
  World world(std::move(field), p, {{Vec2(4.0, 0.0), 0.0}}, cubes, 1);
  FrameLog log;
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(logging(log));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{2.0});
  ASSERT_GE(log.frames.size(), 2u);
  const CameraFrame& f = log.frames.back();
  std::size_t expected = 0;
  for (const Vec2& c : cubes)
    expected += cam.seesUprightTag(c - Vec2(4.0, 0.0), 0.5 * p.cubes.size, p.camera.cubeTagSize);
  EXPECT_GT(expected, 10u);
  EXPECT_EQ(static_cast<std::size_t>(countTags(f, TagKind::Cube)), expected);
  for (const TagDetection& t : f.tags)
    EXPECT_TRUE(cam.seesUprightTag(t.relative, 0.5 * p.cubes.size, p.camera.cubeTagSize));
}

TEST(PinholeCamera, DetectionProbabilityThinsTheTagsSeen) {
  WorldParams p = quietGazebo();
  p.camera.detectionProbability = 0.5;
  std::vector<Vec2> cubes;
  for (double x = 0.3; x < 0.7; x += 0.06)
    for (double y = -0.2; y <= 0.2; y += 0.06) cubes.push_back(Vec2(4.0 + x, y));
  const PinholeCamera cam(p.camera);
  int inView = 0;
  for (const Vec2& c : cubes)
    inView += cam.seesUprightTag(c - Vec2(4.0, 0.0), 0.5 * p.cubes.size, p.camera.cubeTagSize);
  PolygonWithHoles region;
  region.outer = squareRing(Vec2::Zero(), 12.0);
  World world(Field::create("t", region, CollectionZone{Vec2(-4.0, -4.0), 1.0}, "t"), p,
              {{Vec2(4.0, 0.0), 0.0}}, cubes, 3);
  FrameLog log;
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(logging(log));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{200.0});
  double seen = 0.0;
  for (std::size_t k = 1; k < log.frames.size(); ++k)
    seen += countTags(log.frames[k], TagKind::Cube);
  const double frames = static_cast<double>(log.frames.size() - 1);
  const double share = seen / (frames * inView);
  EXPECT_NEAR(share, 0.5, 4.0 * std::sqrt(0.25 / (frames * inView)));
}

TEST(PinholeCamera, NestTagsLieInRowsInsideTheZoneEdge) {
  WorldParams p = quietGazebo();
  // Looking at the zone's edge from outside: many nest tags at once, all inside the zone.
  World world(squareField(12.0), p, {{Vec2(-1.0, 0.0), 0.0}}, {}, 1);
  FrameLog log;
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(logging(log));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{1.0});
  const CameraFrame& f = log.frames.back();
  const int n = countTags(f, TagKind::Zone);
  EXPECT_GT(n, p.camera.zoneTagRows * 4);  // the base code enters on more than 8
  for (const TagDetection& t : f.tags) {
    const Vec2 field = Vec2(-1.0, 0.0) + t.relative;
    EXPECT_LE(std::abs(field.x()), 0.5);
    EXPECT_GE(std::abs(field.x()), 0.5 - p.camera.zoneTagRows * p.camera.zoneTagSpacing - 1e-9);
  }
}

// -------------------------------------------------------------------------------- sonar

TEST(RaySonar, NeverSeesACubeButSeesWallsAndRovers) {
  WorldParams p = quietGazebo();
  // A dense pile in front of the rover: every ray passes over it.
  std::vector<Vec2> cubes;
  for (double x = 0.45; x < 1.5; x += 0.06)
    for (double y = -0.6; y <= 0.6; y += 0.06) cubes.push_back(Vec2(x, 3.0 + y));
  World world(squareField(12.0), p, {{Vec2(0.0, 3.0), 0.0}}, cubes, 1);
  FrameLog log;
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(logging(log));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{1.0});
  for (const SonarReadings& s : log.sonar)
    for (double r : s.range) EXPECT_EQ(r, p.sonar.maxRange);

  // A wall 2 m ahead: the centre sonar reads its distance from the sonar.
  World walled(squareField(12.0), p, {{Vec2(4.0, 0.0), 0.0}}, {}, 1);
  FrameLog wl;
  std::vector<std::unique_ptr<Controller>> wc;
  wc.push_back(logging(wl));
  walled.setControllers(std::move(wc));
  walled.tick();
  EXPECT_NEAR(wl.sonar.back().range[1], 6.0 - 4.0 - p.sonar.mountOffset, 1e-9);
  // A side ray (0.478 rad off the aim) meets the wall farther than the aim does.
  EXPECT_GT(wl.sonar.back().range[0], wl.sonar.back().range[1]);

  // Another rover 1 m ahead: its disc.
  World pair(squareField(12.0), p, {{Vec2(0.0, 0.0), 0.0}, {Vec2(1.0, 0.0), kPi}}, {}, 1);
  FrameLog pl;
  std::vector<std::unique_ptr<Controller>> pc;
  pc.push_back(logging(pl));
  pc.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO&) {}));
  pair.setControllers(std::move(pc));
  pair.tick();
  EXPECT_NEAR(pl.sonar.back().range[1], 1.0 - p.sonar.mountOffset - p.body.contactRadius, 1e-9);
}

TEST(RaySonar, InACrowdEachSonarReadsTheNearestBodyOnAnyOfItsRays) {
  const WorldParams p = quietGazebo();
  Rng rng(7, RngCategory::Layout, 1);
  std::vector<Pose2> starts{{Vec2(0.0, 0.0), 0.3}};
  while (starts.size() < 60) {
    const Vec2 q(rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0));
    bool clear = true;
    for (const Pose2& s : starts)
      clear = clear && (s.position - q).norm() > 2.0 * p.body.contactRadius + 0.05;
    if (clear) starts.push_back({q, rng.uniform(-kPi, kPi)});
  }
  World world(squareField(30.0), p, starts, {}, 1);
  FrameLog log;
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(logging(log));
  for (std::size_t i = 1; i < starts.size(); ++i)
    cs.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO&) {}));
  world.setControllers(std::move(cs));
  world.tick();
  // The reference: every ray against every other rover's disc, solved as a quadratic here.
  const Pose2& me = starts[0];
  const Vec2 fwd(std::cos(me.yaw), std::sin(me.yaw)), left(-fwd.y(), fwd.x());
  const double aims[3] = {p.sonar.sideAngle, 0.0, -p.sonar.sideAngle};
  const double sides[3] = {p.sonar.sideOffset, 0.0, -p.sonar.sideOffset};
  const double r = p.body.contactRadius;
  int hits = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec2 o = me.position + p.sonar.mountOffset * fwd + sides[k] * left;
    double best = p.sonar.maxRange;
    for (int ray = 0; ray < p.sonar.rays; ++ray) {
      const double a =
          me.yaw + aims[k] + p.sonar.raySpread * (2.0 * ray / (p.sonar.rays - 1) - 1.0);
      const Vec2 d(std::cos(a), std::sin(a));
      for (std::size_t j = 1; j < starts.size(); ++j) {
        const Vec2 q = starts[j].position - o;
        const double b = q.dot(d), c = q.squaredNorm() - r * r, disc = b * b - c;
        if (b > 0.0 && disc >= 0.0) best = std::min(best, b - std::sqrt(disc));
      }
    }
    hits += best < p.sonar.maxRange ? 1 : 0;
    EXPECT_NEAR(log.sonar.back().range[static_cast<std::size_t>(k)], best, 1e-9) << k;
  }
  EXPECT_GE(hits, 2);  // the crowd is in view
}

// ---------------------------------------------------------------------------------- GPS

TEST(GazeboGps, WhiteNoiseWithTheConfiguredSigmasAndNoDrift) {
  WorldParams p;
  applyWorldProfile(p, "gazebo");
  std::vector<double> ex, ey;
  World world(squareField(12.0), p, {{Vec2(2.0, 2.0), 0.0}}, {}, 5);
  std::vector<std::unique_ptr<Controller>> cs;
  auto last = std::make_shared<double>(-1.0);
  cs.push_back(std::make_unique<ScriptedController>([&, last](SimTime, RoverIO& io) {
    const auto fix = io.gps();
    if (!fix || fix->stamp.seconds == *last) return;
    *last = fix->stamp.seconds;
    ex.push_back(fix->position.x() - 2.0);
    ey.push_back(fix->position.y() - 2.0);
  }));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{2000.0});
  auto sd = [](const std::vector<double>& v) {
    const double m = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    double ss = 0.0;
    for (double x : v) ss += (x - m) * (x - m);
    return std::sqrt(ss / (v.size() - 1));
  };
  ASSERT_GT(ex.size(), 9000u);
  EXPECT_NEAR(sd(ex), 0.4, 0.4 * 0.03);
  EXPECT_NEAR(sd(ey), 0.5, 0.5 * 0.03);
  // No drift: the mean of every 200 s block is near zero (a drift of 0.3 m would show), and
  // successive fixes are uncorrelated.
  const std::size_t block = ex.size() / 10;
  for (std::size_t b = 0; b < 10; ++b) {
    double mx = 0.0;
    for (std::size_t k = b * block; k < (b + 1) * block; ++k) mx += ex[k];
    mx /= block;
    EXPECT_LT(std::abs(mx), 4.0 * 0.4 / std::sqrt(block));
  }
  double lag = 0.0, var = 0.0;
  for (std::size_t k = 1; k < ex.size(); ++k) {
    lag += ex[k] * ex[k - 1];
    var += ex[k] * ex[k];
  }
  EXPECT_LT(std::abs(lag / var), 4.0 / std::sqrt(ex.size()));
}

// -------------------------------------------------------------------- hazards and delay

TEST(GazeboHazards, HeldCubesSlipOutAtTheConfiguredHazard) {
  WorldParams p = testing::idealParams();
  p.gripper.slipHazard = 0.05;  // mean 20 s held
  // Many rovers, each grabbing the cube at its gripper point once.
  const int n = 60;
  std::vector<Pose2> starts;
  std::vector<Vec2> cubes;
  for (int i = 0; i < n; ++i) {
    const Vec2 at(-14.0 + (i % 10) * 3.0, -14.0 + (i / 10) * 3.0);
    starts.push_back({at, 0.0});
    cubes.push_back(at + Vec2(p.body.gripperReach, 0.0));
  }
  World world(squareField(40.0), p, starts, cubes, 9);
  std::vector<double> heldFor;
  std::vector<std::unique_ptr<Controller>> cs;
  for (int i = 0; i < n; ++i) {
    auto since = std::make_shared<double>(-1.0);
    auto sent = std::make_shared<bool>(false);
    auto slipped = std::make_shared<bool>(false);
    cs.push_back(std::make_unique<ScriptedController>(
        [&heldFor, since, sent, slipped](SimTime now, RoverIO& io) {
          if (!*sent) {
            io.grip(GripperCommand::Close);
            *sent = true;
          }
          if (io.gripper() == GripperState::Holding && *since < 0.0) *since = now.seconds;
          if (io.gripper() == GripperState::Empty && *since >= 0.0 && !*slipped) {
            heldFor.push_back(now.seconds - *since);
            *slipped = true;
          }
        }));
  }
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{400.0});
  int slips = 0;
  for (const RoverTruth& r : world.rovers()) slips += r.slips;
  EXPECT_EQ(slips, static_cast<int>(heldFor.size()));
  ASSERT_GT(heldFor.size(), 50u);
  const double mean = std::accumulate(heldFor.begin(), heldFor.end(), 0.0) / heldFor.size();
  EXPECT_NEAR(mean, 20.0, 4.0 * 20.0 / std::sqrt(heldFor.size()));
  // The slipped cube lies on the ground again.
  EXPECT_EQ(world.carried(), n - static_cast<int>(heldFor.size()));
}

TEST(GazeboHazards, ARoverOnAPileStaysStuckUntilItReverses) {
  WorldParams p = testing::idealParams();
  p.body.pileStuckProbability = 1.0;
  std::vector<Vec2> pile;
  for (double x = 0.6; x < 0.9; x += 0.06)
    for (double y = -0.1; y <= 0.1; y += 0.06) pile.push_back(Vec2(x, y + 3.0));
  World world(squareField(12.0), p, {{Vec2(0.0, 3.0), 0.0}}, pile, 1);
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(std::make_unique<ScriptedController>([](SimTime now, RoverIO& io) {
    // Forward for 10 s (into the pile), then a turn, then backwards.
    if (now.seconds < 10.0)
      io.drive({0.3, 0.0});
    else if (now.seconds < 15.0)
      io.drive({0.0, 1.0});
    else
      io.drive({-0.2, 0.0});
  }));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{10.0});
  const RoverTruth& r = world.rovers()[0];
  EXPECT_TRUE(r.stuck);
  EXPECT_EQ(r.pileStucks, 1);
  const Pose2 stuckAt = r.pose;
  world.runUntil(SimTime{15.0});
  EXPECT_EQ(world.rovers()[0].pose.position, stuckAt.position);  // neither drives nor turns
  EXPECT_EQ(world.rovers()[0].pose.yaw, stuckAt.yaw);
  world.runUntil(SimTime{17.0});
  EXPECT_FALSE(world.rovers()[0].stuck);
  EXPECT_LT(world.rovers()[0].pose.position.x(), stuckAt.position.x() - 0.2);
  EXPECT_GT(world.rovers()[0].stuckSeconds, 5.0);
}

TEST(PhysicalModels, AStuckRoverIsMovedBackAfterTheRulesDelay) {
  WorldParams p = testing::idealParams();
  p.body.pileStuckProbability = 1.0;
  p.body.relocateAfter = 30.0;
  std::vector<Vec2> pile;
  for (double x = 0.6; x < 0.9; x += 0.06)
    for (double y = -0.1; y <= 0.1; y += 0.06) pile.push_back(Vec2(x, y + 3.0));
  World world(squareField(12.0), p, {{Vec2(0.0, 3.0), 0.0}}, pile, 1);
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(std::make_unique<ScriptedController>([](SimTime now, RoverIO& io) {
    io.drive({now.seconds < 20.0 ? 0.3 : 0.0, 0.0});
  }));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{5.0});
  ASSERT_TRUE(world.rovers()[0].stuck);
  const Vec2 stuckAt = world.rovers()[0].pose.position;
  world.runUntil(SimTime{5.0 + 25.0});
  EXPECT_TRUE(world.rovers()[0].stuck);  // not yet 30 s
  EXPECT_EQ(world.rovers()[0].relocations, 0);
  world.runUntil(SimTime{5.0 + 32.0});
  EXPECT_GE(world.rovers()[0].relocations, 1);
  EXPECT_FALSE(world.rovers()[0].stuck);
  // Moved 1 m back from where it stuck.
  EXPECT_NEAR(world.rovers()[0].pose.position.x(), stuckAt.x() - p.body.relocateDistance, 1e-9);
}

TEST(PhysicalModels, GpsOutagesStopTheFixesForTheirDuration) {
  WorldParams p = testing::idealParams();
  p.gps.outageRate = 0.01;
  p.gps.outageDuration = 30.0;
  World world(squareField(12.0), p, {{Vec2(1.0, 1.0), 0.0}}, {}, 4);
  std::vector<double> stamps;
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(std::make_unique<ScriptedController>([&stamps](SimTime, RoverIO& io) {
    const auto fix = io.gps();
    if (fix && (stamps.empty() || fix->stamp.seconds != stamps.back()))
      stamps.push_back(fix->stamp.seconds);
  }));
  world.setControllers(std::move(cs));
  const double total = 20000.0;
  world.runUntil(SimTime{total});
  int outages = 0;
  double silent = 0.0;
  for (std::size_t k = 1; k < stamps.size(); ++k) {
    const double gap = stamps[k] - stamps[k - 1];
    if (gap > 1.0) {  // (a tick's rounding can stretch a gap between fixes to 0.3 s)
      // One outage, or several back to back: a whole number of outage lengths.
      const double n = std::round((gap - 1.0 / p.gps.rate) / p.gps.outageDuration);
      EXPECT_GE(n, 1.0);
      EXPECT_NEAR(gap - 1.0 / p.gps.rate, n * p.gps.outageDuration, 2.0 / p.gps.rate + 1e-6);
      outages += static_cast<int>(n);
      silent += gap - 1.0 / p.gps.rate;
    }
  }
  // Outages start at rate 0.01/s between them: about total / (1/rate + duration) of them.
  const double expected = total / (1.0 / p.gps.outageRate + p.gps.outageDuration);
  EXPECT_NEAR(outages, expected, 4.0 * std::sqrt(expected));
  EXPECT_NEAR(silent, outages * 30.0, outages * 0.3);
}

/// The capture times and cube tags of every frame rover 0 receives standing still for `total`
/// s at (0, 3) facing +x, with one cube in view.
struct ArrivedFrames {
  std::vector<double> captured;
  std::vector<int> cubes;
};
ArrivedFrames framesStandingBeforeACube(const WorldParams& p, double total) {
  World world(squareField(12.0), p, {{Vec2(0.0, 3.0), 0.0}}, {Vec2(0.4, 3.0)}, 5);
  ArrivedFrames got;
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(std::make_unique<ScriptedController>([&got](SimTime, RoverIO& io) {
    const CameraFrame& f = io.camera();
    if (f.captured.seconds >= 0.0 &&
        (got.captured.empty() || f.captured.seconds != got.captured.back())) {
      got.captured.push_back(f.captured.seconds);
      got.cubes.push_back(countTags(f, TagKind::Cube));
    }
  }));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{total});
  return got;
}

TEST(PhysicalModels, CameraBlackoutsStopTheFramesAndDetectionsForTheirDuration) {
  WorldParams p = testing::idealParams();
  p.camera.blackoutRate = 0.02;
  p.camera.blackoutDuration = 8.0;
  const double total = 10000.0;
  const double period = 1.0 / p.camera.rate;
  const ArrivedFrames got = framesStandingBeforeACube(p, total);
  ASSERT_GT(got.captured.size(), 1000u);
  int blackouts = 0;
  double silent = 0.0;
  for (std::size_t k = 0; k < got.captured.size(); ++k) {
    EXPECT_EQ(got.cubes[k], 1) << "a frame that arrives sees the cube, at " << got.captured[k];
    if (k == 0) continue;
    const double gap = got.captured[k] - got.captured[k - 1];
    if (gap < 1.0) continue;  // (a tick's rounding can stretch a gap between frames to 0.2 s)
    // A blackout starts at a due frame, loses the frames in flight (latency) and captures none
    // for its duration; several may follow back to back: a whole number of durations.
    const double lost = gap - period - p.camera.latency;
    const double n = std::round(lost / p.camera.blackoutDuration);
    EXPECT_GE(n, 1.0) << "gap of " << gap << " s at " << got.captured[k];
    EXPECT_NEAR(lost, n * p.camera.blackoutDuration, 0.5 * period + 1e-6);
    blackouts += static_cast<int>(n);
    silent += n * p.camera.blackoutDuration;
  }
  // Blackouts start at rate 0.02/s between them: about total / (1/rate + duration) of them.
  const double expected = total / (1.0 / p.camera.blackoutRate + p.camera.blackoutDuration);
  EXPECT_NEAR(blackouts, expected, 4.0 * std::sqrt(expected));
  EXPECT_NEAR(silent / total, expected * p.camera.blackoutDuration / total, 0.05);
}

TEST(PhysicalModels, ACameraBlackoutRateOfZeroLosesNoFrame) {
  WorldParams off = testing::idealParams();
  off.camera.blackoutDuration = 8.0;  // unused at rate 0
  const ArrivedFrames got = framesStandingBeforeACube(off, 600.0);
  const ArrivedFrames plain = framesStandingBeforeACube(testing::idealParams(), 600.0);
  const double period = 1.0 / off.camera.rate;
  ASSERT_NEAR(static_cast<double>(got.captured.size()), (600.0 - off.camera.latency) / period, 1.0);
  for (std::size_t k = 1; k < got.captured.size(); ++k)
    EXPECT_LT(got.captured[k] - got.captured[k - 1], 2.0 * period + 1e-6);
  EXPECT_EQ(got.captured, plain.captured);
  EXPECT_EQ(got.cubes, plain.cubes);
}

TEST(GazeboHazards, NoRoverMovesBeforeTheStartDelay) {
  WorldParams p = testing::idealParams();
  p.startDelay = 15.0;
  World world(squareField(12.0), p, {{Vec2(0.0, 3.0), 0.0}}, {}, 1);
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO& io) {
    io.drive({0.3, 0.5});
  }));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{15.0});
  EXPECT_EQ(world.rovers()[0].pose.position, Vec2(0.0, 3.0));
  world.runUntil(SimTime{16.0});
  EXPECT_GT((world.rovers()[0].pose.position - Vec2(0.0, 3.0)).norm(), 0.2);
}

// ------------------------------------------------------------------------------ profiles

TEST(WorldProfiles, EveryValueIsAParameterWithASourceAndIsApplied) {
  for (const WorldProfile& profile : worldProfiles()) {
    const std::string& name = profile.name;
    WorldParams p;
    applyWorldProfile(p, name);
    ParameterTable table;
    p.describe(table);
    for (const ProfileValue& v : profile.values) {
      ASSERT_TRUE(table.has(v.name)) << name << ": " << v.name;
      EXPECT_FALSE(v.source.empty()) << v.name;
      EXPECT_TRUE(v.status == "C" || v.status == "D" || v.status == "U" || v.status == "F")
          << v.name;
      // The value the table reports is the profile's (as numbers: "0.40" == "0.4").
      WorldParams q;
      ParameterTable expected;
      q.describe(expected);
      expected.set(v.name, v.value);
      EXPECT_EQ(table.get(v.name), expected.get(v.name)) << name << ": " << v.name;
    }
  }
  EXPECT_THROW((void)worldProfile("gazebos"), UnknownNameError);
  WorldParams p;
  EXPECT_THROW(applyWorldProfile(p, "gazebos"), UnknownNameError);
}

}  // namespace
}  // namespace swarmplan
