// ReplayRecorder: recording changes nothing (same trace); its events, replayed, give the run's
// end state: cube states and positions as World has them, the collected count of every trace
// frame, each rover's counters, the coverage levels of the run's own grid, and the shared
// map's cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/ReplayRecorder.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

Scenario round(std::uint64_t seed) {
  Scenario s = loadScenario("swarmathon-prelim-rocks");
  s.seed = seed;
  s.minutes = 4.0;
  s.distribution = "clustered";
  return s;
}

struct Recorded {
  RunResult run;
  ReplayLog log;
};

Recorded record(const Scenario& s) {
  ReplayRecorder recorder;
  RunOptions options;
  options.observers.push_back(&recorder);
  options.recordMapUpdates = true;
  Recorded out{runSimulation(s, builtinStrategies(), options), {}};
  recorder.addMapUpdates(out.run.mapUpdates, *out.run.map);
  out.log = recorder.take();
  return out;
}

/// (t, collected) of trace.csv's first rover per frame.
std::vector<std::pair<double, int>> traceScore(const std::string& csv) {
  std::vector<std::pair<double, int>> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
    if (f.at(1) == "0") out.emplace_back(std::stod(f[0]), std::stoi(f[7]));
  }
  return out;
}

TEST(ReplayRecorder, RecordingLeavesTheTraceAsItIs) {
  const Scenario s = round(3);
  const RunResult plain = runSimulation(s, builtinStrategies());
  const Recorded recorded = record(s);
  EXPECT_EQ(plain.trace, recorded.run.trace);
  EXPECT_EQ(plain.collected, recorded.run.collected);
}

TEST(ReplayRecorder, CubeEventsReplayToTheEndStateAndTheTraceScore) {
  // Six rovers in four minutes, three seeds: every round replays to its end state, and rovers
  // push loose cubes in most rounds (not in every one: a seed's rovers can stay clear).
  bool pushedSeen = false;
  for (std::uint64_t seed = 2; seed <= 4; ++seed) {
    Scenario s = round(seed);
    s.rovers = 6;
    const Recorded r = record(s);
    ASSERT_GT(r.run.collected, 0) << "seed " << seed;
    ASSERT_EQ(r.log.initialCubes, r.run.initialCubes);
    // Frames on the trace's grid.
    const auto score = traceScore(r.run.trace);
    ASSERT_EQ(r.log.frames.size(), score.size());
    for (std::size_t i = 0; i < score.size(); ++i)
      EXPECT_NEAR(r.log.frames[i], score[i].first, 5e-4);

    std::vector<ReplayLog::CubeCode> state(r.log.initialCubes.size(), ReplayLog::CubeCode::Field);
    std::vector<Vec2> where = r.log.initialCubes;
    std::size_t next = 0;
    for (std::size_t f = 0; f < r.log.frames.size(); ++f) {
      for (; next < r.log.cubes.size() && r.log.cubes[next].t <= r.log.frames[f] + 1e-9; ++next) {
        const auto& e = r.log.cubes[next];
        state[static_cast<std::size_t>(e.cube)] = e.state;
        where[static_cast<std::size_t>(e.cube)] = e.position;
        pushedSeen = pushedSeen || e.state == ReplayLog::CubeCode::Pushed;
      }
      int collected = 0;
      for (auto c : state) collected += c == ReplayLog::CubeCode::Collected;
      EXPECT_EQ(collected, score[f].second) << "seed " << seed << " frame " << f;
    }
    EXPECT_EQ(next, r.log.cubes.size());
    for (std::size_t i = 0; i < r.run.finalCubes.size(); ++i) {
      const CubeTruth& c = r.run.finalCubes[i];
      EXPECT_EQ(state[i] == ReplayLog::CubeCode::Carried, c.state == CubeState::Carried) << i;
      EXPECT_EQ(state[i] == ReplayLog::CubeCode::Collected, c.state == CubeState::Collected) << i;
      if (c.state != CubeState::Carried) {
        EXPECT_LE((where[i] - c.position).norm(), 0.005 + 1e-9) << i;
      }
    }
  }
  EXPECT_TRUE(pushedSeen) << "rovers push loose cubes in three four-minute rounds";
}

TEST(ReplayRecorder, CountersEndAsTheRoversStats) {
  const Recorded r = record(round(3));
  std::map<int, ReplayLog::CounterEvent> last;
  for (const auto& e : r.log.counters) last[e.rover] = e;
  for (const RoverStats& s : r.run.roverStats) {
    EXPECT_EQ(last[s.id].pickups, s.pickups) << s.id;
    EXPECT_EQ(last[s.id].failedGrabs, s.failedGrabs) << s.id;
    EXPECT_EQ(last[s.id].dropoffs, s.dropoffs) << s.id;
  }
}

TEST(ReplayRecorder, CoverageAndMapCellsReplayToTheRunsGrids) {
  const Recorded r = record(round(5));
  const CoverageGrid& grid = *r.run.coverageGrid;
  ASSERT_EQ(r.log.coverageCols, grid.cols());  // the arena is small: same cells as the run's
  ASSERT_EQ(r.log.coverageRows, grid.rows());
  std::vector<int> level(static_cast<std::size_t>(grid.cols() * grid.rows()), 0);
  for (const auto& e : r.log.coverage) {
    const std::size_t k = static_cast<std::size_t>(e.row * grid.cols() + e.col);
    EXPECT_GT(e.value, level[k]) << "levels only grow";
    level[k] = e.value;
  }
  // Frames captured after the last sample are not in the log: compare with what the grid
  // held at the last frame, which for a round that ends on the grid is the end.
  ASSERT_NEAR(r.log.frames.back(), r.run.simSeconds, 1e-6);
  long seen = 0;
  for (int row = 0; row < grid.rows(); ++row)
    for (int col = 0; col < grid.cols(); ++col) {
      const std::uint32_t count = grid.count(col, row);
      const int expected = count == 0 ? 0 : std::min(15, static_cast<int>(std::bit_width(count)));
      EXPECT_EQ(level[static_cast<std::size_t>(row * grid.cols() + col)], expected)
          << col << "," << row;
      seen += count > 0;
    }
  EXPECT_GT(seen, 100);

  // The map's cells, replayed (value 1 enters, 0 leaves), are the map's at the end.
  std::set<std::pair<int, int>> layers[2];
  for (const auto& e : r.log.mapCells) {
    ASSERT_TRUE(e.layer == 0 || e.layer == 1);
    if (e.value == 1)
      EXPECT_TRUE(layers[e.layer].emplace(e.col, e.row).second) << "entered twice";
    else
      EXPECT_EQ(layers[e.layer].erase({e.col, e.row}), 1U) << "left without entering";
  }
  const double res = r.run.map->resolution();
  std::vector<Vec2> centres[2];
  r.run.map->visited(centres[0]);
  r.run.map->obstacles(centres[1]);
  for (int layer = 0; layer < 2; ++layer) {
    std::set<std::pair<int, int>> expected;
    for (const Vec2& c : centres[layer])
      expected.emplace(static_cast<int>(std::floor(c.x() / res)),
                       static_cast<int>(std::floor(c.y() / res)));
    EXPECT_EQ(layers[layer], expected) << "layer " << layer;
  }
  EXPECT_GT(layers[1].size(), 0U);
  for (std::size_t i = 1; i < r.log.mapCells.size(); ++i)
    EXPECT_LE(r.log.mapCells[i - 1].t, r.log.mapCells[i].t);
  // Every change at a frame time.
  for (const auto& e : r.log.mapCells)
    EXPECT_TRUE(std::binary_search(r.log.frames.begin(), r.log.frames.end(), e.t)) << e.t;
}

}  // namespace
}  // namespace swarmplan
