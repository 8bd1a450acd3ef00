// SharedMap: the one-writer queue (nothing changes before apply(), rover-id order), the radius
// and segment queries against brute force over every cell, the obstacle version, the octree's
// limits, and the .bt/.ot files (round trips and every kind of bad file).
#include "swarmplan/maps/SharedMap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <utility>

#include "TempFolderTest.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/Random.hpp"

namespace swarmplan {
namespace {

using Points = std::vector<Vec2>;

std::set<std::pair<double, double>> asSet(const Points& points) {
  std::set<std::pair<double, double>> s;
  for (const Vec2& p : points) s.emplace(p.x(), p.y());
  return s;
}

/// A map with `n` visited and n / 10 obstacle updates spread over a 15 m field.
SharedMap randomMap(int n, std::uint64_t seed, double resolution = 0.1) {
  SharedMap map(resolution);
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    const RoverId from{static_cast<int>(rng.uniform(0.0, 6.0))};
    map.queueVisited(from, Vec2(rng.uniform(-7.5, 7.5), rng.uniform(-7.5, 7.5)));
    if (i % 10 == 0) map.queueObstacle(from, Vec2(rng.uniform(-7.5, 7.5), rng.uniform(-7.5, 7.5)));
  }
  map.apply();
  return map;
}

// Found by tests/fuzz (octomap): a file of one pruned leaf at the root (43 bytes) spans 2^32
// cells of the visited slice; loading it inserted them one by one (hours, all the memory).
// It is refused before any cell is indexed (limits::kMaxMapCells).
TEST(SharedMap, AFileWhoseLeavesSpanTooManyCellsIsRefused) {
  std::string root = "# Octomap OcTree file\nid OcTree\nsize 1\nres 0.1\ndata\n";
  const float logOdds = -2.0F;  // free: the visited slice
  root.append(reinterpret_cast<const char*>(&logOdds), sizeof logOdds);
  root.push_back('\0');  // no children: the root is a leaf
  try {
    (void)SharedMap::parse(root, "root-leaf.ot");
    ADD_FAILURE() << "a root leaf of 2^32 cells was indexed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("root-leaf.ot': its leaves span 4.29497e+09 cells"),
              std::string::npos)
        << e.what();
  }
  // A leaf at the finest depth is one cell, and loads.
  SharedMap map(0.1);
  map.queueVisited(RoverId{0}, Vec2(1.0, 1.0));
  map.apply();
  const std::string path = (std::filesystem::temp_directory_path() / "one-cell-test.ot").string();
  map.save(path);
  EXPECT_EQ(SharedMap::parse(readTextFile(path), path).visitedCells(), 1u);
  std::filesystem::remove(path);
}

// Found by tests/fuzz (octomap): OctoMap reads nodes recursively without a depth limit and
// keeps a stale child mask past the end of a truncated stream; a 115-byte .ot overflowed the
// stack. Truncated node data and trees deeper than 16 levels are refused before OctoMap reads.
TEST(SharedMap, TruncatedOrTooDeepNodeDataIsRefusedBeforeOctoMapReadsIt) {
  const std::string header = "# Octomap OcTree file\nid OcTree\nsize 20\nres 0.1\ndata\n";
  auto node = [](unsigned char children) {
    const float logOdds = 0.85F;
    std::string n(reinterpret_cast<const char*>(&logOdds), sizeof logOdds);
    n.push_back(static_cast<char>(children));
    return n;
  };
  std::string chain = header;
  for (int depth = 0; depth < 20; ++depth) chain += node(0x01);  // each node one child
  chain += node(0x00);
  std::string truncated = header + node(0x03) + node(0x00);  // the second child is missing
  // The fuzzer's own: a header whose first "id" is cut short by a second header (OctoMap reads
  // tokens and takes it; where its nodes start is OctoMap's guess), then a node with a child
  // and nothing after it. Only the header OctoMap writes is read.
  std::string twoIds =
      "# Octomap OcTree file\nid OcT\x01# Octomap OcTree file\n" + header.substr(22) + node(0x01);
  for (const auto& [content, problem] :
       {std::pair{chain, "deeper than 16 levels"}, std::pair{truncated, "ends in the middle"},
        std::pair{twoIds, "its header is not OctoMap's"}}) {
    try {
      (void)SharedMap::parse(content, "bad.ot");
      ADD_FAILURE() << "no error for " << problem;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  }
}

TEST(SharedMap, NothingChangesBeforeApply) {
  SharedMap map;
  map.queueVisited(RoverId{0}, Vec2(1.0, 1.0));
  map.queueObstacle(RoverId{1}, Vec2(2.0, 2.0));
  EXPECT_EQ(map.pending(), 2u);
  EXPECT_EQ(map.visitedCount(Vec2(1.0, 1.0), 1.0), 0u);
  Points obstacles;
  map.obstacles(obstacles);
  EXPECT_TRUE(obstacles.empty());
  EXPECT_EQ(map.obstacleVersion(), 0u);
  EXPECT_EQ(map.apply(), 2u);
  EXPECT_EQ(map.pending(), 0u);
  EXPECT_EQ(map.visitedCount(Vec2(1.0, 1.0), 1.0), 1u);
  map.obstacles(obstacles);
  EXPECT_EQ(obstacles.size(), 1u);
  EXPECT_EQ(map.obstacleVersion(), 1u);
}

TEST(SharedMap, AppliesInRoverIdOrderStableWithinARover) {
  SharedMap map;
  map.queueVisited(RoverId{2}, Vec2(0.0, 2.0));
  map.queueVisited(RoverId{0}, Vec2(0.0, 0.1));
  map.queueObstacle(RoverId{1}, Vec2(0.0, 1.0));
  map.queueVisited(RoverId{0}, Vec2(0.0, 0.2));
  map.queueObstacle(RoverId{0}, Vec2(0.0, 0.3));
  map.apply();
  const std::vector<MapUpdate>& applied = map.lastApplied();
  ASSERT_EQ(applied.size(), 5u);
  const std::vector<int> from = {applied[0].from.value, applied[1].from.value,
                                 applied[2].from.value, applied[3].from.value,
                                 applied[4].from.value};
  EXPECT_EQ(from, (std::vector<int>{0, 0, 0, 1, 2}));
  EXPECT_DOUBLE_EQ(applied[0].point.y(), 0.1);  // rover 0's three in the order queued
  EXPECT_DOUBLE_EQ(applied[1].point.y(), 0.2);
  EXPECT_EQ(applied[2].kind, MapUpdate::Kind::Obstacle);
  for (const MapUpdate& u : applied) EXPECT_EQ(u.batch, 1u);
  map.queueVisited(RoverId{3}, Vec2(5.0, 5.0));
  map.apply();
  ASSERT_EQ(map.lastApplied().size(), 1u);
  EXPECT_EQ(map.lastApplied()[0].batch, 2u);
  EXPECT_EQ(map.batches(), 2u);
}

TEST(SharedMap, PointsSnapToOneCellCentre) {
  SharedMap map(0.1);
  map.queueVisited(RoverId{0}, Vec2(0.01, 0.02));
  map.queueVisited(RoverId{1}, Vec2(0.09, 0.08));   // the same cell
  map.queueVisited(RoverId{1}, Vec2(-0.01, 0.02));  // the cell west of it
  map.apply();
  EXPECT_EQ(map.visitedCells(), 2u);
  Points all;
  map.visited(all);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(all[0].x(), -0.05, 1e-12);
  EXPECT_NEAR(all[1].x(), 0.05, 1e-12);
  EXPECT_NEAR(all[1].y(), 0.05, 1e-12);
  EXPECT_NEAR(map.cellCentre(Vec2(0.07, -0.03)).y(), -0.05, 1e-12);
}

TEST(SharedMap, RadiusQueriesMatchBruteForce) {
  const SharedMap map = randomMap(4000, 11);
  Points all;
  map.visited(all);
  ASSERT_GT(all.size(), 3000u);
  Rng rng(5);
  for (int q = 0; q < 200; ++q) {
    const Vec2 c(rng.uniform(-9.0, 9.0), rng.uniform(-9.0, 9.0));
    const double r = rng.uniform(0.0, 3.0);
    Points expected;
    for (const Vec2& p : all)
      if ((p - c).squaredNorm() <= r * r) expected.push_back(p);
    Points got;
    map.visitedWithin(c, r, got);
    EXPECT_EQ(asSet(got), asSet(expected)) << "query " << q;
    EXPECT_EQ(got.size(), expected.size());
    EXPECT_EQ(map.visitedCount(c, r), expected.size()) << "query " << q;
  }
  // A radius wider than the octree walks the stored cells, not the box (and finds them all).
  Points everything;
  map.visitedWithin(Vec2(0.0, 0.0), 1e7, everything);
  EXPECT_EQ(asSet(everything), asSet(all));
  EXPECT_EQ(map.visitedCount(Vec2(0.0, 0.0), 1e7), all.size());
  EXPECT_EQ(map.visitedCount(Vec2(0.0, 0.0), -1.0), 0u);
}

TEST(SharedMap, ObstacleAlongMatchesBruteForce) {
  const SharedMap map = randomMap(600, 3);
  Points obstacles;
  map.obstacles(obstacles);
  ASSERT_GT(obstacles.size(), 40u);
  Rng rng(8);
  int hits = 0, misses = 0;
  for (int q = 0; q < 300; ++q) {
    const Vec2 a(rng.uniform(-8.0, 8.0), rng.uniform(-8.0, 8.0));
    const Vec2 b = a + Vec2(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
    const double clearance = rng.uniform(0.0, 0.6);
    bool expected = false;
    for (const Vec2& p : obstacles) expected = expected || distanceToSegment(p, a, b) <= clearance;
    EXPECT_EQ(map.obstacleAlong(a, b, clearance), expected) << "query " << q;
    (expected ? hits : misses)++;
  }
  EXPECT_TRUE(map.obstacleAlong(Vec2(-3000.0, 0.0), Vec2(3000.0, 0.0), 10.0));  // huge box
  EXPECT_GT(hits, 20);  // both answers are exercised
  EXPECT_GT(misses, 20);
}

TEST(SharedMap, ObstacleVersionCountsChangesOfTheObstacleLayerOnly) {
  SharedMap map;
  map.queueObstacle(RoverId{0}, Vec2(1.0, 1.0));
  map.apply();
  EXPECT_EQ(map.obstacleVersion(), 1u);
  map.queueObstacle(RoverId{1}, Vec2(1.01, 1.01));  // the same cell
  map.queueVisited(RoverId{1}, Vec2(3.0, 3.0));
  map.apply();
  EXPECT_EQ(map.obstacleVersion(), 1u);
  map.apply();  // nothing queued
  EXPECT_EQ(map.obstacleVersion(), 1u);
  map.queueObstacle(RoverId{0}, Vec2(-1.0, 1.0));
  map.queueObstacle(RoverId{0}, Vec2(-2.0, 1.0));
  map.apply();
  EXPECT_EQ(map.obstacleVersion(), 2u);  // once per apply that changed the layer
  EXPECT_EQ(map.obstacleCells(), 3u);
}

TEST(SharedMap, ACellMayBeVisitedAndAnObstacle) {
  SharedMap map;
  map.queueVisited(RoverId{0}, Vec2(0.5, 0.5));
  map.queueObstacle(RoverId{0}, Vec2(0.5, 0.5));
  map.apply();
  EXPECT_EQ(map.visitedCount(Vec2(0.5, 0.5), 0.1), 1u);
  EXPECT_TRUE(map.obstacleAlong(Vec2(0.0, 0.55), Vec2(1.0, 0.55), 0.01));
}

TEST(SharedMap, AFreeDiscClearsExactlyTheObstacleCellsWhoseCentresItHolds) {
  SharedMap map = randomMap(4000, 31);
  Points before;
  map.obstacles(before);
  ASSERT_GT(before.size(), 100u);
  const Vec2 c(0.7, -1.3);
  const double r = 2.0;
  const std::uint64_t version = map.obstacleVersion();
  const std::size_t visited = map.visitedCells();
  map.queueFree(RoverId{2}, c, r);
  map.apply();
  Points after, expected;
  map.obstacles(after);
  for (const Vec2& p : before)
    if ((p - c).norm() > r) expected.push_back(p);
  ASSERT_LT(expected.size(), before.size()) << "the disc held no obstacle: the test shows nothing";
  EXPECT_EQ(asSet(after), asSet(expected));
  EXPECT_EQ(map.obstacleCells(), expected.size());
  EXPECT_EQ(map.obstacleVersion(), version + 1);
  EXPECT_EQ(map.visitedCells(), visited);  // the visited layer is untouched
  // The queries agree with the layer: nothing is left in the disc.
  EXPECT_FALSE(map.obstacleAlong(c - Vec2(1.0, 0.0), c + Vec2(1.0, 0.0), 0.5));
  // A disc over free cells changes nothing, not even the version.
  map.queueFree(RoverId{2}, c, 1.0);
  map.apply();
  EXPECT_EQ(map.obstacleVersion(), version + 1);
  EXPECT_THROW(map.queueFree(RoverId{0}, c, -1.0), InputError);
}

TEST(SharedMap, FreeAndObstacleUpdatesApplyInRoverIdOrder) {
  SharedMap map;
  // Rover 1 frees the cell that rover 0 reports in the same batch: rover 0 goes first.
  map.queueFree(RoverId{1}, Vec2(2.05, 2.05), 0.3);
  map.queueObstacle(RoverId{0}, Vec2(2.05, 2.05));
  map.apply();
  EXPECT_EQ(map.obstacleCells(), 0u);
  // The other way round, the report stands.
  map.queueObstacle(RoverId{1}, Vec2(2.05, 2.05));
  map.queueFree(RoverId{0}, Vec2(2.05, 2.05), 0.3);
  map.apply();
  EXPECT_EQ(map.obstacleCells(), 1u);
}

TEST(SharedMap, UnconfirmedObstaclesExpireAfterTheLifetimeAndConfirmedOnesStay) {
  SharedMap map;
  map.setObstacleLifetime(10.0);
  map.queueObstacle(RoverId{0}, Vec2(1.05, 1.05));
  map.queueObstacle(RoverId{0}, Vec2(3.05, 1.05));
  map.apply(0.0);
  EXPECT_EQ(map.obstacleCells(), 2u);
  map.queueObstacle(RoverId{1}, Vec2(3.06, 1.04));  // the second cell, confirmed at t = 6
  map.apply(6.0);
  map.apply(9.9);
  EXPECT_EQ(map.obstacleCells(), 2u);
  const std::uint64_t version = map.obstacleVersion();
  map.apply(10.0);  // the first is 10 s old
  Points left;
  map.obstacles(left);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_NEAR(left[0].x(), 3.05, 1e-9);
  EXPECT_EQ(map.obstacleVersion(), version + 1);
  ASSERT_EQ(map.lastApplied().size(), 1u);
  EXPECT_EQ(map.lastApplied()[0].kind, MapUpdate::Kind::Expired);
  map.apply(15.9);
  EXPECT_EQ(map.obstacleCells(), 1u);
  map.apply(16.0);
  EXPECT_EQ(map.obstacleCells(), 0u);
  EXPECT_FALSE(map.obstacleAlong(Vec2(0.0, 1.05), Vec2(4.0, 1.05), 0.2));
  // Without a lifetime (the default) nothing expires.
  SharedMap forever;
  forever.queueObstacle(RoverId{0}, Vec2(1.05, 1.05));
  forever.apply(0.0);
  forever.apply(1e6);
  EXPECT_EQ(forever.obstacleCells(), 1u);
  EXPECT_THROW(forever.setObstacleLifetime(-1.0), InputError);
}

TEST(SharedMap, DropsPointsOutsideTheOctreeAndNonFinitePoints) {
  SharedMap map(0.1);  // keys reach +-3276.8 m
  map.queueVisited(RoverId{0}, Vec2(4000.0, 0.0));
  map.queueObstacle(RoverId{0}, Vec2(0.0, -5000.0));
  map.queueVisited(RoverId{0}, Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0));
  map.queueVisited(RoverId{0}, Vec2(3000.0, -3000.0));  // inside
  EXPECT_EQ(map.apply(), 1u);
  EXPECT_EQ(map.dropped(), 3u);
  EXPECT_EQ(map.visitedCount(Vec2(3000.0, -3000.0), 0.2), 1u);
}

TEST(SharedMap, RejectsImpossibleResolutions) {
  EXPECT_THROW(SharedMap(0.0), InputError);
  EXPECT_THROW(SharedMap(-0.1), InputError);
  EXPECT_THROW(SharedMap(std::numeric_limits<double>::quiet_NaN()), InputError);
  EXPECT_NO_THROW(SharedMap(0.25));
}

class SharedMapFiles : public testing::TempFolderTest {};

TEST_F(SharedMapFiles, BinaryAndFullFilesRoundTrip) {
  const SharedMap map = randomMap(2000, 21, 0.25);
  Points visited, obstacles;
  map.visited(visited);
  map.obstacles(obstacles);
  for (const char* name : {"map.bt", "map.ot"}) {
    const std::string path = (dir_ / name).string();
    map.save(path);
    const SharedMap back = SharedMap::load(path);
    EXPECT_DOUBLE_EQ(back.resolution(), 0.25) << name;
    Points v2, o2;
    back.visited(v2);
    back.obstacles(o2);
    EXPECT_EQ(v2, visited) << name;
    EXPECT_EQ(o2, obstacles) << name;
    // What was saved answers queries as before.
    EXPECT_EQ(back.visitedCount(Vec2(1.0, 1.0), 2.0), map.visitedCount(Vec2(1.0, 1.0), 2.0));
  }
  // OctoMap's own signatures, so that octovis and the OctoMap tools recognise the files.
  EXPECT_EQ(readTextFile((dir_ / "map.bt").string()).rfind("# Octomap OcTree binary file", 0), 0u);
  EXPECT_EQ(readTextFile((dir_ / "map.ot").string()).rfind("# Octomap OcTree file", 0), 0u);
}

TEST_F(SharedMapFiles, SavingIsAllOrNothing) {
  const SharedMap map = randomMap(100, 2);
  EXPECT_THROW(map.save((dir_ / "map.png").string()), InputError);
  EXPECT_THROW(map.save((dir_ / "missing" / "map.bt").string()), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "map.png"));
  EXPECT_TRUE(std::filesystem::is_empty(dir_));  // no temporary left behind
}

TEST_F(SharedMapFiles, BadFilesAreInputErrorsNamingThePath) {
  const SharedMap map = randomMap(500, 4);
  map.save((dir_ / "good.bt").string());
  const std::string good = readTextFile((dir_ / "good.bt").string());
  const std::string cases[][2] = {
      {"empty.bt", ""},
      {"text.bt", "this is not an octree\n"},
      {"header-only.bt", "# Octomap OcTree binary file\nid OcTree\nsize 5\nres 0.1\ndata\n"},
      {"truncated.bt", good.substr(0, good.size() / 2)},
      {"text.ot", "# Octomap OcTree file\nid NoSuchTree\nsize 1\nres 0.1\ndata\n"},
      {"empty.ot", ""},
  };
  for (const auto& [name, content] : cases) {
    const std::string path = write(name, content);
    try {
      (void)SharedMap::load(path);
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)SharedMap::load((dir_ / "absent.bt").string()), InputError);
  EXPECT_THROW((void)SharedMap::load((dir_ / "good.txt").string()), InputError);
}

}  // namespace
}  // namespace swarmplan
