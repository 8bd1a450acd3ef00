// runs.csv: rows read back as written, a torn last line is dropped, duplicates are dropped,
// a file of another format is refused, and the rewrite is in canonical order.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TempFolderTest.hpp"
#include "swarmplan/experiment/RunsCsv.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"

namespace swarmplan::experiment {
namespace {

RunRecord record(std::uint64_t seed, const std::string& strategy = "ddsa") {
  RunRecord r;
  r.key = {
      "swarmathon-prelim", "swarmathon", "swarmplan", strategy, "power-law", 3, 30.0, "", seed};
  r.simSeconds = 1800.0;
  r.cubesTotal = 256;
  r.collected = static_cast<int>(100 + seed);
  r.coverage = 0.1 + 1.0 / 3.0;  // not exactly representable in few digits
  r.pickups = 120;
  r.failedGrabs = 17;
  r.dropoffs = 110;
  r.distance = 1234.5678901234;
  r.contactsWall = 4;
  r.contactsRover = 2;
  r.contactsRock = 0;
  for (int m = 1; m <= 30; ++m) r.collectedByMinute.push_back(m * 3);
  r.wallSeconds = 0.25;
  return r;
}

using RunsCsvTest = swarmplan::testing::TempFolderTest;

TEST(RunsCsvRow, ReadsBackAsWritten) {
  RunRecord r = record(7);
  r.key.scenario = "my, \"odd\" scenario.yaml";  // needs quoting
  r.key.params = "gps.noise_sigma=0.3 strategy.gap=0.5";
  const std::string line = formatRow(r);
  const RunRecord back = parseRow(line, "test");
  EXPECT_EQ(back.key, r.key);
  EXPECT_EQ(back.coverage, r.coverage);  // bit for bit
  EXPECT_EQ(back.distance, r.distance);
  EXPECT_EQ(back.collectedByMinute, r.collectedByMinute);
  EXPECT_EQ(back.collectedAtMinute(20), 60);
  EXPECT_EQ(back.collectedAtMinute(31), -1);
  EXPECT_EQ(formatRow(back), line);
}

TEST(RunsCsvRow, ProfileAndBehaviourAreKeyColumnsAfterTheScenario) {
  EXPECT_EQ(runsCsvHeader().rfind("scenario,profile,behaviour,strategy,", 0), 0u)
      << runsCsvHeader();
  EXPECT_EQ(runsCsvHeader().find("noise"), std::string::npos);  // the profile column replaced it
  RunRecord r = record(4);
  r.key.profile = "gazebo";
  r.key.behaviour = "base-code";
  const std::string line = formatRow(r);
  EXPECT_EQ(line.rfind("swarmathon-prelim,gazebo,base-code,ddsa,", 0), 0u) << line;
  const RunRecord back = parseRow(line, "test");
  EXPECT_EQ(back.key.profile, "gazebo");
  EXPECT_EQ(back.key.behaviour, "base-code");
  EXPECT_EQ(back.key, r.key);
  RunRecord other = back;
  other.key.profile = "ideal";
  EXPECT_NE(other.key, back.key);  // a resumed sweep tells them apart
}

TEST(RunsCsvRow, ShortRoundsLeaveTheLaterMinuteColumnsEmpty) {
  RunRecord r = record(1);
  r.collectedByMinute.resize(12);
  const std::string line = formatRow(r);
  EXPECT_NE(line.find(",30,,,"), std::string::npos) << line;  // 10 min = 30; 20 and 30 empty
}

TEST(RunsCsvRow, MalformedRowsNameWhereTheyAre) {
  try {
    (void)parseRow("a,b,c", "runs.csv line 3");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs.csv line 3"), std::string::npos);
  }
  std::string line = formatRow(record(1));
  line.replace(line.find(",256,"), 5, ",2x6,");
  EXPECT_THROW((void)parseRow(line, "x"), InputError);
}

TEST_F(RunsCsvTest, TornLastLineIsDroppedAndDuplicatesKeptOnce) {
  const auto path = dir_ / "runs.csv";
  const std::string full = formatRow(record(2));
  write("runs.csv", runsCsvHeader() + "\n" + formatRow(record(1)) + "\n" + full + "\n" +
                        formatRow(record(1)) + "\n" + full.substr(0, full.size() / 2));
  const RunsCsvContents c = readRunsCsv(path);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_TRUE(c.tornLine);
  EXPECT_EQ(c.duplicates, 1);
  EXPECT_EQ(c.records[0].key.seed, 1u);
  EXPECT_EQ(c.records[1].key.seed, 2u);
}

TEST_F(RunsCsvTest, MissingFileIsEmptyAndForeignHeaderIsRefused) {
  EXPECT_TRUE(readRunsCsv(dir_ / "none.csv").records.empty());
  write("other.csv", "a,b,c\n1,2,3\n");
  EXPECT_THROW((void)readRunsCsv(dir_ / "other.csv"), InputError);
  // A torn header (the sweep was killed while creating the file) is no error.
  write("torn.csv", runsCsvHeader().substr(0, 20));
  const RunsCsvContents c = readRunsCsv(dir_ / "torn.csv");
  EXPECT_TRUE(c.records.empty());
  EXPECT_TRUE(c.tornLine);
}

TEST_F(RunsCsvTest, AppenderWritesTheHeaderOnceAndRewriteSorts) {
  const auto path = dir_ / "runs.csv";
  {
    RunsCsvAppender a(path);
    a.append(record(3));
    a.append(record(1, "smss"));
  }
  {
    RunsCsvAppender a(path);  // a resumed sweep
    a.append(record(2));
  }
  RunsCsvContents c = readRunsCsv(path);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_FALSE(c.tornLine);
  writeRunsCsv(path, c.records);
  c = readRunsCsv(path);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_EQ(c.records[0].key.seed, 2u);  // ddsa 2, ddsa 3, smss 1
  EXPECT_EQ(c.records[1].key.seed, 3u);
  EXPECT_EQ(c.records[2].key.strategy, "smss");
}

TEST_F(RunsCsvTest, RewriteSortsByProfileAndBehaviourBeforeTheStrategy) {
  const auto path = dir_ / "runs.csv";
  RunRecord a = record(1, "smss");  // swarmathon, swarmplan
  RunRecord b = record(1, "smss");
  b.key.behaviour = "base-code";
  RunRecord c = record(2, "ddsa");
  c.key.profile = "ideal";
  RunRecord d = record(1, "ddsa");
  writeRunsCsv(path, {a, b, c, d});
  const RunsCsvContents read = readRunsCsv(path);
  ASSERT_EQ(read.records.size(), 4u);
  EXPECT_EQ(read.records[0].key, c.key);  // ideal < swarmathon, whatever the strategy
  EXPECT_EQ(read.records[1].key, b.key);  // base-code < swarmplan
  EXPECT_EQ(read.records[2].key, d.key);
  EXPECT_EQ(read.records[3].key, a.key);
}

}  // namespace
}  // namespace swarmplan::experiment
