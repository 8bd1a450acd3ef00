#pragma once
// ReplayRecorder: a WorldObserver that records what a replay page shows beyond trace.csv
// (docs/VIEWER.md): cube states and positions, the rovers' counters and the camera coverage
// heat map, each on change and at the trace's sample times (WorldParams::traceInterval, the
// same k * interval grid as TraceRecorder), and, after the run, the shared map's cells as they
// enter and leave the visited and obstacle layers, at the same times (addMapUpdates, from
// RunOptions::recordMapUpdates). Times are simulated seconds; positions field-frame metres.
// Observing never changes the world, so a run's trace is the same with or without it.
// Pass it in RunOptions::observers. Not thread-safe; one recorder per run.

#include <cstdint>
#include <optional>
#include <vector>

#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/sim/World.hpp"

namespace swarmplan {

/// What a ReplayRecorder saw. Every event list is in time order.
struct ReplayLog {
  enum class CubeCode : std::int8_t { Field = 0, Carried = 1, Collected = 2, Pushed = 3 };
  struct CubeEvent {
    double t = 0.0;
    int cube = 0;
    CubeCode state = CubeCode::Field;  ///< Pushed: on the field, moved but never carried
    Vec2 position{0.0, 0.0};
    int carrier = -1;  ///< rover index while carried
  };
  struct CounterEvent {
    double t = 0.0;
    int rover = 0;
    int pickups = 0, failedGrabs = 0, dropoffs = 0;
  };
  /// A cell of a grid reached a new value: a map cell (layer 0 visited, 1 obstacle; value 1
  /// when it enters the layer, 0 when it leaves it) or a coverage cell (layer 2; value = its heat
  /// level, 1 + floor(log2(count)), at most 15).
  struct CellEvent {
    double t = 0.0;
    int layer = 0;
    int col = 0, row = 0;
    int value = 1;
  };

  double tick = 0.1;
  std::vector<double> frames;  ///< sample times (s)
  std::vector<Vec2> initialCubes;
  std::vector<CubeEvent> cubes;
  std::vector<CounterEvent> counters;
  double mapResolution = 0.1;  ///< map cells: col = floor(x / res), row = floor(y / res)
  std::vector<CellEvent> mapCells;
  /// Coverage cells: (col, row) of the grid with this origin and resolution (south-west
  /// corner, row 0 in the south); may be coarser than the run's coverage grid on big fields.
  Vec2 coverageOrigin{0.0, 0.0};
  double coverageResolution = 0.1;
  int coverageCols = 0, coverageRows = 0;
  std::vector<CellEvent> coverage;
};

class ReplayRecorder final : public WorldObserver {
 public:
  /// The coverage heat map keeps at most this many cells (coarser cells on big fields).
  static constexpr long kMaxCoverageCells = 250000;

  ReplayRecorder() = default;

  /// runSimulation calls it once before the first tick (t = 0) and after every tick.
  void afterTick(const World& world) override;
  /// Adds the map's cell changes from a run's RunResult::mapUpdates (batch b was applied after
  /// tick b, at b * tick): they are applied again to a SharedMap of `map`'s resolution and its
  /// layers compared at every frame (events at the first frame at or after the change).
  /// Call after the run.
  void addMapUpdates(const std::vector<MapUpdate>& updates, const SharedMap& map);

  [[nodiscard]] const ReplayLog& log() const { return log_; }
  [[nodiscard]] ReplayLog take();

 private:
  struct CubeSeen {
    ReplayLog::CubeCode state;
    Vec2 position;
    int carrier;
    bool everCarried;
  };
  struct CellBox {
    int col0, row0, col1, row1;
  };
  void start(const World& world);
  void sample(const World& world, double t);

  ReplayLog log_;
  bool started_ = false;
  double interval_ = 1.0;
  long samples_ = 0;
  std::vector<CubeSeen> cubes_;
  std::vector<ReplayLog::CounterEvent> counters_;
  std::optional<CoverageGrid> coverage_;
  std::vector<std::uint8_t> levels_;
  std::vector<CellBox> dirty_;  ///< cells marked since the last sample
};

}  // namespace swarmplan
