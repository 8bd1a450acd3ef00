// runSweep on a small grid of short rounds: the rows do not depend on the number of worker
// threads, a resumed sweep runs only what is missing and ends with the same rows, and the
// rows are the outcome of runSimulation itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TempFolderTest.hpp"
#include "swarmplan/experiment/RunPool.hpp"
#include "swarmplan/experiment/Sweep.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan::experiment {
namespace {

using SweepTest = swarmplan::testing::TempFolderTest;

SweepSpec smallSpec() {
  SweepSpec spec;
  spec.scenarios = {"swarmathon-prelim"};
  spec.strategies = {"random-walk", "ddsa"};
  spec.distributions = {"uniform", "clustered"};
  spec.seeds = {1, 2, 3};
  spec.minutes = 1.5;
  return spec;
}

SweepPlan smallPlan() {
  return SweepPlan::create(smallSpec());
}

// Every column but wall_seconds.
std::vector<std::string> outcomes(const std::vector<RunRecord>& records) {
  std::vector<std::string> rows;
  for (RunRecord r : records) {
    r.wallSeconds = 0.0;
    rows.push_back(formatRow(r));
  }
  return rows;
}

SweepReport sweep(const SweepPlan& plan, const std::filesystem::path& out, int jobs) {
  auto cluster = Cluster::single();
  SweepOptions options;
  options.out = out;
  options.jobs = jobs;
  return runSweep(plan, options, *cluster, nullptr);
}

TEST_F(SweepTest, OneAndTwoJobsGiveTheSameRows) {
  const SweepPlan plan = smallPlan();
  const SweepReport one = sweep(plan, dir_ / "one", 1);
  const SweepReport two = sweep(plan, dir_ / "two", 2);
  ASSERT_EQ(one.records.size(), plan.runs().size());
  EXPECT_EQ(one.ran, plan.runs().size());
  EXPECT_EQ(outcomes(one.records), outcomes(two.records));
  // The file holds the same rows, in canonical order.
  const RunsCsvContents file = readRunsCsv(dir_ / "two" / "runs.csv");
  EXPECT_EQ(outcomes(file.records), outcomes(two.records));
  for (std::size_t i = 0; i < plan.runs().size(); ++i)
    EXPECT_EQ(file.records[i].key, plan.runs()[i]);
}

TEST_F(SweepTest, RowsAreTheOutcomeOfTheRun) {
  const SweepPlan plan = smallPlan();
  const RunKey& key = plan.runs().at(4);
  const RunRecord r = executeRun(plan, key, builtinStrategies());
  RunOptions options;
  options.recordTrace = false;
  options.recordTracks = false;
  const RunResult run = runSimulation(plan.scenarioFor(key), builtinStrategies(), options);
  EXPECT_EQ(r.collected, run.collected);
  EXPECT_EQ(r.cubesTotal, run.cubesTotal);
  EXPECT_EQ(r.contactsWall, run.contacts.wall);
  int pickups = 0;
  for (const RoverStats& s : run.roverStats) pickups += s.pickups;
  EXPECT_EQ(r.pickups, pickups);
  ASSERT_EQ(r.collectedByMinute.size(), 1u);  // 1.5 minutes: one whole minute
  EXPECT_LE(r.collectedByMinute[0], r.collected);
  EXPECT_EQ(r.simSeconds, 90.0);
}

TEST_F(SweepTest, AnInterruptedSweepResumesWithoutLossesOrDuplicates) {
  const SweepPlan plan = smallPlan();
  const SweepReport full = sweep(plan, dir_ / "full", 2);

  // The state a kill leaves: the header, some rows, and half a row.
  const std::filesystem::path out = dir_ / "cut";
  std::filesystem::create_directories(out);
  const std::string text = readTextFile((dir_ / "full" / "runs.csv").string());
  std::size_t cut = 0;
  for (int lines = 0; lines < 6; ++lines) cut = text.find('\n', cut) + 1;  // header + 5 rows
  const std::size_t torn = text.find('\n', cut);
  writeFileAtomic((out / "runs.csv").string(), text.substr(0, cut + (torn - cut) / 2));

  const SweepReport resumed = sweep(plan, out, 2);
  EXPECT_TRUE(resumed.droppedTornLine);
  EXPECT_EQ(resumed.skipped, 5u);
  EXPECT_EQ(resumed.ran, plan.runs().size() - 5);
  EXPECT_EQ(outcomes(resumed.records), outcomes(full.records));
  const RunsCsvContents file = readRunsCsv(out / "runs.csv");
  EXPECT_EQ(file.duplicates, 0);
  EXPECT_FALSE(file.tornLine);
  EXPECT_EQ(outcomes(file.records), outcomes(full.records));

  // A third run finds everything done.
  const SweepReport again = sweep(plan, out, 2);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.records.size(), plan.runs().size());
}

TEST_F(SweepTest, TheScenariosOwnProfileAndBehaviourGiveTodaysRows) {
  // Naming the scenario's own profile and behaviour changes nothing: same keys, same rows.
  SweepSpec spec = smallSpec();
  spec.seeds = {1};
  const SweepReport own = sweep(SweepPlan::create(spec), dir_ / "own", 2);
  spec.profiles = {"swarmathon"};
  spec.behaviours = {"swarmplan"};
  const SweepReport named = sweep(SweepPlan::create(spec), dir_ / "named", 2);
  EXPECT_EQ(outcomes(own.records), outcomes(named.records));
}

TEST_F(SweepTest, AResumedSweepKeepsProfilesApart) {
  SweepSpec spec = smallSpec();
  spec.seeds = {1, 2};
  spec.profiles = {"swarmathon"};
  const std::filesystem::path out = dir_ / "grow";
  const SweepReport first = sweep(SweepPlan::create(spec), out, 2);

  // Adding a profile runs only its runs; the swarmathon rows are kept, not taken for ideal's.
  spec.profiles = {"ideal", "swarmathon"};
  const SweepPlan both = SweepPlan::create(spec);
  const SweepReport grown = sweep(both, out, 2);
  EXPECT_EQ(grown.skipped, first.records.size());
  EXPECT_EQ(grown.ran, first.records.size());
  ASSERT_EQ(grown.records.size(), both.runs().size());

  spec.profiles = {"ideal"};
  const SweepReport ideal = sweep(SweepPlan::create(spec), dir_ / "ideal", 2);
  std::vector<RunRecord> idealRows, swarmathonRows;
  for (const RunRecord& r : grown.records)
    (r.key.profile == "ideal" ? idealRows : swarmathonRows).push_back(r);
  EXPECT_EQ(outcomes(idealRows), outcomes(ideal.records));
  EXPECT_EQ(outcomes(swarmathonRows), outcomes(first.records));
  // The two profiles really give other outcomes (else this test could not tell them apart).
  bool differ = false;
  for (std::size_t i = 0; i < idealRows.size(); ++i)
    differ = differ || idealRows[i].distance != swarmathonRows[i].distance;
  EXPECT_TRUE(differ);
}

TEST_F(SweepTest, AnOutputThatIsAFileIsRefused) {
  write("taken", "x");
  EXPECT_THROW((void)sweep(smallPlan(), dir_ / "taken", 1), SweepSetupError);
  write("bad/runs.csv", "");
  std::filesystem::create_directories(dir_ / "bad");
  write("bad/runs.csv", "not,our,header\n");
  EXPECT_THROW((void)sweep(smallPlan(), dir_ / "bad", 1), SweepSetupError);
}

}  // namespace
}  // namespace swarmplan::experiment
