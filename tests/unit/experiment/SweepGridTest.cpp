// The grid of a sweep: list parsing, expansion into canonical order, validation of every name
// and parameter before anything runs, and the scenario each run is built from.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "TempFolderTest.hpp"
#include "swarmplan/experiment/SweepGrid.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::experiment {
namespace {

SweepSpec smallSpec() {
  SweepSpec spec;
  spec.scenarios = {"swarmathon-prelim"};
  spec.strategies = {"random-walk", "ddsa"};
  spec.distributions = {"uniform", "power-law"};
  spec.seeds = {3, 1, 2};
  spec.minutes = 1.0;
  return spec;
}

TEST(SeedList, RangesAndItems) {
  EXPECT_EQ(parseSeedList("1-3"), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(parseSeedList("7,1-2,10"), (std::vector<std::uint64_t>{7, 1, 2, 10}));
  EXPECT_EQ(parseSeedList("0"), (std::vector<std::uint64_t>{0}));
  EXPECT_EQ(parseSeedList("18446744073709551615").front(), 18446744073709551615ull);
  for (const char* bad : {"", "1,,2", "3-1", "a", "-1", "1-", "1-2-3", "2,1-3", "1.5"})
    EXPECT_THROW((void)parseSeedList(bad), InputError) << bad;
}

TEST(NameAndRoverLists, ParsedInOrderWithoutRepeats) {
  EXPECT_EQ(parseNameList("b,a,b", "--x"), (std::vector<std::string>{"b", "a"}));
  EXPECT_THROW((void)parseNameList("a,", "--x"), InputError);
  EXPECT_EQ(parseRoversList("6,3"), (std::vector<int>{6, 3}));
  EXPECT_THROW((void)parseRoversList("0"), InputError);
  EXPECT_THROW((void)parseRoversList("3,x"), InputError);
}

TEST(SweepPlan, ExpandsEveryCombinationInCanonicalOrder) {
  const SweepPlan plan = SweepPlan::create(smallSpec());
  const auto& runs = plan.runs();
  ASSERT_EQ(runs.size(), 2u * 2u * 3u);
  EXPECT_TRUE(std::is_sorted(runs.begin(), runs.end()));
  std::set<RunKey> unique(runs.begin(), runs.end());
  EXPECT_EQ(unique.size(), runs.size());
  // The scenario's own swarm size (3) when --rovers is not given; --minutes for every run.
  for (const RunKey& k : runs) {
    EXPECT_EQ(k.rovers, 3);
    EXPECT_EQ(k.minutes, 1.0);
  }
  EXPECT_EQ(runs.front().strategy, "ddsa");  // names by byte: ddsa < random-walk
  EXPECT_EQ(runs.front().seed, 1u);
}

TEST(SweepPlan, RoversAndDefaultMinutesComeFromTheScenario) {
  SweepSpec spec = smallSpec();
  spec.minutes.reset();
  spec.rovers = {6, 3};
  spec.scenarios = {"swarmathon-prelim", "swarmathon-final"};
  const SweepPlan plan = SweepPlan::create(spec);
  EXPECT_EQ(plan.runs().size(), 2u * 2u * 2u * 2u * 3u);
  for (const RunKey& k : plan.runs()) EXPECT_EQ(k.minutes, 30.0);
}

TEST(SweepPlan, WithoutProfilesOrBehavioursEachScenarioKeepsItsOwn) {
  const SweepPlan plan = SweepPlan::create(smallSpec());
  for (const RunKey& k : plan.runs()) {
    EXPECT_EQ(k.profile, "swarmathon");  // the preset's default
    EXPECT_EQ(k.behaviour, "swarmplan");
  }
}

using SweepFileTest = swarmplan::testing::TempFolderTest;

TEST_F(SweepFileTest, AScenarioFilesProfileAndBehaviourAreItsKeysUnlessSwept) {
  const std::string file = write("gz.yaml",
                                 "preset: swarmathon-prelim\nprofile: gazebo\n"
                                 "params:\n  behaviour: base-code\n");
  SweepSpec spec = smallSpec();
  spec.scenarios = {file, "swarmathon-prelim"};
  const SweepPlan own = SweepPlan::create(spec);
  ASSERT_EQ(own.runs().size(), 2u * smallSpec().strategies.size() * 2u * 3u);
  for (const RunKey& k : own.runs()) {
    const bool isFile = k.scenario == file;
    EXPECT_EQ(k.profile, isFile ? "gazebo" : "swarmathon");
    EXPECT_EQ(k.behaviour, isFile ? "base-code" : "swarmplan");
    const Scenario s = own.scenarioFor(k);
    EXPECT_EQ(s.profile, k.profile);
    EXPECT_EQ(s.controller, k.behaviour);
  }
  // Swept, the axes replace the file's own for every scenario.
  spec.profiles = {"ideal"};
  spec.behaviours = {"swarmplan"};
  const SweepPlan swept = SweepPlan::create(spec);
  for (const RunKey& k : swept.runs()) {
    EXPECT_EQ(k.profile, "ideal");
    EXPECT_EQ(k.behaviour, "swarmplan");
  }
}

TEST(SweepPlan, ExpandsProfilesAndBehavioursAsAxesOfTheGrid) {
  SweepSpec spec = smallSpec();
  spec.profiles = {"swarmathon", "ideal"};
  spec.behaviours = {"base-code", "swarmplan"};
  const SweepPlan plan = SweepPlan::create(spec);
  const auto& runs = plan.runs();
  ASSERT_EQ(runs.size(), 2u * 2u * 2u * 2u * 3u);
  EXPECT_TRUE(std::is_sorted(runs.begin(), runs.end()));
  EXPECT_EQ(std::set<RunKey>(runs.begin(), runs.end()).size(), runs.size());
  std::set<std::pair<std::string, std::string>> pairs;
  for (const RunKey& k : runs) {
    pairs.insert({k.profile, k.behaviour});
    const Scenario s = plan.scenarioFor(k);
    EXPECT_EQ(s.profile, k.profile);
    EXPECT_EQ(s.controller, k.behaviour);
    Scenario copy = s;
    ParameterTable table;
    copy.describe(table);
    // The profile's values reach the run: ideal has no GPS noise, swarmathon has.
    EXPECT_EQ(table.get("gps.noise_sigma") == "0", k.profile == "ideal") << k.profile;
  }
  EXPECT_EQ(pairs.size(), 4u);
  // Canonical order: profile, then behaviour, before the strategy.
  EXPECT_EQ(runs.front().profile, "ideal");
  EXPECT_EQ(runs.front().behaviour, "base-code");
  EXPECT_EQ(runs.front().strategy, "ddsa");
  EXPECT_EQ(runs.back().profile, "swarmathon");
  EXPECT_EQ(runs.back().behaviour, "swarmplan");
  EXPECT_EQ(runs.back().strategy, "random-walk");
}

TEST(RunKeyOrder, ScenarioThenProfileThenBehaviourThenStrategy) {
  const RunKey a{"s", "ideal", "swarmplan", "zz", "uniform", 3, 1.0, "", 9};
  const RunKey b{"s", "swarmathon", "base-code", "aa", "uniform", 3, 1.0, "", 1};
  const RunKey c{"s", "swarmathon", "swarmplan", "aa", "uniform", 3, 1.0, "", 1};
  const RunKey d{"t", "ideal", "base-code", "aa", "uniform", 3, 1.0, "", 1};
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  EXPECT_LT(c, d);
  RunKey e = c;
  e.profile = "ideal";
  EXPECT_NE(e, c);
}

TEST(SweepPlan, UnknownProfilesAndBehavioursAreRefusedNamingTheOption) {
  auto message = [](auto change) {
    SweepSpec spec = smallSpec();
    change(spec);
    try {
      (void)SweepPlan::create(spec);
    } catch (const UnknownNameError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string profile = message([](SweepSpec& s) { s.profiles = {"ideal", "gazeb"}; });
  EXPECT_NE(profile.find("--profiles"), std::string::npos) << profile;
  EXPECT_NE(profile.find("gazeb"), std::string::npos) << profile;
  const std::string behaviour = message([](SweepSpec& s) { s.behaviours = {"basecode"}; });
  EXPECT_NE(behaviour.find("--behaviours 'basecode'"), std::string::npos) << behaviour;
  EXPECT_NE(behaviour.find("base-code"), std::string::npos) << behaviour;  // the known ones
}

TEST(SweepPlan, RejectsBadNamesAndParametersBeforeRunning) {
  auto fails = [](auto change) {
    SweepSpec spec = smallSpec();
    change(spec);
    EXPECT_THROW((void)SweepPlan::create(spec), InputError);
  };
  fails([](SweepSpec& s) { s.strategies = {"random-walk", "no-such"}; });
  fails([](SweepSpec& s) { s.distributions = {"gaussian"}; });
  fails([](SweepSpec& s) { s.scenarios = {"no-such-scenario"}; });
  fails([](SweepSpec& s) { s.params = {"gps.noise_sigma=-5"}; });
  fails([](SweepSpec& s) { s.params = {"no.such=1"}; });
  fails([](SweepSpec& s) { s.params = {"strategy.no_such=1"}; });
  fails([](SweepSpec& s) { s.params = {"rovers=4"}; });
  fails([](SweepSpec& s) { s.params = {"behaviour=base-code"}; });  // the key's: --behaviours
  fails([](SweepSpec& s) { s.params = {"novalue"}; });
  fails([](SweepSpec& s) { s.minutes = 0.0; });
  fails([](SweepSpec& s) { s.seeds.clear(); });
}

TEST(SweepPlan, ScenarioForAppliesTheKeyAndTheParameters) {
  SweepSpec spec = smallSpec();
  spec.params = {"gps.noise_sigma=0.25", "strategy.step_length=0.7"};
  const SweepPlan plan = SweepPlan::create(spec);
  for (const RunKey& k : plan.runs()) {
    Scenario s = plan.scenarioFor(k);
    EXPECT_EQ(s.strategy, k.strategy);
    EXPECT_EQ(s.distribution, k.distribution);
    EXPECT_EQ(s.seed, k.seed);
    EXPECT_EQ(s.minutes, 1.0);
    EXPECT_EQ(k.params, "gps.noise_sigma=0.25 strategy.step_length=0.7");
    ParameterTable table;
    s.describe(table);
    EXPECT_EQ(table.get("gps.noise_sigma"), "0.25");
    // step_length is random-walk's; ddsa does not get it.
    const bool hasStep =
        std::any_of(s.strategyParams.begin(), s.strategyParams.end(),
                    [](const auto& p) { return p.first == "strategy.step_length"; });
    EXPECT_EQ(hasStep, k.strategy == "random-walk") << k.strategy;
  }
}

}  // namespace
}  // namespace swarmplan::experiment
