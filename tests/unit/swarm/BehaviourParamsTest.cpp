#include <gtest/gtest.h>

#include <set>
#include <string>
#include <variant>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"

using namespace swarmplan;

namespace {
bool startsWithAny(const std::string& name) {
  for (const char* p :
       {"drive.", "pickup.", "dropoff.", "avoidance.", "localisation.", "path.", "calibration."})
    if (name.rfind(p, 0) == 0) return true;
  return false;
}
bool isSnakeCase(const std::string& name) {
  for (char c : name)
    if (!(std::islower(static_cast<unsigned char>(c)) ||
          std::isdigit(static_cast<unsigned char>(c)) || c == '_' || c == '.'))
      return false;
  return true;
}
}  // namespace

TEST(BehaviourParams, NamesArePrefixedSnakeCaseUniqueAndDocumented) {
  BehaviourParams params;
  ParameterTable t;
  params.describe(t, "");
  ASSERT_GE(t.entries().size(), 30u);
  std::set<std::string> names;
  for (const auto& e : t.entries()) {
    EXPECT_TRUE(startsWithAny(e.name)) << e.name;
    EXPECT_TRUE(isSnakeCase(e.name)) << e.name;
    EXPECT_TRUE(names.insert(e.name).second) << "duplicate " << e.name;
    EXPECT_FALSE(e.help.empty()) << e.name;
    EXPECT_LT(e.min, e.max) << e.name;
    // Every default lies inside its own accepted range.
    double v = 0.0;
    if (auto* d = std::get_if<double*>(&e.value)) v = **d;
    if (auto* i = std::get_if<int*>(&e.value)) v = **i;
    EXPECT_GE(v, e.min) << e.name;
    EXPECT_LE(v, e.max) << e.name;
  }
  for (const char* n :
       {"drive.cruise_speed", "drive.heading_tolerance", "pickup.give_up_time",
        "pickup.max_retries", "dropoff.spiral_growth", "avoidance.trigger_range",
        "localisation.reanchor_distance", "localisation.gps_average_count", "path.planner",
        "path.clearance", "path.work_budget", "calibration.duration"})
    EXPECT_TRUE(t.has(n)) << n;
  EXPECT_EQ(t.entries().front().unit, "m/s");
}

TEST(BehaviourParams, SpecDefaults) {
  const BehaviourParams p;
  EXPECT_DOUBLE_EQ(p.drive.cruiseSpeed, 0.35);
  EXPECT_DOUBLE_EQ(p.drive.headingTolerance, 0.05);
  EXPECT_DOUBLE_EQ(p.drive.reTurnThreshold, kPi / 2);
  EXPECT_DOUBLE_EQ(p.drive.waypointTolerance, 0.15);
  EXPECT_DOUBLE_EQ(p.pickup.giveUpTime, 4.8);
  EXPECT_DOUBLE_EQ(p.dropoff.spiralStepAngle, kPi / 4);
  EXPECT_DOUBLE_EQ(p.dropoff.spiralGrowth, 0.0625);
  // Not the base code's 0.8 m: crowds of rovers spent most of a round avoiding each other at
  // that range (docs/BEHAVIOUR.md).
  EXPECT_DOUBLE_EQ(p.avoidance.triggerRange, 0.5);
  EXPECT_DOUBLE_EQ(p.localisation.reanchorDistance, 0.5);
}

TEST(BehaviourParams, EveryValueRoundTripsThroughTheTable) {
  BehaviourParams params;
  ParameterTable t;
  params.describe(t, "rover.");
  for (const auto& e : t.entries()) {
    ASSERT_EQ(e.name.rfind("rover.", 0), 0u) << e.name;
    const std::string before = t.get(e.name);
    // A value strictly inside the range, different from the default where possible.
    std::string text;
    if (std::holds_alternative<bool*>(e.value)) {
      text = before == "true" ? "false" : "true";
    } else if (std::holds_alternative<int*>(e.value)) {
      text = std::to_string(static_cast<int>(e.min) + 1);
    } else {
      const double v = e.min + 0.37 * (std::min(e.max, e.min + 10.0) - e.min);
      t.set(e.name, std::to_string(v));
      const double got = std::stod(t.get(e.name));
      EXPECT_NEAR(got, v, 1e-6 * std::max(1.0, std::abs(v))) << e.name;
      t.set(e.name, before);
      EXPECT_EQ(t.get(e.name), before) << e.name;
      continue;
    }
    t.set(e.name, text);
    EXPECT_EQ(t.get(e.name), text) << e.name;
    t.set(e.name, before);
    EXPECT_EQ(t.get(e.name), before) << e.name;
  }
  // Writes land in the struct.
  t.set("rover.drive.cruise_speed", "0.25");
  EXPECT_DOUBLE_EQ(params.drive.cruiseSpeed, 0.25);
  t.set("rover.pickup.max_retries", "5");
  EXPECT_EQ(params.pickup.maxRetries, 5);
}

TEST(BehaviourParams, OutOfRangeAndMalformedValuesAreRejected) {
  BehaviourParams params;
  ParameterTable t;
  params.describe(t, "");
  EXPECT_THROW(t.set("drive.cruise_speed", "-1"), InputError);
  EXPECT_THROW(t.set("drive.cruise_speed", "fast"), InputError);
  EXPECT_THROW(t.set("localisation.imu_weight", "1.5"), InputError);
  EXPECT_THROW(t.set("pickup.max_retries", "-1"), InputError);
  EXPECT_THROW(t.set("drive.no_such_thing", "1"), UnknownNameError);
  EXPECT_DOUBLE_EQ(params.drive.cruiseSpeed, 0.35);
}
