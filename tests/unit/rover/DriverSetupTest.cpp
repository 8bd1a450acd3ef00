#include "DriverSetup.hpp"

#include <gtest/gtest.h>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::ros1 {
namespace {

TEST(DriverSetup, RoverNamesSplitInOrder) {
  const std::vector<std::string> names = parseRoverNames("achilles,aeneas,ajax", "--rovers");
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[0], "achilles");
  EXPECT_EQ(names[2], "ajax");
}

TEST(DriverSetup, BadRoverListsAreRefused) {
  EXPECT_THROW((void)parseRoverNames("", "--rovers"), InputError);
  EXPECT_THROW((void)parseRoverNames("a,,b", "--rovers"), InputError);
  EXPECT_THROW((void)parseRoverNames("a,b,", "--rovers"), InputError);
  EXPECT_THROW((void)parseRoverNames("a,b,a", "--rovers"), InputError);
}

ScenarioOverrides withParams(std::vector<std::string> params) {
  ScenarioOverrides o;
  o.params = std::move(params);
  return o;
}

TEST(DriverSetup, ParametersGoToTheirGroup) {
  const StrategyRegistry strategies = builtinStrategies();
  ScenarioOverrides o = withParams({"driver.odometry_timeout=0.8", "driver.master_check_period=2",
                                    "driver.clock_timeout=2.5", "swarmie.skid_max=100",
                                    "drive.cruise_speed=0.3", "strategy.step_length=0.7"});
  o.strategy = "random-walk";
  const DriverSettings s = resolveDriverSettings("swarmathon-prelim", o, &strategies);
  EXPECT_EQ(s.driver.odometryTimeout, 0.8);
  EXPECT_EQ(s.driver.masterCheckPeriod, 2.0);
  EXPECT_EQ(s.driver.clockTimeout, 2.5);
  EXPECT_EQ(s.swarmie.skidMax, 100.0);
  EXPECT_EQ(s.scenario.behaviour.drive.cruiseSpeed, 0.3);
  ParameterTable t;
  const auto values = strategies.get("random-walk").parameters(s.scenario.strategyParams);
  values->describe(t, "strategy.");
  EXPECT_EQ(t.get("strategy.step_length"), "0.7");
}

TEST(DriverSetup, BadParametersNameThemselves) {
  auto resolve = [](std::vector<std::string> params) {
    (void)resolveDriverSettings("swarmathon-prelim", withParams(std::move(params)), nullptr);
  };
  EXPECT_THROW(resolve({"driver.no_such=1"}), InputError);
  EXPECT_THROW(resolve({"driver.odometry_timeout=-1"}), InputError);
  EXPECT_THROW(resolve({"driver.master_check_period=0"}),
               InputError);  // would poll the master flat out
  EXPECT_THROW(resolve({"driver.clock_timeout=0.05"}),
               InputError);  // shorter than the gap between two /clock messages
  EXPECT_THROW(resolve({"strategy.step_length=0.5"}), InputError);
  EXPECT_THROW(resolve({"noequals"}), InputError);
  try {
    resolve({"driver.rate=abc"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("driver.rate=abc"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarmplan::ros1
