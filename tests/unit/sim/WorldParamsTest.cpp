#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {
namespace {

double numericValue(const ParameterTable::Entry& e) {
  if (auto* d = std::get_if<double*>(&e.value)) return **d;
  return **std::get_if<int*>(&e.value);
}
bool isNumeric(const ParameterTable::Entry& e) {
  return std::holds_alternative<double*>(e.value) || std::holds_alternative<int*>(e.value);
}

TEST(WorldParams, NamesUseTheProjectPrefixes) {
  WorldParams w;
  ParameterTable t;
  w.describe(t, "");
  for (const char* name :
       {"world.tick", "world.push_cubes", "world.trace_interval", "sonar.noise_sigma",
        "gripper.success_probability", "cubes.count", "camera.latency", "gps.drift_tau",
        "imu.yaw_drift_rate", "odometry.linear_noise", "bus.loss_probability", "body.max_speed",
        "cubes.pile_pitch", "cubes.wall_exclusion"})
    EXPECT_TRUE(t.has(name)) << name;
  std::map<std::string, int> perPrefix;
  const std::regex snake("[a-z]+(_[a-z0-9]+)*(\\.[a-z0-9]+(_[a-z0-9]+)*)+");
  std::set<std::string> seen;
  for (const auto& e : t.entries()) {
    EXPECT_TRUE(std::regex_match(e.name, snake)) << e.name;
    EXPECT_TRUE(seen.insert(e.name).second) << "duplicate " << e.name;
    EXPECT_FALSE(e.help.empty()) << e.name;
    ++perPrefix[e.name.substr(0, e.name.find('.'))];
  }
  for (const char* prefix : {"world", "body", "sonar", "camera", "gripper", "gps", "imu",
                             "odometry", "cubes", "bus", "map", "coverage", "field"})
    EXPECT_GT(perPrefix[prefix], 0) << prefix;
  EXPECT_EQ(perPrefix.size(), 13u);
}

TEST(WorldParams, DefaultsAreTheSpecsSwarmathonValues) {
  // ../shared/spec/SWARMATHON.md, "The rover" and "Resource distributions".
  const WorldParams w;
  const double deg = kPi / 180.0;
  EXPECT_DOUBLE_EQ(w.tick, 0.1);  // 10 Hz control loop
  EXPECT_DOUBLE_EQ(w.body.length, 0.26);
  EXPECT_DOUBLE_EQ(w.body.width, 0.34);
  EXPECT_DOUBLE_EQ(w.body.wheelbase, 0.278);
  EXPECT_DOUBLE_EQ(w.body.maxSpeed, 0.46);
  EXPECT_DOUBLE_EQ(w.body.maxTurnRate, 3.3);
  EXPECT_DOUBLE_EQ(w.sonar.sideAngle, 25.0 * deg);
  EXPECT_DOUBLE_EQ(w.sonar.halfCone, 27.0 * deg);
  EXPECT_DOUBLE_EQ(w.sonar.minRange, 0.01);
  EXPECT_DOUBLE_EQ(w.sonar.maxRange, 3.0);
  EXPECT_DOUBLE_EQ(w.sonar.noiseSigma, 0.005);
  EXPECT_DOUBLE_EQ(w.sonar.rate, 5.0);
  EXPECT_DOUBLE_EQ(w.camera.horizontalFov, 58.0 * deg);
  EXPECT_DOUBLE_EQ(w.camera.nearRange, 0.11);
  EXPECT_DOUBLE_EQ(w.camera.farRange, 0.74);
  EXPECT_DOUBLE_EQ(w.camera.latency, 0.6);
  EXPECT_DOUBLE_EQ(w.gripper.closeTime, 1.5);
  EXPECT_DOUBLE_EQ(w.gripper.closeTime + w.gripper.liftTime, 2.0);
  EXPECT_GE(w.gripper.successProbability, 0.75);
  EXPECT_LE(w.gripper.successProbability, 0.90);
  EXPECT_DOUBLE_EQ(w.gps.rate, 5.0);
  EXPECT_GE(w.gps.noiseSigma, 0.4);
  EXPECT_LE(w.gps.noiseSigma, 0.5);
  EXPECT_DOUBLE_EQ(w.imu.rate, 10.0);
  EXPECT_DOUBLE_EQ(w.imu.yawNoiseSigma, 0.01);
  EXPECT_EQ(w.cubes.count, 256);
  EXPECT_DOUBLE_EQ(w.cubes.size, 0.05);
  EXPECT_DOUBLE_EQ(w.cubes.placementMargin, 0.6);
  EXPECT_DOUBLE_EQ(w.cubes.cubeClearance, 0.1);
  EXPECT_DOUBLE_EQ(w.cubes.roverClearance, 0.4);
  EXPECT_DOUBLE_EQ(w.cubes.zoneClearance, 0.5);
  EXPECT_DOUBLE_EQ(w.cubes.wallExclusion, 0.5);
  EXPECT_EQ(w.cubes.clusters, 4);
  EXPECT_DOUBLE_EQ(w.cubes.pilePitch, 0.1);
  EXPECT_DOUBLE_EQ(w.map.resolution, 0.1);  // issue 4: 0.1 m cells
  EXPECT_DOUBLE_EQ(w.coverage.resolution, 0.1);
}

TEST(WorldParams, EveryNumericFieldIsBoundAndItsDefaultIsInRange) {
  WorldParams w;
  ParameterTable t;
  w.describe(t, "");
  // 5 world + 13 body + 10 sonar + 20 camera + 5 gripper + 7 gps + 6 imu + 2 odometry
  // + 9 cubes + 2 bus + 8 map (resolution and the writer's 7) + 1 coverage + 3 field: a new
  // field must be bound too.
  EXPECT_EQ(t.entries().size(), 91u);
  for (const auto& e : t.entries()) {
    if (!isNumeric(e)) continue;
    EXPECT_LT(e.min, e.max) << e.name;
    EXPECT_GE(numericValue(e), e.min) << e.name;
    EXPECT_LE(numericValue(e), e.max) << e.name;
    EXPECT_LT(e.max, 1e299) << e.name << " has no upper bound";
  }
}

TEST(WorldParams, BindingsWriteThroughToTheirOwnField) {
  // Setting one parameter changes exactly one entry: no two names share a field.
  WorldParams w;
  ParameterTable t;
  w.describe(t, "");
  for (const auto& e : t.entries()) {
    if (!isNumeric(e)) continue;
    std::vector<std::string> before;
    for (const auto& o : t.entries()) before.push_back(t.get(o.name));
    const double target = std::holds_alternative<int*>(e.value)
                              ? std::floor(e.min + 1.0)
                              : e.min + 0.37 * (std::min(e.max, e.min + 4.0) - e.min);
    const std::string text = std::holds_alternative<int*>(e.value)
                                 ? std::to_string(static_cast<int>(target))
                                 : std::to_string(target);
    t.set(e.name, text);
    int changed = 0;
    for (std::size_t i = 0; i < t.entries().size(); ++i)
      changed += t.get(t.entries()[i].name) != before[i] ? 1 : 0;
    EXPECT_EQ(changed, 1) << e.name << " = " << text;
  }
}

TEST(WorldParams, RangesRejectNonsense) {
  WorldParams w;
  ParameterTable t;
  w.describe(t, "");
  EXPECT_THROW(t.set("gripper.success_probability", "1.2"), InputError);
  EXPECT_THROW(t.set("gripper.success_probability", "-0.1"), InputError);
  EXPECT_THROW(t.set("bus.loss_probability", "2"), InputError);
  EXPECT_THROW(t.set("sonar.rate", "0"), InputError);
  EXPECT_THROW(t.set("world.tick", "0"), InputError);
  EXPECT_THROW(t.set("sonar.noise_sigma", "-0.001"), InputError);
  EXPECT_THROW(t.set("cubes.count", "-1"), InputError);
  t.set("gripper.success_probability", "1");
  EXPECT_DOUBLE_EQ(w.gripper.successProbability, 1.0);
  t.set("world.push_cubes", "false");
  EXPECT_FALSE(w.pushCubes);
}

TEST(WorldParams, PrefixIsPrepended) {
  WorldParams w;
  ParameterTable t;
  w.describe(t, "a.");
  EXPECT_TRUE(t.has("a.world.tick"));
  EXPECT_TRUE(t.has("a.sonar.noise_sigma"));
  EXPECT_FALSE(t.has("world.tick"));
}

TEST(WorldParams, FootprintWidthIsTheMidRangeChord) {
  CameraParams c;
  const double mid = 0.5 * (0.11 + 0.74);
  EXPECT_NEAR(c.footprintWidth(), 2.0 * mid * std::tan(29.0 * kPi / 180.0), 1e-12);
  EXPECT_GT(c.footprintWidth(), 0.4);
  EXPECT_LT(c.footprintWidth(), 0.55);
  CameraParams wider = c;
  wider.horizontalFov = 90.0 * kPi / 180.0;
  EXPECT_NEAR(wider.footprintWidth(), 2.0 * mid, 1e-12);
  CameraParams farther = c;
  farther.farRange = 1.0;
  EXPECT_GT(farther.footprintWidth(), c.footprintWidth());
}

TEST(WorldParams, IdealProfileZeroesEveryNoiseAndKeepsTheRest) {
  WorldParams w;
  w.sonar.maxRange = 2.5;  // not a noise field: must survive
  w.tick = 0.05;
  ParameterTable table;
  w.describe(table);
  applyWorldProfile(table, "ideal");
  EXPECT_EQ(w.sonar.noiseSigma, 0.0);
  EXPECT_EQ(w.gps.noiseSigma, 0.0);
  EXPECT_EQ(w.gps.driftSigma, 0.0);
  EXPECT_EQ(w.imu.yawNoiseSigma, 0.0);
  EXPECT_EQ(w.imu.yawDriftRate, 0.0);
  EXPECT_EQ(w.odometry.linearNoise, 0.0);
  EXPECT_EQ(w.odometry.angularNoise, 0.0);
  EXPECT_EQ(w.gripper.successProbability, 1.0);
  EXPECT_EQ(w.sonar.maxRange, 2.5);
  EXPECT_EQ(w.tick, 0.05);

  applyWorldProfile(table, "swarmathon");
  const WorldParams defaults;
  EXPECT_EQ(w.sonar.noiseSigma, defaults.sonar.noiseSigma);
  EXPECT_EQ(w.gps.noiseSigma, defaults.gps.noiseSigma);
  EXPECT_EQ(w.gps.driftSigma, defaults.gps.driftSigma);
  EXPECT_EQ(w.imu.yawNoiseSigma, defaults.imu.yawNoiseSigma);
  EXPECT_EQ(w.imu.yawDriftRate, defaults.imu.yawDriftRate);
  EXPECT_EQ(w.odometry.linearNoise, defaults.odometry.linearNoise);
  EXPECT_EQ(w.odometry.angularNoise, defaults.odometry.angularNoise);
  EXPECT_EQ(w.gripper.successProbability, defaults.gripper.successProbability);
  EXPECT_GT(w.gps.noiseSigma, 0.0);
  EXPECT_EQ(w.sonar.maxRange, 2.5);
}

TEST(WorldParams, UnknownProfileListsTheKnownOnes) {
  WorldParams w;
  ParameterTable table;
  w.describe(table);
  try {
    applyWorldProfile(table, "noisy");
    FAIL() << "no exception";
  } catch (const UnknownNameError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("noisy"), std::string::npos);
    EXPECT_NE(msg.find("swarmathon"), std::string::npos);
    EXPECT_NE(msg.find("ideal"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarmplan
