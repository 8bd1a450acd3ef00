#include "swarmplan/sim/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/maps/SinCos.hpp"
#include "swarmplan/scenario/RoverAssembly.hpp"
#include "swarmplan/sim/CubeLayout.hpp"
#include "swarmplan/sim/SimBus.hpp"
#include "swarmplan/sim/TickPool.hpp"
#include "swarmplan/sim/TraceRecorder.hpp"
#include "swarmplan/sim/WorldCubeOracle.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"
#include "swarmplan/swarm/FrameCalibrator.hpp"
#include "swarmplan/swarm/SharedMapFeed.hpp"

namespace swarmplan {

namespace {

/// Samples on a fixed grid of simulated time: k * interval, k = 0, 1, ...
class IntervalSampler {
 public:
  explicit IntervalSampler(double interval) : interval_(interval) {}
  bool due(double t) {
    if (interval_ <= 0.0) return true;
    if (t + 1e-9 < static_cast<double>(k_) * interval_) return false;
    while (static_cast<double>(k_) * interval_ <= t + 1e-9) ++k_;
    return true;
  }

 private:
  double interval_;
  long k_ = 0;
};

/// Collects the score curve and the true tracks for the run's picture.
class RunSampler final : public WorldObserver {
 public:
  RunSampler(RunResult& result, const RunOptions& options, const CoverageGrid& coverage)
      : result_(result),
        coverage_(coverage),
        score_(options.scoreInterval),
        track_(options.trackInterval),
        recordTracks_(options.recordTracks) {}

  void afterTick(const World& world) override { sample(world, false); }

  void sample(const World& world, bool force) {
    const double t = world.now().seconds;
    const bool scoreDue = score_.due(t);
    if (scoreDue || (force && (result_.collectedOverTime.empty() ||
                               result_.collectedOverTime.back().first < t - 1e-9))) {
      result_.collectedOverTime.emplace_back(t, world.collected());
      result_.coverageOverTime.emplace_back(t, coverage_.fraction());
    }
    if (recordTracks_ && track_.due(t)) {
      const auto& rovers = world.rovers();
      for (std::size_t i = 0; i < rovers.size(); ++i)
        result_.tracks[i].push_back(rovers[i].pose.position);
    }
  }

 private:
  RunResult& result_;
  const CoverageGrid& coverage_;
  IntervalSampler score_;
  IntervalSampler track_;
  bool recordTracks_;
};

/// Samples each behaviour-driven rover's frame estimates against the truth
/// (RoverStats::calibration).
class CalibrationSampler final : public WorldObserver {
 public:
  CalibrationSampler(const World& world, double interval) : interval_(interval) {
    for (int i = 0; i < world.roverCount(); ++i)
      behaviours_.push_back(
          dynamic_cast<const BehaviourController*>(&world.controller(RoverId{i})));
    samples_.resize(behaviours_.size());
  }

  void afterTick(const World& world) override {
    if (!interval_.due(world.now().seconds)) return;
    for (std::size_t i = 0; i < behaviours_.size(); ++i)
      if (behaviours_[i] != nullptr && !world.rovers()[i].stopped)
        samples_[i].push_back(sample(world, i));
  }

  [[nodiscard]] std::optional<RoverCalibration> take(const World& world, std::size_t i) {
    if (behaviours_[i] == nullptr) return std::nullopt;
    RoverCalibration c;
    c.estimated = behaviours_[i]->calibration().estimated();
    c.teamHeard = behaviours_[i]->calibration().teamHeard();
    c.overTime = std::move(samples_[i]);
    c.end = sample(world, i);
    return c;
  }

 private:
  [[nodiscard]] CalibrationSample sample(const World& world, std::size_t i) const {
    constexpr double kDeg = 180.0 / kPi;
    const BehaviourController& b = *behaviours_[i];
    const RoverId id{static_cast<int>(i)};
    const double rotation = world.sensorRotation();
    CalibrationSample s;
    s.t = world.now().seconds;
    s.headingErrorDeg =
        kDeg * wrapAngle(b.calibration().compassOffset() - (rotation + world.compassError(id)));
    s.rotationErrorDeg = kDeg * wrapAngle(b.calibration().gpsRotation() - rotation);
    // Where the rover believes home is, relative to where it believes it is, from where it is.
    const Pose2 estimate = b.poseEstimate();
    const Pose2& truth = world.rovers()[i].pose;
    const Vec2 d = b.homeEstimate() - estimate.position;
    const double turn = truth.yaw - estimate.yaw;
    const auto [sn, c] = sinCos(turn);
    const Vec2 believedHome = truth.position + Vec2(c * d.x() - sn * d.y(), sn * d.x() + c * d.y());
    s.homeErrorM = (believedHome - world.field().zone().centre).norm();
    return s;
  }

  std::vector<const BehaviourController*> behaviours_;
  std::vector<std::vector<CalibrationSample>> samples_;
  IntervalSampler interval_;
};

/// Once per tick, before the sampler: counts the tick's camera footprints into the coverage
/// grid, and hands what the map's bus listener heard (poses, visited points and sonar echoes,
/// with the bus's latency and loss) to the map's writer, which keeps other rovers out of the
/// obstacle layer and applies the tick's updates in rover-id order.
class MapFeeder final : public WorldObserver {
 public:
  MapFeeder(SimBus& bus, SharedMap& map, const MapWriterParams& params, const Field& knownField,
            CoverageGrid& coverage, std::vector<MapUpdate>* log, TickPool* pool)
      : feed_(bus, bus.addListener(), map, params, &knownField),
        map_(map),
        coverage_(coverage),
        log_(log),
        pool_(pool) {}

  void afterTick(const World& world) override {
    markCoverage(world.captures());
    feed_.update(world.now());
    if (log_ != nullptr)
      log_->insert(log_->end(), map_.lastApplied().begin(), map_.lastApplied().end());
  }

  [[nodiscard]] const MapWriterCounts& counts() const { return feed_.counts(); }

 private:
  /// The tick's footprints into the coverage grid: with threads and enough footprints, each
  /// thread marks every footprint's rows within its band of the grid (the same counts).
  void markCoverage(const std::vector<CameraCapture>& captures) {
    // Fewer footprints per band: slower (docs/PERFORMANCE.md).
    constexpr auto kMinFootprintsPerBand = static_cast<std::size_t>(World::kMinRoversPerPiece);
    const int bands =
        pool_ == nullptr
            ? 1
            : static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(pool_->threads()),
                                                     captures.size() / kMinFootprintsPerBand));
    if (bands <= 1) {
      for (const CameraCapture& c : captures)
        coverage_.markSeen(c.footprint[0], c.footprint[1], c.footprint[2], c.footprint[3]);
      return;
    }
    firstSeen_.assign(static_cast<std::size_t>(bands), 0);
    pool_->run([&](int k) {
      if (k >= bands) return;
      const auto [rowBegin, rowEnd] = TickPool::piece(coverage_.rows(), bands, k);
      std::size_t seen = 0;
      for (const CameraCapture& c : captures)
        seen += coverage_.markSeenInRows(c.footprint[0], c.footprint[1], c.footprint[2],
                                         c.footprint[3], rowBegin, rowEnd);
      firstSeen_[static_cast<std::size_t>(k)] = seen;
    });
    for (const std::size_t seen : firstSeen_) coverage_.addFirstSeen(seen);
  }

  SharedMapFeed feed_;
  SharedMap& map_;
  CoverageGrid& coverage_;
  std::vector<MapUpdate>* log_;
  TickPool* pool_;
  std::vector<std::size_t> firstSeen_;  ///< per band, this tick's first sightings
};

/// Adds up, per rover, the simulated time spent in each controller state and how often each
/// state was entered (RoverStats::stateTime). A tick counts for the state the rover was in
/// after it; time is counted in ticks, so that a state's seconds are a whole number of ticks.
class StateTimer final : public WorldObserver {
 public:
  explicit StateTimer(int rovers)
      : states_(static_cast<std::size_t>(rovers)),
        ticks_(static_cast<std::size_t>(rovers)),
        last_(static_cast<std::size_t>(rovers), -1) {}

  void afterTick(const World& world) override {
    tick_ = world.params().tick;
    for (std::size_t i = 0; i < states_.size(); ++i) {
      const std::string_view name =
          world.rovers()[i].stopped ? std::string_view("stopped")
                                    : world.controller(RoverId{static_cast<int>(i)}).stateName();
      std::vector<StateTime>& list = states_[i];
      int k = last_[i];
      if (k < 0 || list[static_cast<std::size_t>(k)].state != name) {
        k = -1;
        for (std::size_t j = 0; j < list.size(); ++j)
          if (list[j].state == name) k = static_cast<int>(j);
        if (k < 0) {
          list.push_back(StateTime{std::string(name), 0.0, 0});
          ticks_[i].push_back(0);
          k = static_cast<int>(list.size()) - 1;
        }
        ++list[static_cast<std::size_t>(k)].episodes;
        last_[i] = k;
      }
      ++ticks_[i][static_cast<std::size_t>(k)];
    }
  }
  std::vector<StateTime> take(std::size_t i) {
    std::vector<StateTime> list = std::move(states_[i]);
    for (std::size_t j = 0; j < list.size(); ++j)
      list[j].seconds = static_cast<double>(ticks_[i][j]) * tick_;
    return list;
  }

 private:
  std::vector<std::vector<StateTime>> states_;
  std::vector<std::vector<std::int64_t>> ticks_;  ///< per rover, per state of states_
  std::vector<int> last_;
  double tick_ = 0.0;
};

}  // namespace

std::vector<StateTime> swarmTimeUse(const std::vector<RoverStats>& rovers) {
  std::vector<StateTime> swarm;
  for (const RoverStats& s : rovers)
    for (const StateTime& st : s.stateTime) {
      auto it = std::find_if(swarm.begin(), swarm.end(),
                             [&](const StateTime& x) { return x.state == st.state; });
      if (it == swarm.end()) {
        swarm.push_back(st);
      } else {
        it->seconds += st.seconds;
        it->episodes += st.episodes;
      }
    }
  return swarm;
}

RunResult runSimulation(const Scenario& scenario, const StrategyRegistry& strategies,
                        const RunOptions& options) {
  if (!(scenario.minutes > 0.0) || !std::isfinite(scenario.minutes))
    throw InputError("scenario '" + scenario.name + "': minutes must be > 0");
  Field field = scenario.buildField();
  const std::vector<Pose2> starts = scenario.resolvedStartPoses();
  // A layout file's cubes as they stand (checked against the field), else the distribution's.
  CubeLayout layout;
  if (scenario.layout) {
    layout.cubes = scenario.layoutCubeCentres(field);
  } else {
    layout = placeCubes(field, parseDistribution(scenario.distribution), scenario.world.cubes,
                        starts, scenario.seed);
  }

  RunResult result;
  result.scenario = scenario.name;
  result.strategy = scenario.strategy;
  result.distribution = scenario.distribution;
  result.noise = scenario.profile;
  result.rovers = static_cast<int>(starts.size());
  result.seed = scenario.seed;
  result.cubesTotal = static_cast<int>(layout.cubes.size());
  result.field = field;
  result.initialCubes = layout.cubes;

  // What the strategies may know of the field: the walls and the zone, and the rocks only when
  // the scenario says they are known. Declared before the world so that it outlives the
  // controllers, which keep a pointer to it.
  const Field knownField = knownFieldOf(field, scenario.world.obstaclesKnown);

  // The shared map and the coverage grid outlive the controllers, which keep a pointer to the
  // map; the result keeps both.
  auto map = std::make_shared<SharedMap>(scenario.world.map.resolution);
  CoverageGrid coverage(field, scenario.world.coverage.resolution);

  // The tick's threads (RunOptions::threads), declared before the world that uses them.
  // Only when something can be shared: a tick has at most one footprint per rover.
  TickPool::checkThreads(options.threads);
  std::optional<TickPool> ownPool;
  if (options.pool == nullptr && options.threads != 1 &&
      static_cast<int>(starts.size()) >= 2 * World::kMinRoversPerPiece)
    ownPool.emplace(options.threads);
  TickPool* threads = options.pool != nullptr ? options.pool : ownPool ? &*ownPool : nullptr;

  // resolveScenario has already applied the world profile to scenario.world.
  World world(std::move(field), scenario.world, starts, layout.cubes, scenario.seed);
  world.setPool(threads);
  // The map's listener joins the bus before any rover speaks.
  MapFeeder feeder(world.bus(), *map, scenario.world.map.writer, knownField, coverage,
                   options.recordMapUpdates ? &result.mapUpdates : nullptr, threads);
  // Ground truth for the `oracle` upper bound, handed only to a strategy that needs it. No
  // controller calls it after the run, so it may go first.
  const WorldCubeOracle oracle(world);
  world.setControllers(buildControllers(scenario, strategies, starts,
                                        SwarmEnvironment{&knownField, map.get(), &oracle}));
  world.setFailures(scenario.failures);

  result.tracks.assign(starts.size(), {});
  RunSampler sampler(result, options, coverage);
  StateTimer stateTimer(static_cast<int>(starts.size()));
  TraceRecorder trace(scenario.world.traceInterval);
  world.addObserver(&feeder);  // first: the sampler reads this tick's coverage
  world.addObserver(&sampler);
  world.addObserver(&stateTimer);
  CalibrationSampler calibration(world, options.calibrationInterval);
  world.addObserver(&calibration);
  if (options.recordTrace) world.addObserver(&trace);
  sampler.sample(world, true);
  if (options.recordTrace) trace.record(world);
  for (WorldObserver* observer : options.observers) {
    world.addObserver(observer);
    observer->afterTick(world);
  }

  world.runUntil(SimTime{scenario.minutes * 60.0});
  sampler.sample(world, true);  // the end, if it is not on the interval grid

  result.simSeconds = world.now().seconds;
  result.collected = world.collected();
  result.contacts = world.contacts();
  result.finalCubes = world.cubes();
  result.coverage = coverage.fraction();
  result.coverageGrid = std::move(coverage);
  result.map = map;
  result.mapWriter = feeder.counts();
  const auto& rovers = world.rovers();
  for (std::size_t i = 0; i < rovers.size(); ++i) {
    RoverStats s;
    s.id = static_cast<int>(i);
    s.distance = rovers[i].distance;
    s.pickups = rovers[i].pickups;
    s.failedGrabs = rovers[i].failedGrabs;
    s.dropoffs = rovers[i].dropoffs;
    s.slips = rovers[i].slips;
    s.pileStucks = rovers[i].pileStucks;
    s.stuckSeconds = rovers[i].stuckSeconds;
    s.relocations = rovers[i].relocations;
    s.stateTime = stateTimer.take(i);
    s.finalState = rovers[i].stopped ? std::string("stopped")
                                     : std::string(world.controller(RoverId{s.id}).stateName());
    s.calibration = calibration.take(world, i);
    result.roverStats.push_back(std::move(s));
  }
  if (options.recordTrace) result.trace = trace.take();
  return result;
}

}  // namespace swarmplan
