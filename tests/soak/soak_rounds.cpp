// soak_rounds: the simulator's soak (docs/RELIABILITY.md, "Soak"). Round k of a run has seed
// FIRST_SEED + k and is a pure function of it: a random field (a rotated star-shaped or
// L-shaped arena, non-convex, with convex rocks, the zone at the origin), 1 to --max-rovers
// rovers, a strategy, a behaviour and a world profile (cycled by the seed, so that any
// strategies x behaviours x profiles consecutive seeds run every combination once), a cube
// distribution, rover failures, bus loss up to --max-loss, GPS outages and camera blackouts.
// Every tick of every round is checked by the InvariantObserver; every --repeat-every-th round
// runs twice and its traces (a row per rover and tick) must be equal byte for byte.
// A round that resolveScenario or the run refuses with an InputError is "refused" (counted and
// printed, not a failure); anything else thrown, a violation or a trace that differs is a
// failure, printed on one line with the command that reproduces it.
//
// Usage: soak_rounds [--first-seed S] [--rounds N] [--max-rovers R] [--rover-seconds B]
//                    [--min-seconds T0] [--max-seconds T1] [--max-loss P] [--repeat-every M]
//                    [--progress K] [--report-slow SECONDS] [--contact-tolerance M]
//                    [--gripper-tolerance M]
// Exit 0: no failure; 1: a failure; 2: bad usage (one line on stderr).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include <unistd.h>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"
#include "swarmplan/sim/InvariantObserver.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

/// What a run of the soak draws from; the command line sets the first group.
struct SoakOptions {
  std::uint64_t firstSeed = 1;
  long rounds = 100;
  int maxRovers = 50;
  /// Rover-seconds of simulated time per round: a round lasts rover_seconds / rovers, within
  /// [minSeconds, maxSeconds] (the soak's cost is about proportional to rover-ticks).
  double roverSeconds = 2000.0;
  double minSeconds = 20.0;
  double maxSeconds = 240.0;
  double maxLoss = 0.5;     ///< bus.loss_probability uniform in [0, maxLoss]
  long repeatEvery = 10;    ///< rounds whose seed is a multiple of this run twice
  long progress = 0;        ///< a progress line every this many rounds (0: none)
  double reportSlow = 0.0;  ///< print rounds that take more CPU seconds than this (0: none)
  /// Refused rounds (an InputError) allowed before the soak fails: a random world the code
  /// refuses by design is not a failure, but a change that refused every round would pass.
  long maxRefused = 0;
  InvariantOptions invariants;  ///< the checker's tolerances (negative: stricter than the World)

  // The field: a star-shaped ring (vertices at radii up to starRadius) or an L (half-sides up to
  // lHalfSide); rocks of radius in [rockMin, rockMax] with clearances from walls, start poses
  // and each other.
  int minStarVertices = 5, maxStarVertices = 24;
  double starRadius = 18.0;
  double lHalfSide = 12.0;
  int maxRocks = 8;
  double rockMin = 0.15, rockMax = 1.2;
  double rockWallClearance = 0.5, rockStartClearance = 0.6, rockRockClearance = 0.5;
  double rockZoneClearance = 0.5;   ///< m from a rock to the zone's corners
  double startWallClearance = 1.0;  ///< m from any start pose to the walls
  int maxCubes = 128;               ///< uniform and clustered rounds: 1 to this many cubes
  int maxFailures = 5;
  /// body.contact_radius uniform in [the default, this]: the behaviours keep a default-sized
  /// rover off the walls and rocks, a bigger one bumps into them (the contact solver's work).
  double maxContactRadius = 0.6;
  double maxOutageRate = 0.05, maxOutageSeconds = 30.0;      ///< GPS
  double maxBlackoutRate = 0.05, maxBlackoutSeconds = 20.0;  ///< camera
};

std::string number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

/// A point rotated by `angle` about the origin.
Vec2 rotated(const Vec2& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

/// The outer ring: a star about the origin (as the partition tests' random fields), or an L (a
/// rectangle with a corner cut out), rotated by a random angle; every start pose at least
/// `startWallClearance` inside. Empty when the draw misses that.
Ring outerRing(Rng& rng, double startRadius, const SoakOptions& o) {
  const double rotation = rng.uniform(0.0, 2.0 * kPi);
  const double inner = startRadius + o.startWallClearance + 0.5;
  Ring ring;
  if (rng.bernoulli(0.5)) {
    const int vertices = o.minStarVertices + static_cast<int>(rng.below(static_cast<std::uint64_t>(
                                                 o.maxStarVertices - o.minStarVertices + 1)));
    const double radius = rng.uniform(inner / 0.7, std::max(inner / 0.7, o.starRadius));
    std::vector<double> steps;
    double sum = 0.0;
    for (int i = 0; i < vertices; ++i) sum += steps.emplace_back(rng.uniform(0.5, 1.5));
    double angle = rotation;
    for (int i = 0; i < vertices; ++i) {
      const double r = rng.uniform(std::max(inner, 0.5 * radius), radius);
      ring.emplace_back(r * std::cos(angle), r * std::sin(angle));
      angle += 2.0 * kPi * steps[static_cast<std::size_t>(i)] / sum;
    }
  } else {
    auto side = [&] { return rng.uniform(inner + 1.0, std::max(inner + 1.0, o.lHalfSide)); };
    const double east = side(), west = side(), north = side(), south = side();
    // The corner cut out of the north-east: from (cx, cy) to the corner.
    const double cx = rng.uniform(inner, east - 0.5), cy = rng.uniform(inner, north - 0.5);
    for (const Vec2& p : {Vec2(-west, -south), Vec2(east, -south), Vec2(east, cy), Vec2(cx, cy),
                          Vec2(cx, north), Vec2(-west, north)})
      ring.push_back(rotated(p, rotation));
  }
  return ring;
}

/// The round's field: the outer ring and up to maxRocks rocks, the zone at the origin.
Field soakField(Rng& rng, const std::vector<Pose2>& starts, const SoakOptions& o,
                const std::string& name) {
  double startRadius = 0.0;
  for (const Pose2& p : starts) startRadius = std::max(startRadius, p.position.norm());
  PolygonWithHoles region;
  for (int attempt = 0; attempt < 100; ++attempt) {
    region.outer = outerRing(rng, startRadius, o);
    bool clear = true;
    for (const Pose2& p : starts)
      clear = clear && contains(region.outer, p.position) &&
              distanceToBoundary(region.outer, p.position) >= o.startWallClearance;
    if (clear) break;
    region.outer.clear();
  }
  if (region.outer.empty())
    throw InputError(name + ": no outer ring clear of the start poses in 100 draws");
  Vec2 lo = region.outer.front(), hi = lo;
  for (const Vec2& p : region.outer) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  struct Disc {
    Vec2 c;
    double r;
  };
  std::vector<Disc> rocks;
  const double zoneHalfDiagonal = std::sqrt(0.5) * ArenaParams{}.zoneSide;
  const int wanted = static_cast<int>(rng.below(static_cast<std::uint64_t>(o.maxRocks + 1)));
  for (int attempt = 0; attempt < 400 && static_cast<int>(rocks.size()) < wanted; ++attempt) {
    const Disc d{Vec2(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y())),
                 rng.uniform(o.rockMin, o.rockMax)};
    bool clear = contains(region.outer, d.c) &&
                 distanceToBoundary(region.outer, d.c) > d.r + o.rockWallClearance;
    // A few rovers' start poses leave most of the ground round the zone free: keep off it too.
    clear = clear && d.c.norm() > d.r + zoneHalfDiagonal + o.rockZoneClearance;
    for (const Pose2& p : starts)
      clear =
          clear && (p.position - d.c).norm() > d.r + o.rockStartClearance + o.startWallClearance;
    for (const Disc& other : rocks)
      clear = clear && (other.c - d.c).norm() > other.r + d.r + o.rockRockClearance;
    if (!clear) continue;
    rocks.push_back(d);
    region.holes.push_back(
        regularPolygon(d.c, d.r, 3 + static_cast<int>(rng.below(6)), rng.uniform(0.0, kPi)));
  }
  return Field::create(name, std::move(region),
                       CollectionZone{Vec2::Zero(), ArenaParams{}.zoneSide});
}

/// One round: what resolveScenario is given, and a line that says what it is.
struct Round {
  std::uint64_t seed = 0;
  ScenarioSource source;
  ScenarioOverrides overrides;
  std::string summary;
  double seconds = 0.0;
};

Round makeRound(std::uint64_t seed, const SoakOptions& o,
                const std::vector<std::string>& strategies,
                const std::vector<std::string>& profiles) {
  Round round;
  round.seed = seed;
  Rng rng(seed, RngCategory::Layout, 0x50a4);
  const std::vector<std::string>& behaviours = behaviourNames();
  const std::uint64_t ns = strategies.size(), nb = behaviours.size();
  const std::string strategy = strategies[seed % ns];
  const std::string behaviour = behaviours[(seed / ns) % nb];
  const std::string profile = profiles[(seed / (ns * nb)) % profiles.size()];
  const int rovers = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(o.maxRovers)));
  round.seconds = std::clamp(o.roverSeconds / rovers, o.minSeconds, o.maxSeconds);

  Scenario base;
  base.name = "soak-" + std::to_string(seed);
  base.rovers = rovers;
  base.customField = soakField(rng, swarmathonStartPoses(rovers, base.arena.start), o, base.name);
  round.source.origin = base.name;
  round.source.base = base;

  static const char* const kDistributions[] = {"uniform", "clustered", "power-law"};
  ScenarioOverrides& v = round.overrides;
  v.profile = profile;
  v.strategy = strategy;
  v.behaviour = behaviour;
  v.distribution = kDistributions[rng.below(3)];
  v.rovers = rovers;
  v.minutes = round.seconds / 60.0;
  v.seed = seed;
  const int failures =
      static_cast<int>(rng.below(static_cast<std::uint64_t>(std::min(rovers, o.maxFailures) + 1)));
  for (int k = 0; k < failures; ++k)
    v.failures.push_back(
        RoverFailure{static_cast<int>(rng.below(static_cast<std::uint64_t>(rovers))),
                     rng.uniform(0.0, round.seconds)});
  auto param = [&v](const std::string& name, double value) {
    v.params.push_back(name + "=" + number(value));
  };
  param("cubes.count", static_cast<double>(1 + rng.below(static_cast<std::uint64_t>(o.maxCubes))));
  param("bus.loss_probability", rng.uniform(0.0, o.maxLoss));
  param("body.contact_radius", rng.uniform(RoverBodyParams{}.contactRadius, o.maxContactRadius));
  param("gps.outage_rate", rng.uniform(0.0, o.maxOutageRate));
  param("gps.outage_duration", rng.uniform(0.0, o.maxOutageSeconds));
  param("camera.blackout_rate", rng.uniform(0.0, o.maxBlackoutRate));
  param("camera.blackout_duration", rng.uniform(0.0, o.maxBlackoutSeconds));
  param("world.trace_interval", 0.0);  // a trace row per rover and tick

  std::ostringstream s;
  s << strategy << ", " << behaviour << ", " << profile << ", " << rovers << " rovers, "
    << *v.distribution << ", " << base.customField->region().holes.size() << " rocks, " << failures
    << " failures, " << round.seconds << " s";
  round.summary = s.str();
  return round;
}

/// The first line where two traces differ, for the failure's message.
std::string firstDifference(const std::string& a, const std::string& b) {
  std::size_t line = 1, start = 0;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) {
      return "line " + std::to_string(line) + ": '" + a.substr(start, a.find('\n', start) - start) +
             "' then '" + b.substr(start, b.find('\n', start) - start) + "'";
    }
    if (a[i] == '\n') {
      ++line;
      start = i + 1;
    }
  }
  return "one trace is a prefix of the other (" + std::to_string(a.size()) + " and " +
         std::to_string(b.size()) + " bytes)";
}

// What a crash prints: the round being run (set before each round; a signal handler may only
// write a prepared buffer).
char gCrashLine[512] = "soak: crashed before the first round\n";

extern "C" void onCrash(int signal) {
  (void)!write(2, gCrashLine, std::strlen(gCrashLine));
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

struct Totals {
  long rounds = 0, refused = 0, failures = 0, compared = 0;
  long roverTicks = 0;
  long contacts = 0;  ///< rover-ticks in contact with a wall or rock (the World's count)
};

void runRound(const Round& round, const StrategyRegistry& registry, const SoakOptions& o,
              Totals& totals) {
  const std::string reproduce =
      "soak_rounds --first-seed " + std::to_string(round.seed) + " --rounds 1";
  auto failure = [&](const std::string& what) {
    ++totals.failures;
    std::cout << "FAIL seed " << round.seed << " (" << round.summary << "): " << what
              << "; reproduce: " << reproduce << std::endl;
  };
  std::snprintf(gCrashLine, sizeof gCrashLine, "FAIL seed %llu (%s): crashed; reproduce: %s\n",
                static_cast<unsigned long long>(round.seed), round.summary.c_str(),
                reproduce.c_str());
  const bool compare =
      o.repeatEvery > 0 && round.seed % static_cast<std::uint64_t>(o.repeatEvery) == 0;
  ++totals.rounds;
  try {
    const Scenario scenario = resolveScenario(round.source, round.overrides, &registry);
    InvariantObserver checker(o.invariants);
    RunOptions options;
    options.recordTrace = compare;
    options.recordTracks = false;
    options.observers.push_back(&checker);
    const RunResult first = runSimulation(scenario, registry, options);
    totals.roverTicks += checker.roverTicksChecked();
    totals.contacts += first.contacts.wall + first.contacts.rock;
    for (const InvariantViolation& v : checker.violations()) failure(describeViolation(v));
    if (checker.violationCount() > static_cast<long>(checker.violations().size()))
      failure(std::to_string(checker.violationCount() -
                             static_cast<long>(checker.violations().size())) +
              " more violations");
    if (std::abs(first.simSeconds - round.seconds) > scenario.world.tick)
      failure("the round ended at " + number(first.simSeconds) + " s, not " +
              number(round.seconds));
    if (compare) {
      RunOptions again;
      again.recordTracks = false;
      const RunResult second = runSimulation(scenario, registry, again);
      ++totals.compared;
      if (std::count(first.trace.begin(), first.trace.end(), '\n') < 2)
        failure("the trace has no rows");  // its header alone
      if (first.trace != second.trace)
        failure("the same seed gave another trace: " + firstDifference(first.trace, second.trace));
    }
  } catch (const InputError& e) {  // UnknownNameError included: a refusal by design
    ++totals.refused;
    std::cout << "REFUSED seed " << round.seed << " (" << round.summary << "): " << e.what()
              << std::endl;
  } catch (const std::exception& e) {
    failure(std::string("threw ") + typeid(e).name() + ": " + e.what());
  }
}

[[noreturn]] void usage(const std::string& what) {
  std::cerr << "soak_rounds: " << what
            << " (usage: soak_rounds [--first-seed S] [--rounds N] [--max-rovers R] "
               "[--rover-seconds B] [--min-seconds T0] [--max-seconds T1] [--max-loss P] "
               "[--repeat-every M] [--progress K] [--report-slow SECONDS] [--max-refused N] "
               "[--contact-tolerance M] [--gripper-tolerance M])"
            << std::endl;
  std::exit(2);
}

template <class T>
T parse(std::string_view flag, std::string_view text, T lo, T hi) {
  T value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !(value >= lo) || !(value <= hi))
    usage(std::string(flag) + " '" + std::string(text) + "': expected a number in [" +
          number(static_cast<double>(lo)) + ", " + number(static_cast<double>(hi)) + "]");
  return value;
}

SoakOptions parseOptions(int argc, char** argv) {
  SoakOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (i + 1 >= argc) usage(std::string(flag) + " needs a value");
    const std::string_view value = argv[++i];
    if (flag == "--first-seed")
      o.firstSeed = parse<std::uint64_t>(flag, value, 0, UINT64_MAX / 2);
    else if (flag == "--rounds")
      o.rounds = parse<long>(flag, value, 0, 100000000L);
    else if (flag == "--max-rovers")
      o.maxRovers = parse<int>(flag, value, 1, 1000);
    else if (flag == "--rover-seconds")
      o.roverSeconds = parse<double>(flag, value, 1.0, 1e7);
    else if (flag == "--min-seconds")
      o.minSeconds = parse<double>(flag, value, 1.0, 1e5);
    else if (flag == "--max-seconds")
      o.maxSeconds = parse<double>(flag, value, 1.0, 1e5);
    else if (flag == "--max-loss")
      o.maxLoss = parse<double>(flag, value, 0.0, 1.0);
    else if (flag == "--repeat-every")
      o.repeatEvery = parse<long>(flag, value, 0, 100000000L);
    else if (flag == "--progress")
      o.progress = parse<long>(flag, value, 0, 100000000L);
    else if (flag == "--max-refused")
      o.maxRefused = parse<long>(flag, value, 0, 100000000L);
    else if (flag == "--report-slow")
      o.reportSlow = parse<double>(flag, value, 0.0, 1e6);
    else if (flag == "--contact-tolerance")
      o.invariants.contactTolerance = parse<double>(flag, value, -1.0, 1.0);
    else if (flag == "--gripper-tolerance")
      o.invariants.gripperTolerance = parse<double>(flag, value, -1.0, 1.0);
    else
      usage("unknown option '" + std::string(flag) + "'");
  }
  if (o.minSeconds > o.maxSeconds) usage("--min-seconds is more than --max-seconds");
  return o;
}

int soak(int argc, char** argv) {
  const SoakOptions o = parseOptions(argc, argv);
  for (int s : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL}) std::signal(s, onCrash);
  const StrategyRegistry registry = builtinStrategies();
  const std::vector<std::string> strategies = registry.names();
  std::vector<std::string> profiles;
  for (const WorldProfile& p : worldProfiles()) profiles.push_back(p.name);

  Totals totals;
  const std::clock_t cpu0 = std::clock();
  for (long k = 0; k < o.rounds; ++k) {
    const std::uint64_t seed = o.firstSeed + static_cast<std::uint64_t>(k);
    const std::clock_t start = std::clock();
    try {
      const Round round = makeRound(seed, o, strategies, profiles);
      runRound(round, registry, o, totals);
      const double used = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
      if (o.reportSlow > 0.0 && used > o.reportSlow)
        std::cout << "SLOW seed " << seed << " (" << round.summary << "): " << used << " CPU s"
                  << std::endl;
    } catch (const InputError& e) {  // the round's own draw (the field) refused
      ++totals.rounds;
      ++totals.refused;
      std::cout << "REFUSED seed " << seed << ": " << e.what() << std::endl;
    }
    if (o.progress > 0 && (k + 1) % o.progress == 0)
      std::cerr << "soak: " << k + 1 << " of " << o.rounds << " rounds, " << totals.failures
                << " failures" << std::endl;
  }
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::cout << "soak: " << totals.rounds << " rounds from seed " << o.firstSeed << " ("
            << totals.refused << " refused), " << totals.roverTicks << " rover-ticks checked ("
            << totals.contacts << " in contact with a wall or rock), " << totals.compared
            << " traces compared, " << totals.failures << " failures, " << std::fixed
            << std::setprecision(1) << cpu << " CPU s" << std::endl;
  if (totals.refused > o.maxRefused)
    std::cout << "FAIL " << totals.refused << " rounds refused, more than --max-refused "
              << o.maxRefused << std::endl;
  return totals.failures == 0 && totals.refused <= o.maxRefused ? 0 : 1;
}

}  // namespace
}  // namespace swarmplan

int main(int argc, char** argv) {
  return swarmplan::soak(argc, argv);
}
