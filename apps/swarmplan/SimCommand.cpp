// `swarmplan sim`: load a scenario, apply the command line on top, run one round, and write
// summary.json, trace.csv and (with --picture) run.png into an output directory, all or nothing.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "Commands.hpp"
#include "OutputDir.hpp"
#include "RunReplayPage.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/maps/SeedOption.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/render/CoveragePicture.hpp"
#include "swarmplan/render/RunPicture.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/sim/CubeLayout.hpp"
#include "swarmplan/sim/ReplayRecorder.hpp"
#include "swarmplan/sim/Simulation.hpp"
#include "swarmplan/sim/TickPool.hpp"
#include "swarmplan/viewer/ReplayFile.hpp"

#ifndef SWARMPLAN_VERSION
#define SWARMPLAN_VERSION "unknown"
#endif

namespace swarmplan::cli {

namespace {

// What the command line says. Options that were not given (count() == 0) keep the scenario's
// values, so every option is read through its CLI::Option.
struct SimOptions {
  std::string scenario = "swarmathon-prelim";
  std::string strategy;
  std::string distribution;
  std::string layout;
  std::string profile;
  std::string behaviour;
  int rovers = 0;
  double minutes = 0.0;
  int threads = 1;
  std::string seed;
  std::string out;
  bool picture = false;
  bool replay = false;
  std::vector<std::string> params;
  std::vector<std::string> failures;

  CLI::Option* strategyOpt = nullptr;
  CLI::Option* distributionOpt = nullptr;
  CLI::Option* layoutOpt = nullptr;
  CLI::Option* profileOpt = nullptr;
  CLI::Option* behaviourOpt = nullptr;
  CLI::Option* roversOpt = nullptr;
  CLI::Option* minutesOpt = nullptr;
  CLI::Option* seedOpt = nullptr;
};

bool given(const CLI::Option* opt) {
  return opt != nullptr && opt->count() > 0;
}

// The command line as the levels 2, 4 and 5 of resolveScenario (ScenarioResolver.hpp).
ScenarioOverrides overridesOf(const SimOptions& o) {
  ScenarioOverrides v;
  if (given(o.profileOpt)) v.profile = o.profile;
  if (given(o.behaviourOpt)) v.behaviour = o.behaviour;
  if (given(o.strategyOpt)) v.strategy = o.strategy;
  if (given(o.distributionOpt)) v.distribution = o.distribution;
  if (given(o.layoutOpt)) v.layout = o.layout;
  if (given(o.roversOpt)) v.rovers = o.rovers;
  if (given(o.minutesOpt)) v.minutes = o.minutes;
  if (given(o.seedOpt)) v.seed = parseSeedOption(o.seed);
  for (const std::string& f : o.failures) {
    try {
      v.failures.push_back(parseRoverFailure(f));
    } catch (const InputError& e) {
      throw InputError(std::string("--fail ") + e.what());
    }
  }
  v.params = o.params;
  return v;
}

nlohmann::ordered_json parameterValues(const ParameterTable& table) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const ParameterTable::Entry& e : table.entries()) {
    std::visit([&](auto* p) { out[e.name] = *p; }, e.value);
  }
  return out;
}

nlohmann::ordered_json summaryJson(const RunResult& run, const Scenario& scenario,
                                   const StrategyEntry& entry, double wallSeconds, int threads) {
  nlohmann::ordered_json j;
  j["scenario"] = run.scenario.empty() ? scenario.name : run.scenario;
  j["strategy"] = scenario.strategy;
  j["distribution"] = scenario.distribution;
  // The layout file the cubes and rocks came from (null: drawn from the distribution).
  if (scenario.layout)
    j["layout"] = {{"file", scenario.layout->source},
                   {"cubes", scenario.layout->cubes.size()},
                   {"rocks", scenario.layout->rocks.size()},
                   {"unrecognised", scenario.layout->unrecognised}};
  else
    j["layout"] = nullptr;
  j["noise"] = scenario.profile;
  j["behaviour"] = scenario.controller;
  j["rovers"] = scenario.rovers;
  j["seed"] = scenario.seed;
  j["minutes"] = scenario.minutes;
  j["sim_seconds"] = run.simSeconds;
  j["wall_seconds"] = wallSeconds;
  j["threads"] = threads;  // how wall_seconds was run; no other value depends on it
  j["cubes_total"] = run.cubesTotal;
  j["collected"] = run.collected;
  nlohmann::ordered_json over = nlohmann::ordered_json::array();
  for (const auto& [seconds, count] : run.collectedOverTime) over.push_back({seconds, count});
  j["collected_over_time"] = over;
  j["coverage"] = run.coverage;
  nlohmann::ordered_json coverage = nlohmann::ordered_json::array();
  for (const auto& [seconds, fraction] : run.coverageOverTime)
    coverage.push_back({seconds, fraction});
  j["coverage_over_time"] = coverage;
  if (run.map)
    j["map"] = {{"visited_cells", run.map->visitedCells()},
                {"obstacle_cells", run.map->obstacleCells()},
                {"resolution", run.map->resolution()},
                {"echoes", run.mapWriter.echoes},
                {"echoes_of_rovers", run.mapWriter.peerEchoes},
                {"echoes_of_walls", run.mapWriter.wallEchoes},
                {"echoes_recorded", run.mapWriter.recorded}};
  nlohmann::ordered_json stats = nlohmann::ordered_json::array();
  // Where the round's time went: per rover and summed over the swarm, seconds per state and
  // visits (seconds / visits is a visit's mean length: a pickup, a drop-off).
  for (const RoverStats& s : run.roverStats) {
    nlohmann::ordered_json time = nlohmann::ordered_json::object();
    for (const StateTime& st : s.stateTime)
      time[st.state] = {{"seconds", st.seconds}, {"visits", st.episodes}};
    stats.push_back({{"id", s.id},
                     {"distance_m", s.distance},
                     {"pickups", s.pickups},
                     {"failed_grabs", s.failedGrabs},
                     {"grab_attempts", s.pickups + s.failedGrabs},
                     {"dropoffs", s.dropoffs},
                     {"slips", s.slips},
                     {"pile_stucks", s.pileStucks},
                     {"stuck_seconds", s.stuckSeconds},
                     {"relocations", s.relocations},
                     {"time_use", time},
                     {"final_state", s.finalState}});
    if (s.calibration) {
      // docs/FORMATS.md: the rover's frame estimates against the truth, over time and at the end.
      const RoverCalibration& c = *s.calibration;
      auto sample = [](const CalibrationSample& x) {
        return nlohmann::ordered_json{{"t", x.t},
                                      {"heading_error_deg", x.headingErrorDeg},
                                      {"rotation_error_deg", x.rotationErrorDeg},
                                      {"home_error_m", x.homeErrorM}};
      };
      nlohmann::ordered_json overTime = nlohmann::ordered_json::array();
      for (const CalibrationSample& x : c.overTime)
        overTime.push_back({x.t, x.headingErrorDeg, x.rotationErrorDeg, x.homeErrorM});
      nlohmann::ordered_json calibration = sample(c.end);
      calibration.erase("t");
      calibration["estimated"] = c.estimated;
      calibration["team_heard"] = c.teamHeard;
      calibration["over_time"] = overTime;
      stats.back()["calibration"] = calibration;
    }
  }
  j["rovers_stats"] = stats;
  const std::vector<StateTime> swarm = swarmTimeUse(run.roverStats);
  double roverSeconds = 0.0;
  for (const StateTime& st : swarm) roverSeconds += st.seconds;
  nlohmann::ordered_json timeUse = nlohmann::ordered_json::object();
  for (const StateTime& st : swarm)
    timeUse[st.state] = {{"seconds", st.seconds},
                         {"share", roverSeconds > 0.0 ? st.seconds / roverSeconds : 0.0},
                         {"visits", st.episodes},
                         {"mean_visit_seconds", st.episodes > 0 ? st.seconds / st.episodes : 0.0}};
  j["time_use"] = timeUse;
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (const RoverFailure& f : scenario.failures)
    failures.push_back({{"rover", f.rover}, {"at", f.at}});
  j["failures"] = failures;
  j["contacts"] = {{"wall", run.contacts.wall},
                   {"rover", run.contacts.rover},
                   {"rock", run.contacts.rock},
                   {"rock_while_carrying", run.contacts.rockWhileCarrying}};
  // Every parameter the run was a function of: the scenario's table and the strategy's.
  Scenario copy = scenario;
  ParameterTable table;
  copy.describe(table);
  nlohmann::ordered_json params = parameterValues(table);
  const std::unique_ptr<StrategyParameters> strategyParams =
      entry.parameters(scenario.strategyParams);
  ParameterTable strategyTable;
  strategyParams->describe(strategyTable, "strategy.");
  const nlohmann::ordered_json strategyValues = parameterValues(strategyTable);
  for (const auto& item : strategyValues.items()) params[item.key()] = item.value();
  j["parameters"] = params;
  j["version"] = SWARMPLAN_VERSION;
  return j;
}

void runSimCommand(const SimOptions& o) {
  const StrategyRegistry strategies = builtinStrategies();
  const Scenario scenario =
      resolveScenario(readScenarioSource(o.scenario), overridesOf(o), &strategies);
  const StrategyEntry& entry = strategies.get(scenario.strategy);
  if (scenario.layout) {
    const std::string warning = unrecognisedWarning(*scenario.layout);
    if (!warning.empty()) std::cerr << "swarmplan: warning: " << oneLine(warning) << "\n";
  }

  // Created before the run so that an unusable --out fails fast; removed again on any error.
  OutputDir out(o.out);

  RunOptions runOptions;
  runOptions.recordTrace = true;
  runOptions.recordTracks = o.picture;
  // More threads than CPUs would only take turns on them (and be slower than one).
  const int cpus = TickPool::availableCpus();
  if (o.threads > cpus) {
    std::cerr << "swarmplan: warning: --threads " << o.threads << ": this process may use " << cpus
              << " CPU" << (cpus == 1 ? "" : "s") << "; running " << cpus << "\n";
  }
  const int threads = std::min(o.threads, cpus);
  runOptions.threads = threads;
  ReplayRecorder replay;
  if (o.replay) {
    runOptions.observers.push_back(&replay);
    runOptions.recordMapUpdates = true;
  }
  // The only clock read in swarmplan: how long the run took, for summary.json.
  const auto started = std::chrono::steady_clock::now();
  const RunResult run = runSimulation(scenario, strategies, runOptions);
  const double wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const std::string summary =
      summaryJson(run, scenario, entry, wallSeconds, threads).dump(2) + "\n";
  out.write("summary.json", summary);
  out.write("trace.csv", run.trace);
  if (o.replay) {
    replay.addMapUpdates(run.mapUpdates, *run.map);
    out.write("replay.bin", viewer::encodeReplay(replay.log()));
    out.write("replay.html",
              runReplayPage(summary, run.trace, "trace.csv", *run.field, &replay.log()));
  }
  // The shared map and the coverage grid, so that `swarmplan map --run DIR` can draw them again.
  const CoverageScene scene = CoverageScene::ofRun(run);
  if (run.map) run.map->save(out.file("map.bt").string());
  if (run.coverageGrid) run.coverageGrid->save(out.file("coverage.json").string(), scene.label);
  if (o.picture) {
    RunPictureOptions pictureOptions;
    pictureOptions.startPoses = scenario.resolvedStartPoses();
    pictureOptions.cubeSide = scenario.world.cubes.size;
    RunPicture(pictureOptions).save(run, out.file("run.png").string());
    CoveragePicture().save(scene, out.file("coverage.png").string());
  }
  out.commit();

  std::cout << "swarmplan sim: " << scenario.name << ", " << scenario.strategy << ", "
            << scenario.rovers << " rovers, " << scenario.minutes << " min, seed " << scenario.seed
            << ": collected " << run.collected << "/" << run.cubesTotal << " cubes (" << wallSeconds
            << " s wall)\n"
            << "camera coverage " << 100.0 * run.coverage << "% of the free area\n"
            << "results in " << out.target().string()
            << "/ (summary.json, trace.csv, map.bt, coverage.json"
            << (o.picture ? ", run.png, coverage.png" : "")
            << (o.replay ? ", replay.bin, replay.html" : "") << ")\n";
}

}  // namespace

void addSimCommand(CLI::App& app) {
  auto options = std::make_shared<SimOptions>();
  CLI::App* sim = app.add_subcommand(
      "sim", "Simulate one round: a swarm of rovers searching for cubes and bringing them home.");
  sim->footer(
      "Options that are not given keep the scenario's values. Parameter names for --param:\n"
      "`swarmplan scenarios --parameters` (world, behaviour, arena) and `swarmplan strategies`\n"
      "(strategy.*). Writes DIR/summary.json, DIR/trace.csv, DIR/map.bt (the shared map, OctoMap)\n"
      "and DIR/coverage.json (camera coverage); with --picture also DIR/run.png and\n"
      "DIR/coverage.png (`swarmplan map --run DIR` draws the latter again); with --replay\n"
      "also DIR/replay.bin and DIR/replay.html, a page that plays the round in a browser\n"
      "(docs/VIEWER.md; `swarmplan view --run DIR` makes it again);\n"
      "on any error nothing is written and an existing DIR is left as it was.");
  SimOptions& o = *options;
  sim->add_option("--scenario", o.scenario,
                  "a preset name (see `swarmplan scenarios`) or a YAML scenario file")
      ->type_name("NAME|FILE")
      ->capture_default_str();
  o.strategyOpt = sim->add_option("--strategy", o.strategy,
                                  "search strategy by name (see `swarmplan strategies`)")
                      ->type_name("NAME");
  o.distributionOpt = sim->add_option("--distribution", o.distribution,
                                      "cube layout: uniform, clustered or power-law")
                          ->type_name("NAME");
  o.layoutOpt = sim->add_option("--layout", o.layout,
                                "cubes and rocks from a file instead of a distribution: a Gazebo "
                                "world (.world, .sdf) or a kind,x,y[,yaw,size] CSV "
                                "(`swarmplan layout FILE` shows what it holds)")
                    ->type_name("FILE");
  o.roversOpt =
      sim->add_option("--rovers", o.rovers, "number of rovers (at least 1)")->type_name("N");
  o.minutesOpt = sim->add_option("--minutes", o.minutes, "length of the round in minutes (> 0)")
                     ->type_name("M");
  o.seedOpt = sim->add_option("--seed", o.seed,
                              "run seed, an integer >= 0; the same seed gives the same trace")
                  ->type_name("S");
  o.profileOpt =
      sim->add_option("--profile,--noise", o.profile,
                      "world profile: swarmathon (the default), ideal, gazebo or physical; "
                      "`swarmplan scenarios --profiles` lists them (--noise is its "
                      "older name)")
          ->type_name("NAME");
  o.behaviourOpt = sim->add_option("--behaviour", o.behaviour,
                                   "the rovers' controller: swarmplan (default) or base-code "
                                   "(the competition's base code, basecode.* parameters)")
                       ->type_name("NAME");
  sim->add_option("--threads", o.threads,
                  "threads sharing each tick, 1 to 256 (default 1): the same outputs for any "
                  "count; worth it from a few hundred rovers on")
      ->type_name("N")
      ->check(CLI::Range(1, 256));
  sim->add_option("--out", o.out, "output directory (replaced only when the run succeeds)")
      ->type_name("DIR")
      ->required();
  sim->add_flag("--picture", o.picture,
                "also draw the round into DIR/run.png and its coverage into DIR/coverage.png");
  sim->add_flag("--replay", o.replay,
                "also write DIR/replay.html, a self-contained page that plays the round, and the "
                "data it is made of, DIR/replay.bin (docs/VIEWER.md)");
  sim->add_option("--param", o.params,
                  "name=value, repeatable: set any scenario parameter, or strategy.NAME=VALUE "
                  "for the strategy's own")
      ->type_name("NAME=VALUE");
  sim->add_option("--fail", o.failures,
                  "ROVER@SECONDS, repeatable: rover ROVER (0-based, as in trace.csv) stops for "
                  "good at that time; added to the scenario's failures")
      ->type_name("ROVER@SECONDS");
  // A repeated option takes its last value, so that a script can append overrides.
  for (CLI::Option* opt : {o.strategyOpt, o.distributionOpt, o.layoutOpt, o.roversOpt, o.minutesOpt,
                           o.seedOpt, o.profileOpt, o.behaviourOpt})
    opt->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sim->callback([options] { runSimCommand(*options); });
}

}  // namespace swarmplan::cli
