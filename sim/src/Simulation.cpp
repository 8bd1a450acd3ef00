#include "swarmplan/sim/Simulation.hpp"

#include <cmath>
#include <memory>

#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/sim/CubeLayout.hpp"
#include "swarmplan/sim/SimBus.hpp"
#include "swarmplan/sim/TraceRecorder.hpp"
#include "swarmplan/sim/WorldCubeOracle.hpp"
#include "swarmplan/swarm/BaseCodeController.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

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

/// Once per tick, before the sampler: counts the tick's camera footprints into the coverage
/// grid, and applies what the map's bus listener heard (visited points and obstacles, with the
/// bus's latency and loss) to the shared map in rover-id order.
class MapFeeder final : public WorldObserver {
 public:
  MapFeeder(SimBus& bus, SharedMap& map, CoverageGrid& coverage, std::vector<MapUpdate>* log)
      : bus_(bus), listener_(bus.addListener()), map_(map), coverage_(coverage), log_(log) {}

  void afterTick(const World& world) override {
    for (const CameraCapture& c : world.captures())
      coverage_.markSeen(c.footprint[0], c.footprint[1], c.footprint[2], c.footprint[3]);
    inbox_.clear();
    bus_.collect(listener_, world.now(), inbox_);
    for (const Envelope& e : inbox_) {
      if (const auto* v = std::get_if<VisitedMessage>(&e.message)) map_.queueVisited(e.from, v->point);
      else if (const auto* o = std::get_if<ObstacleMessage>(&e.message))
        map_.queueObstacle(e.from, o->point);
    }
    map_.apply();
    if (log_ != nullptr)
      log_->insert(log_->end(), map_.lastApplied().begin(), map_.lastApplied().end());
  }

 private:
  SimBus& bus_;
  RoverId listener_;
  SharedMap& map_;
  CoverageGrid& coverage_;
  std::vector<MapUpdate>* log_;
  std::vector<Envelope> inbox_;
};

/// Adds up, per rover, the simulated time spent in each controller state and how often each
/// state was entered (RoverStats::stateTime). A tick counts for the state the rover was in
/// after it.
class StateTimer final : public WorldObserver {
 public:
  explicit StateTimer(int rovers) : states_(static_cast<std::size_t>(rovers)),
                                    last_(static_cast<std::size_t>(rovers), -1) {}

  void afterTick(const World& world) override {
    const double dt = world.params().tick;
    for (std::size_t i = 0; i < states_.size(); ++i) {
      const std::string_view name = world.rovers()[i].stopped
                                        ? std::string_view("stopped")
                                        : world.controller(RoverId{static_cast<int>(i)}).stateName();
      std::vector<StateTime>& list = states_[i];
      int k = last_[i];
      if (k < 0 || list[static_cast<std::size_t>(k)].state != name) {
        k = -1;
        for (std::size_t j = 0; j < list.size(); ++j)
          if (list[j].state == name) k = static_cast<int>(j);
        if (k < 0) {
          list.push_back(StateTime{std::string(name), 0.0, 0});
          k = static_cast<int>(list.size()) - 1;
        }
        ++list[static_cast<std::size_t>(k)].episodes;
        last_[i] = k;
      }
      list[static_cast<std::size_t>(k)].seconds += dt;
    }
  }
  std::vector<StateTime> take(std::size_t i) { return std::move(states_[i]); }

 private:
  std::vector<std::vector<StateTime>> states_;
  std::vector<int> last_;
};

/// Sets the scenario's strategy parameters on the registry entry and restores the previous
/// values when it goes out of scope, so that a run never leaks its parameters into the next.
class StrategyParameterScope {
 public:
  StrategyParameterScope(StrategyEntry& entry,
                         const std::vector<std::pair<std::string, std::string>>& assignments) {
    entry.describe(table_, "strategy.");
    for (const auto& [name, value] : assignments) {
      const std::string full = name.rfind("strategy.", 0) == 0 ? name : "strategy." + name;
      if (!table_.has(full))
        throw UnknownNameError("strategy parameter '" + name + "' is not a parameter of '" +
                               entry.name() + "'");
      saved_.emplace_back(full, table_.get(full));
      table_.set(full, value);
    }
  }
  ~StrategyParameterScope() {
    for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) {
      try {
        table_.set(it->first, it->second);
      } catch (...) {  // a value that was accepted before is accepted again; never throw here
      }
    }
  }
  StrategyParameterScope(const StrategyParameterScope&) = delete;
  StrategyParameterScope& operator=(const StrategyParameterScope&) = delete;

 private:
  ParameterTable table_;
  std::vector<std::pair<std::string, std::string>> saved_;
};

}  // namespace

RunResult runSimulation(const Scenario& scenario, const StrategyRegistry& strategies,
                        const RunOptions& options) {
  if (!(scenario.minutes > 0.0) || !std::isfinite(scenario.minutes))
    throw InputError("scenario '" + scenario.name + "': minutes must be > 0");
  if (scenario.controller != "swarmplan" && scenario.controller != "base-code")
    throw UnknownNameError("scenario '" + scenario.name + "': behaviour '" + scenario.controller +
                           "' is not a behaviour (known: swarmplan, base-code)");
  Field field = scenario.buildField();
  const std::vector<Pose2> starts = scenario.resolvedStartPoses();
  const CubeLayout layout = placeCubes(field, parseDistribution(scenario.distribution),
                                       scenario.world.cubes, starts, scenario.seed);

  RunResult result;
  result.scenario = scenario.name;
  result.strategy = scenario.strategy;
  result.distribution = scenario.distribution;
  result.noise = scenario.noise;
  result.rovers = static_cast<int>(starts.size());
  result.seed = scenario.seed;
  result.cubesTotal = static_cast<int>(layout.cubes.size());
  result.field = field;
  result.initialCubes = layout.cubes;

  // What the strategies may know of the field: the walls and the zone, and the rocks only when
  // the scenario says they are known. Declared before the world so that it outlives the
  // controllers, which keep a pointer to it.
  const Field knownField =
      scenario.world.obstaclesKnown
          ? field
          : Field::create(field.name(), PolygonWithHoles{field.outer(), {}}, field.zone(),
                          field.name());

  // The shared map and the coverage grid outlive the controllers, which keep a pointer to the
  // map; the result keeps both.
  auto map = std::make_shared<SharedMap>(scenario.world.map.resolution);
  CoverageGrid coverage(field, scenario.world.coverage.resolution);

  // The scenario loader has already applied the noise profile to scenario.world.
  World world(std::move(field), scenario.world, starts, layout.cubes, scenario.seed);
  // The map's listener joins the bus before any rover speaks.
  MapFeeder feeder(world.bus(), *map, coverage,
                   options.recordMapUpdates ? &result.mapUpdates : nullptr);
  // Ground truth for the `oracle` upper bound; every strategy gets the pointer, only that one
  // reads it (SearchStrategy.hpp). No controller calls it after the run, so it may go first.
  const WorldCubeOracle oracle(world);

  StrategyEntry& entry = strategies.get(scenario.strategy);
  {
    StrategyParameterScope scope(entry, scenario.strategyParams);
    std::vector<std::unique_ptr<Controller>> controllers;
    controllers.reserve(starts.size());
    for (std::size_t i = 0; i < starts.size(); ++i) {
      StrategySetup setup;
      setup.id = RoverId{static_cast<int>(i)};
      setup.swarmSize = static_cast<int>(starts.size());
      setup.seed = scenario.seed;
      setup.field = &knownField;
      setup.start = starts[i];
      setup.map = map.get();
      setup.oracle = &oracle;
      BehaviourEnvironment environment;
      environment.knownField = &knownField;
      environment.map = map.get();
      environment.plannerSeed = Rng(scenario.seed, RngCategory::Planner, i).next();
      if (scenario.controller == "base-code") {
        setup.map = nullptr;  // the base code has no shared map
        controllers.push_back(
            std::make_unique<BaseCodeController>(entry.make(setup), scenario.basecode, starts[i]));
      } else {
        controllers.push_back(std::make_unique<BehaviourController>(
            entry.make(setup), scenario.behaviour, starts[i], environment));
      }
    }
    world.setControllers(std::move(controllers));
  }
  world.setFailures(scenario.failures);

  result.tracks.assign(starts.size(), {});
  RunSampler sampler(result, options, coverage);
  StateTimer stateTimer(static_cast<int>(starts.size()));
  world.addObserver(&stateTimer);
  TraceRecorder trace(scenario.world.traceInterval);
  world.addObserver(&feeder);  // first: the sampler reads this tick's coverage
  world.addObserver(&sampler);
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
    result.roverStats.push_back(std::move(s));
  }
  if (options.recordTrace) result.trace = trace.take();
  return result;
}

}  // namespace swarmplan
