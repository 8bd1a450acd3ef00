// resolveScenario: each level overrides the one before (preset -> profile -> file -> options
// -> --param), --param names are routed by prefix, and strategy parameters are checked against
// the strategy the same way for a single run and for a sweep.

#include <gtest/gtest.h>

#include "TempFolderTest.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"

namespace swarmplan {
namespace {

class ScenarioResolver : public testing::TempFolderTest {
 protected:
  const StrategyRegistry strategies_ = builtinStrategies();
  Scenario resolve(const std::string& source, const ScenarioOverrides& o = {}) {
    return resolveScenario(readScenarioSource(source), o, &strategies_);
  }
};

TEST_F(ScenarioResolver, EachLevelOverridesTheOneBefore) {
  // The file: profile ideal (level 2), then its own value for one noise figure (level 3).
  const std::string file = write("s.yaml",
                                 "preset: swarmathon-final\nprofile: ideal\nrovers: 4\n"
                                 "params:\n  gps:\n    noise_sigma: 0.2\n");
  const Scenario fromFile = resolve(file);
  EXPECT_EQ(fromFile.profile, "ideal");
  EXPECT_EQ(fromFile.world.sonar.noiseSigma, 0.0);  // the profile
  EXPECT_EQ(fromFile.world.gps.noiseSigma, 0.2);    // the file beats the profile
  EXPECT_EQ(fromFile.rovers, 4);                    // the file beats the preset (6)

  // The command line's profile replaces the file's at level 2: the file's values still win.
  ScenarioOverrides o;
  o.profile = "swarmathon";
  o.rovers = 5;
  o.params = {"gps.noise_sigma=0.3", "rovers=7"};
  const Scenario cli = resolve(file, o);
  EXPECT_EQ(cli.profile, "swarmathon");
  EXPECT_EQ(cli.world.sonar.noiseSigma, WorldParams{}.sonar.noiseSigma);
  EXPECT_EQ(cli.world.gps.noiseSigma, 0.3);  // --param beats the file
  EXPECT_EQ(cli.rovers, 7);                  // --param beats --rovers
}

TEST_F(ScenarioResolver, ParamsAreRoutedByPrefix) {
  double driverRate = 10.0;
  ParameterTable driver;
  driver.add("driver.rate", &driverRate, "Hz", "control rate", 1.0, 100.0);
  ScenarioOverrides o;
  o.strategy = "random-walk";
  o.params = {"driver.rate=20", "strategy.step_length=0.7", "drive.cruise_speed=0.3"};
  o.routes = {{"driver.", &driver}};
  const Scenario s = resolve("swarmathon-prelim", o);
  EXPECT_EQ(driverRate, 20.0);
  EXPECT_EQ(s.behaviour.drive.cruiseSpeed, 0.3);
  ASSERT_EQ(s.strategyParams.size(), 1u);
  EXPECT_EQ(s.strategyParams[0].first, "strategy.step_length");
  // Without a strategy registry (the simulator on ROS) strategy parameters are refused.
  EXPECT_THROW((void)resolveScenario(readScenarioSource("swarmathon-prelim"), o), InputError);
}

TEST_F(ScenarioResolver, AStrategyParameterTheStrategyLacksIsRefusedOrLeftToItsOwner) {
  const std::string file = write("p.yaml", "strategy: ddsa\nparams:\n  strategy:\n    gap: 0.5\n");
  EXPECT_EQ(resolve(file).strategyParams.size(), 1u);
  ScenarioOverrides other;
  other.strategy = "random-walk";  // has no strategy.gap
  EXPECT_THROW((void)resolve(file, other), UnknownNameError);
  other.skipOtherStrategiesParams = true;  // a sweep: the gap is ddsa's, not this run's
  EXPECT_TRUE(resolve(file, other).strategyParams.empty());
  ScenarioOverrides bad;
  bad.params = {"strategy.gap=0"};  // out of ddsa's range
  EXPECT_THROW((void)resolve(file, bad), InputError);
}

TEST_F(ScenarioResolver, ARunsParametersNeverChangeTheRegistry) {
  ScenarioOverrides o;
  o.strategy = "random-walk";
  o.params = {"strategy.step_length=0.7"};
  const Scenario s = resolve("swarmathon-prelim", o);
  const StrategyEntry& entry = strategies_.get("random-walk");
  ParameterTable run, defaults;
  const auto runValues = entry.parameters(s.strategyParams);
  const auto defaultValues = entry.defaults();
  runValues->describe(run, "strategy.");
  defaultValues->describe(defaults, "strategy.");
  EXPECT_EQ(run.get("strategy.step_length"), "0.7");
  EXPECT_EQ(defaults.get("strategy.step_length"), "0.5");
}

TEST(WorldProfiles, AreNamedSetsOfParameterValuesWithTheirSources) {
  const std::vector<WorldProfile> profiles = worldProfiles();
  ASSERT_GE(profiles.size(), 2u);
  for (const WorldProfile& p : profiles) {
    EXPECT_FALSE(p.source.empty()) << p.name;
    Scenario s;
    ParameterTable table;
    s.describe(table);
    for (const ProfileValue& v : p.values) EXPECT_NO_THROW(table.set(v.name, v.value)) << v.name;
  }
  Scenario ideal;
  applyWorldProfile(ideal, "ideal");
  EXPECT_EQ(ideal.profile, "ideal");
  EXPECT_EQ(ideal.world.gripper.successProbability, 1.0);
  EXPECT_THROW((void)worldProfile("loud"), UnknownNameError);
}

}  // namespace
}  // namespace swarmplan
