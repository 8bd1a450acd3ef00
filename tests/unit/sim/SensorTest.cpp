// Sensors: sonar geometry and noise, the camera footprint and latency, GPS white noise and
// Ornstein-Uhlenbeck drift, IMU noise and bias walk, odometry, sensor rates and per-rover
// streams. Statistics are checked against the configured values with sample tolerances.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "WorldTestSupport.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/sim/World.hpp"

namespace swarmplan {
namespace {

using testing::idealParams;
using testing::idle;
using testing::scripted;
using testing::ScriptedController;
using testing::squareField;

struct Stats {
  double mean = 0.0, sd = 0.0;
};
Stats stats(const std::vector<double>& v) {
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / static_cast<double>(v.size() - 1))};
}

/// Records what rover 0 sees each tick.
struct Recorder {
  std::vector<SonarReadings> sonar;
  std::vector<CameraFrame> frames;
  std::vector<double> times;
};

std::vector<std::unique_ptr<Controller>> recording(Recorder& rec, int n = 1) {
  std::vector<std::unique_ptr<Controller>> out;
  out.push_back(std::make_unique<ScriptedController>([&rec](SimTime now, RoverIO& io) {
    rec.times.push_back(now.seconds);
    rec.sonar.push_back(io.sonar());
    rec.frames.push_back(io.camera());
  }));
  for (int i = 1; i < n; ++i)
    out.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO&) {}));
  return out;
}

TEST(Sensor, SonarReadsTheDistanceToAWallAhead) {
  const WorldParams p = idealParams();
  // Field 10 m: the east wall at x = 5. Rover at x = 3 facing east: every cone contains the
  // perpendicular foot, so all three read 5 - 3 - mountOffset.
  Recorder rec;
  World world(squareField(10.0), p, {{Vec2(3.0, 0.3), 0.0}}, {}, 1);
  world.setControllers(recording(rec));
  world.tick();
  for (double r : rec.sonar[0].range) EXPECT_NEAR(r, 2.0 - p.sonar.mountOffset, 1e-12);
}

TEST(Sensor, SonarConesSeeAWallBesideThemAtTheirEdge) {
  const WorldParams p = idealParams();
  // Facing east 1 m below the north wall (y = 5): the left cone (aim +25, edge +52 deg) meets
  // it first at 1 / sin 52; the centre cone (edge +27) at 1 / sin 27; the right cone (edge
  // +2 deg) only beyond its range, and nothing ahead within 3 m: max range.
  Recorder rec;
  World world(squareField(10.0), p, {{Vec2(-0.13 - 1.0, 4.0), 0.0}}, {}, 1);
  world.setControllers(recording(rec));
  world.tick();
  const double side = p.sonar.sideAngle, half = p.sonar.halfCone;
  EXPECT_NEAR(rec.sonar[0].range[0], 1.0 / std::sin(side + half), 1e-9);
  EXPECT_NEAR(rec.sonar[0].range[1], 1.0 / std::sin(half), 1e-9);
  EXPECT_DOUBLE_EQ(rec.sonar[0].range[2], p.sonar.maxRange);
}

TEST(Sensor, SonarSeesAnotherRoverButNotCubes) {
  const WorldParams p = idealParams();
  Recorder rec;
  World world(squareField(20.0), p, {{Vec2(-2.0, 4.0), 0.0}, {Vec2(-1.0, 4.0), 0.0}},
              {Vec2(-1.5, 4.0)}, 1);
  world.setControllers(recording(rec, 2));
  world.tick();
  EXPECT_NEAR(rec.sonar[0].range[1], 1.0 - p.sonar.mountOffset - p.body.contactRadius, 1e-12);
}

// A dense crowd (the rules' start) is where the sonar scan stops early: every reading must
// still be the nearest rover body in its cone. The reference samples the outline of every
// body in range (0.5 degree steps), so it shares nothing with the World's search.
TEST(Sensor, SonarInADenseCrowdReadsTheNearestBodyInEachCone) {
  const WorldParams p = idealParams();
  const double r = p.body.contactRadius;
  Rng rng(5, RngCategory::Layout, 0);
  std::vector<Pose2> starts;
  while (starts.size() < 160) {  // about 1 rover per m^2, none overlapping
    const Vec2 c(rng.uniform(-6.5, 6.5), rng.uniform(-6.5, 6.5));
    bool clear = true;
    for (const Pose2& s : starts) clear = clear && (s.position - c).norm() > 2.0 * r + 0.05;
    if (clear) starts.push_back({c, rng.uniform(-kPi, kPi)});
  }
  const int n = static_cast<int>(starts.size());
  std::vector<SonarReadings> seen(static_cast<std::size_t>(n));
  std::vector<std::unique_ptr<Controller>> controllers;
  for (int i = 0; i < n; ++i)
    controllers.push_back(std::make_unique<ScriptedController>(
        [&seen, i](SimTime, RoverIO& io) { seen[static_cast<std::size_t>(i)] = io.sonar(); }));
  World world(squareField(40.0), p, starts, {}, 1);  // walls out of every sonar's range
  world.setControllers(std::move(controllers));
  world.tick();  // readings at t = 0, from the start poses

  int hits = 0, misses = 0;
  for (int i = 0; i < n; ++i) {
    const Pose2& pose = starts[static_cast<std::size_t>(i)];
    const Vec2 apex =
        pose.position + p.sonar.mountOffset * Vec2(std::cos(pose.yaw), std::sin(pose.yaw));
    const double aims[3] = {p.sonar.sideAngle, 0.0, -p.sonar.sideAngle};
    for (int k = 0; k < 3; ++k) {
      double nearest = p.sonar.maxRange;
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        const Vec2 c = starts[static_cast<std::size_t>(j)].position;
        if ((c - apex).norm() > p.sonar.maxRange + r) continue;
        for (int s = 0; s < 720; ++s) {
          const double a = 2.0 * kPi * s / 720.0;
          const Vec2 q = c + r * Vec2(std::cos(a), std::sin(a)) - apex;
          const double off = wrapAngle(std::atan2(q.y(), q.x()) - pose.yaw - aims[k]);
          if (std::abs(off) <= p.sonar.halfCone) nearest = std::min(nearest, q.norm());
        }
      }
      const double reading = seen[static_cast<std::size_t>(i)].range[k];
      // Sampling finds points of the outline a little inside the cone's edge: at most
      // r * (0.5 degree) farther than the true nearest point.
      EXPECT_NEAR(reading, nearest, 3e-3) << "rover " << i << " cone " << k;
      ++(reading < p.sonar.maxRange ? hits : misses);
    }
  }
  // Both kinds occur: cones blocked close by inside the crowd, open ones at its edge.
  EXPECT_GT(hits, 3 * n / 2);
  EXPECT_GT(misses, n / 10);
}

TEST(Sensor, SonarNoiseHasTheConfiguredSigmaAndUpdatesAtItsRate) {
  WorldParams p = idealParams();
  p.sonar.noiseSigma = 0.005;
  Recorder rec;
  World world(squareField(10.0), p, {{Vec2(3.0, 0.0), 0.0}}, {}, 7);
  world.setControllers(recording(rec));
  world.runUntil(SimTime{400.0});
  std::vector<double> centre;
  double lastStamp = -1.0;
  for (const SonarReadings& s : rec.sonar) {
    if (s.stamp.seconds == lastStamp) continue;  // a held reading, not a new one
    if (lastStamp >= 0.0) {
      EXPECT_NEAR(s.stamp.seconds - lastStamp, 1.0 / p.sonar.rate, 1e-9);
    }
    lastStamp = s.stamp.seconds;
    centre.push_back(s.range[1]);
  }
  ASSERT_NEAR(static_cast<double>(centre.size()), 400.0 * p.sonar.rate, 2.0);
  const Stats st = stats(centre);
  const double truth = 2.0 - p.sonar.mountOffset;
  EXPECT_NEAR(st.mean, truth, 4.0 * 0.005 / std::sqrt(centre.size()));
  EXPECT_NEAR(st.sd, 0.005, 0.005 * 0.1);
}

TEST(Sensor, CameraSeesCubesInTheFootprintOnlyAndAfterItsLatency) {
  const WorldParams p = idealParams();
  const Vec2 at(-4.0, 3.0);
  const double tanHalf = std::tan(0.5 * p.camera.horizontalFov);
  const std::vector<Vec2> cubes = {
      at + Vec2(0.40, 0.0),                    // seen
      at + Vec2(0.70, 0.70 * tanHalf - 0.01),  // seen, near the edge of the view
      at + Vec2(0.05, 0.0),                    // too near (under the gripper)
      at + Vec2(0.90, 0.0),                    // too far
      at + Vec2(0.40, 0.40 * tanHalf + 0.02),  // outside the field of view
      at + Vec2(-0.40, 0.0),                   // behind
  };
  Recorder rec;
  World world(squareField(10.0), p, {{at, 0.0}}, cubes, 1);
  world.setControllers(recording(rec));
  world.runUntil(SimTime{2.0});
  for (std::size_t k = 0; k < rec.times.size(); ++k) {
    const double t = rec.times[k];
    const CameraFrame& f = rec.frames[k];
    if (t < p.camera.latency - 1e-9) {
      EXPECT_LT(f.captured.seconds, 0.0) << "no frame may arrive before the latency, t=" << t;
      continue;
    }
    EXPECT_NEAR(f.captured.seconds, t - p.camera.latency, 1e-9);
    ASSERT_EQ(f.tags.size(), 2u) << t;
    for (const TagDetection& tag : f.tags) {
      EXPECT_EQ(tag.kind, TagKind::Cube);
      const bool first = (tag.relative - Vec2(0.40, 0.0)).norm() < 1e-9;
      const bool second = (tag.relative - Vec2(0.70, 0.70 * tanHalf - 0.01)).norm() < 1e-9;
      EXPECT_TRUE(first || second);
    }
  }
}

TEST(Sensor, CameraSeesZoneTagsAndNotItsOwnHeldCube) {
  const WorldParams p = idealParams();
  // Facing the zone's west edge (x = -0.5) from 0.7 m away, a cube 0.2 m ahead: the footprint
  // at 0.7 m is +-0.39 m wide, so it holds the edge tags at y = -0.25, 0, 0.25.
  Recorder rec;
  World world(squareField(10.0), p, {{Vec2(-1.2, 0.0), 0.0}}, {Vec2(-1.2 + 0.2, 0.0)}, 1);
  world.setControllers(recording(rec));
  world.runUntil(SimTime{p.camera.latency + 0.05});
  const CameraFrame& f = rec.frames.back();
  int zone = 0, cube = 0;
  for (const TagDetection& t : f.tags) {
    if (t.kind == TagKind::Zone) {
      ++zone;
      EXPECT_NEAR(t.relative.x(), 0.7, 1e-9);  // all on the west edge
    }
    if (t.kind == TagKind::Cube) ++cube;
  }
  EXPECT_EQ(zone, 3);
  EXPECT_EQ(cube, 1);
  // Once held, the cube is no longer on the ground and no longer seen.
  Recorder held;
  World w2(squareField(10.0), p, {{Vec2(-3.0, 0.0), 0.0}}, {Vec2(-3.0 + 0.3, 0.0)}, 1);
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.push_back(std::make_unique<ScriptedController>([&held](SimTime now, RoverIO& io) {
    held.frames.push_back(io.camera());
    if (now.seconds < 1e-9) io.drive({0.1, 0.0});  // 1 s to bring the cube into the gripper
    if (std::abs(now.seconds - 1.0) < 1e-9) {
      io.drive({0.0, 0.0});
      io.grip(GripperCommand::Close);
    }
  }));
  w2.setControllers(std::move(controllers));
  w2.runUntil(SimTime{6.0});
  ASSERT_GE(w2.rovers()[0].carriedCube, 0);
  EXPECT_TRUE(held.frames.back().tags.empty());
}

TEST(Sensor, GpsWhiteNoiseHasTheConfiguredMeanAndSigma) {
  WorldParams p = idealParams();
  p.gps.noiseSigma = 0.45;
  const int n = 40;
  std::vector<Pose2> starts;
  for (int i = 0; i < n; ++i)
    starts.push_back({Vec2(-4.0 + (i % 10) * 0.9, -4.0 + (i / 10) * 0.9), 0.0});
  std::vector<double> ex;
  std::vector<double> stampsGaps;
  World world(squareField(12.0), p, starts, {}, 3);
  std::vector<std::unique_ptr<Controller>> cs;
  for (int i = 0; i < n; ++i) {
    const Vec2 truth = starts[static_cast<std::size_t>(i)].position;
    auto last = std::make_shared<double>(-1.0);
    cs.push_back(
        std::make_unique<ScriptedController>([&ex, &stampsGaps, truth, last](SimTime, RoverIO& io) {
          const auto fix = io.gps();
          if (!fix || fix->stamp.seconds == *last) return;
          if (*last >= 0.0) stampsGaps.push_back(fix->stamp.seconds - *last);
          *last = fix->stamp.seconds;
          ex.push_back(fix->position.x() - truth.x());
        }));
  }
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{50.0});
  const Stats st = stats(ex);
  EXPECT_NEAR(st.mean, 0.0, 4.0 * 0.45 / std::sqrt(ex.size()));
  EXPECT_NEAR(st.sd, 0.45, 0.45 * 0.05);
  for (double g : stampsGaps) EXPECT_NEAR(g, 1.0 / p.gps.rate, 1e-9);
}

TEST(Sensor, GpsDriftIsStationaryWithTheConfiguredSigmaAndCorrelationTime) {
  WorldParams p = idealParams();
  p.gps.driftSigma = 0.3;
  p.gps.driftTau = 2.0;
  const int n = 30;
  std::vector<Pose2> starts;
  for (int i = 0; i < n; ++i)
    starts.push_back({Vec2(-4.0 + (i % 10) * 0.9, -4.0 + (i / 10) * 0.9), 0.0});
  std::vector<std::vector<double>> series(n);
  World world(squareField(12.0), p, starts, {}, 5);
  std::vector<std::unique_ptr<Controller>> cs;
  for (int i = 0; i < n; ++i) {
    const Vec2 truth = starts[static_cast<std::size_t>(i)].position;
    auto last = std::make_shared<double>(-1.0);
    cs.push_back(
        std::make_unique<ScriptedController>([&series, i, truth, last](SimTime, RoverIO& io) {
          const auto fix = io.gps();
          if (!fix || fix->stamp.seconds == *last) return;
          *last = fix->stamp.seconds;
          series[static_cast<std::size_t>(i)].push_back(fix->position.x() - truth.x());
        }));
  }
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{200.0});
  std::vector<double> all;
  double num = 0.0, den = 0.0;
  for (const auto& s : series) {
    all.insert(all.end(), s.begin(), s.end());
    for (std::size_t k = 1; k < s.size(); ++k) num += s[k] * s[k - 1];
    for (double x : s) den += x * x;
  }
  const Stats st = stats(all);
  // About 30 * 200 s / (2 tau) = 1500 independent samples: sigma within ~6 %.
  EXPECT_NEAR(st.sd, 0.3, 0.3 * 0.08);
  EXPECT_NEAR(st.mean, 0.0, 0.05);
  const double lag1 = num / den;
  EXPECT_NEAR(lag1, std::exp(-(1.0 / p.gps.rate) / p.gps.driftTau), 0.03);
}

TEST(Sensor, ImuNoiseAndBiasWalkHaveTheConfiguredStatistics) {
  // White noise only.
  {
    WorldParams p = idealParams();
    p.imu.yawNoiseSigma = 0.01;
    std::vector<double> err;
    World world(squareField(10.0), p, {{Vec2(2.0, 2.0), 0.5}}, {}, 8);
    world.setControllers(scripted(
        1, [&err](SimTime, RoverIO& io) { err.push_back(wrapAngle(io.imu().yaw - 0.5)); }));
    world.runUntil(SimTime{300.0});
    const Stats st = stats(err);
    EXPECT_NEAR(st.mean, 0.0, 4.0 * 0.01 / std::sqrt(err.size()));
    EXPECT_NEAR(st.sd, 0.01, 0.01 * 0.05);
  }
  // Bias walk only: across rovers, the bias at time T has variance rate^2 T.
  {
    WorldParams p = idealParams();
    p.imu.yawDriftRate = 0.002;
    const int n = 400;
    std::vector<Pose2> starts;
    for (int i = 0; i < n; ++i)
      starts.push_back({Vec2(-9.0 + (i % 20) * 0.9, -9.0 + (i / 20) * 0.9), 0.0});
    World world(squareField(22.0), p, starts, {}, 9);
    std::vector<double> last(n, 0.0);
    std::vector<std::unique_ptr<Controller>> cs;
    for (int i = 0; i < n; ++i)
      cs.push_back(std::make_unique<ScriptedController>(
          [&last, i](SimTime, RoverIO& io) { last[static_cast<std::size_t>(i)] = io.imu().yaw; }));
    world.setControllers(std::move(cs));
    world.runUntil(SimTime{100.0});
    const Stats st = stats(last);
    const double expected = 0.002 * std::sqrt(100.0);
    EXPECT_NEAR(st.sd, expected, expected * 0.15);  // 400 samples: ~3.5 % per sigma
  }
}

TEST(Sensor, OdometryStartsAtTheTruePoseAndIsExactWithoutNoise) {
  for (bool noisy : {false, true}) {
    WorldParams p = idealParams();
    if (noisy) p.odometry = OdometryParams{};
    const Pose2 start{Vec2(-2.0, 1.0), 0.3};
    World world(squareField(10.0), p, {start}, {}, 4);
    std::vector<Pose2> odo;
    world.setControllers(scripted(1, [&odo](SimTime, RoverIO& io) {
      odo.push_back(io.odometry().pose);
      io.drive({0.3, 0.4});
    }));
    world.runUntil(SimTime{20.0});
    EXPECT_NEAR((odo.front().position - start.position).norm(), 0.0, 1e-15);
    world.tick();  // the last reading is the pose at the end of the previous tick
    const Pose2 last = odo.back();
    // Rerun one tick less to compare like with like.
    World ref(squareField(10.0), p, {start}, {}, 4);
    ref.setControllers(scripted(1, [](SimTime, RoverIO& io) { io.drive({0.3, 0.4}); }));
    ref.runUntil(SimTime{20.0});
    const double err = (last.position - ref.rovers()[0].pose.position).norm();
    if (noisy) {
      EXPECT_GT(err, 1e-4);
      EXPECT_LT(err, 0.5);  // 2 % slip over ~6 m of driving
    } else {
      EXPECT_LT(err, 1e-9);
      EXPECT_NEAR(wrapAngle(last.yaw - ref.rovers()[0].pose.yaw), 0.0, 1e-9);
    }
  }
}

TEST(Sensor, EachRoverHasItsOwnStreamSoAddingRoversChangesNothingForOthers) {
  WorldParams p;  // default noise
  auto firstRoverGps = [&](int n) {
    std::vector<Pose2> starts;
    for (int i = 0; i < n; ++i) starts.push_back({Vec2(-4.0 + 1.5 * i, -4.0), kPi / 2});
    World world(squareField(12.0), p, starts, {}, 42);
    std::vector<double> xs;
    std::vector<std::unique_ptr<Controller>> cs;
    cs.push_back(std::make_unique<ScriptedController>([&xs](SimTime, RoverIO& io) {
      if (io.gps()) xs.push_back(io.gps()->position.x());
      xs.push_back(io.imu().yaw);
      xs.push_back(io.sonar().range[0]);
    }));
    for (int i = 1; i < n; ++i)
      cs.push_back(std::make_unique<ScriptedController>([](SimTime, RoverIO&) {}));
    world.setControllers(std::move(cs));
    world.runUntil(SimTime{20.0});
    return xs;
  };
  EXPECT_EQ(firstRoverGps(1), firstRoverGps(4));
}

}  // namespace
}  // namespace swarmplan
