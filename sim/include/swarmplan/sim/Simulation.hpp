#pragma once
// runSimulation: builds the field, cubes, world and one BehaviourController per rover from a
// Scenario and a strategy registry, runs to the end of the round, and returns what the CLI,
// the sweep runner and the tests need. A pure function of its inputs.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/swarm/MapWriter.hpp"

namespace swarmplan {

class TickPool;

/// Where a rover's time went: seconds in one controller state and the number of times it was
/// entered (so seconds / episodes is the mean length of a visit: a pickup, a drop-off).
struct StateTime {
  std::string state;
  double seconds = 0.0;
  int episodes = 0;
};

/// The swarm's time use: every rover's StateTime summed per state, in order of first entry.
[[nodiscard]] std::vector<StateTime> swarmTimeUse(const std::vector<struct RoverStats>& rovers);

/// How wrong a rover's idea of its frame is at one moment (ground truth against its estimates;
/// docs/BEHAVIOUR.md "Calibration").
struct CalibrationSample {
  double t = 0.0;
  /// deg, its estimate of the field's heading in its compass frame minus the true one (the
  /// field's rotation plus the compass's offset and drift now): the error of every heading it
  /// derives from the compass
  double headingErrorDeg = 0.0;
  /// deg, its estimate of the field's heading in the GPS frame minus the true rotation: the
  /// error by which it turns every GPS fix
  double rotationErrorDeg = 0.0;
  /// m, from the zone's centre to where the rover would drive to reach home: its home estimate
  /// placed in the world from its true pose through its pose estimate
  double homeErrorM = 0.0;
};

struct RoverCalibration {
  bool estimated = false;  ///< its calibration estimated the frame (not told, not assumed)
  int teamHeard = 0;       ///< rovers whose estimates its GPS rotation averages
  std::vector<CalibrationSample> overTime;  ///< every RunOptions::calibrationInterval
  CalibrationSample end;                    ///< at the end of the run
};

struct RoverStats {
  int id = 0;
  double distance = 0.0;
  int pickups = 0;
  int failedGrabs = 0;
  int dropoffs = 0;
  int slips = 0;                     ///< held cubes that slipped out
  int pileStucks = 0;                ///< times it rode up onto a pile
  double stuckSeconds = 0.0;         ///< s stuck on piles
  int relocations = 0;               ///< times moved off a pile (body.relocate_after)
  std::vector<StateTime> stateTime;  ///< in order of first entry
  std::string finalState;
  /// Rovers driven by the behaviour (not the base code): its frame estimates against the truth.
  std::optional<RoverCalibration> calibration;
};

struct RunOptions {
  bool recordTrace = true;            ///< fill RunResult::trace (CSV text)
  bool recordTracks = true;           ///< fill RunResult::tracks (for pictures)
  double trackInterval = 1.0;         ///< s between track samples
  double scoreInterval = 10.0;        ///< s between collected_over_time samples
  double calibrationInterval = 60.0;  ///< s between RoverCalibration::overTime samples
  bool recordMapUpdates = false;      ///< fill RunResult::mapUpdates (tests, debugging, replay)
  /// Threads sharing each tick (TickPool; World::setPool), 1 to 256. Every result is the same
  /// for any count; more than one pays from about 200 rovers on (docs/PERFORMANCE.md).
  int threads = 1;
  /// A pool of the caller's to share the ticks with instead (then `threads` is not used).
  TickPool* pool = nullptr;
  /// More observers (the replay recorder), after the simulation's own; each also sees the
  /// world once before the first tick (t = 0). They must not outlive the call's use of them.
  std::vector<WorldObserver*> observers;
};

struct RunResult {
  std::string scenario, strategy, distribution, noise;
  int rovers = 0;
  std::uint64_t seed = 0;
  double simSeconds = 0.0;
  int cubesTotal = 0;
  int collected = 0;
  std::vector<std::pair<double, int>> collectedOverTime;
  /// Share of the field's free area the cameras have seen (CoverageGrid), at the end and over
  /// time (same sampling as collectedOverTime).
  double coverage = 0.0;
  std::vector<std::pair<double, double>> coverageOverTime;
  /// The camera coverage grid at the end (counts per cell, for pictures and coverage.json).
  std::optional<CoverageGrid> coverageGrid;
  /// The swarm's shared visited/obstacle map at the end (map.bt, pictures).
  std::shared_ptr<const SharedMap> map;
  /// With RunOptions::recordMapUpdates: every update the map applied, in the order applied
  /// (MapUpdate::batch numbers the ticks' apply() calls).
  std::vector<MapUpdate> mapUpdates;
  /// What the map's writer made of the sonar echoes it heard (swarm/MapWriter.hpp).
  MapWriterCounts mapWriter;
  std::vector<RoverStats> roverStats;
  ContactCounts contacts;
  std::optional<Field> field;
  std::vector<Vec2> initialCubes;
  std::vector<CubeTruth> finalCubes;
  std::vector<std::vector<Vec2>> tracks;  ///< per rover, true positions sampled over time
  std::string trace;                      ///< trace.csv (docs/FORMATS.md)
};

[[nodiscard]] RunResult runSimulation(const Scenario& scenario, const StrategyRegistry& strategies,
                                      const RunOptions& options = {});

}  // namespace swarmplan
