// `swarmplan path`: plan a collision-free path for one rover from a point to a point through a
// field (walls and rocks grown by a clearance) and write it as a GeoJSON LineString, in WGS84
// (RFC 7946: longitude, latitude) when the field came in geographic coordinates, else in local
// field-frame metres, optionally with a picture. Outputs are written only for an exact path,
// each one atomically and all of them or none. Exit codes: 0 a path was found; 3 no path
// (approximate, timeout, invalid start or goal: the outcome is printed, nothing is written);
// 2 bad input (main()).
#include <CLI/CLI.hpp>

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "Commands.hpp"
#include "FieldOptions.hpp"
#include "StagedFiles.hpp"
#include "swarmplan/formats/GeoJsonPosition.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/SeedOption.hpp"
#include "swarmplan/planners/path/PathPlanner.hpp"
#include "swarmplan/render/Canvas.hpp"
#include "swarmplan/render/NumberText.hpp"
#include "swarmplan/scenario/WorldParams.hpp"

namespace swarmplan::cli {

namespace {

struct PathArgs {
  FieldArgs field;
  std::string from;
  std::string to;
  double clearance = 0.0;
  std::string planner = "RRTConnect";
  std::string seed = "1";
  long budget = PathPlannerOptions{}.workBudget;
  double timeLimit = 30.0;
  std::string out = "path.geojson";
  std::string picture;
  const CLI::Option* clearanceOpt = nullptr;
};

/// "X,Y" in metres; throws InputError naming the option.
Vec2 parsePoint(const std::string& option, const std::string& text) {
  const std::size_t comma = text.find(',');
  auto number = [&](const std::string& part) {
    const char* begin = part.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (part.empty() || end != begin + part.size() || errno != 0 || !std::isfinite(v))
      throw InputError(option + " '" + text + "': expected X,Y in metres, e.g. 1.5,-2");
    return v;
  };
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw InputError(option + " '" + text + "': expected X,Y in metres, e.g. 1.5,-2");
  return {number(text.substr(0, comma)), number(text.substr(comma + 1))};
}

/// The path as a GeoJSON Feature: through the datum in WGS84 longitude, latitude (the plan
/// exporters' positions), else in field-frame metres as they come.
std::string pathGeoJson(const PathResult& r, const Field& field, const PathPlannerOptions& o,
                        std::uint64_t seed, const std::optional<Datum>& datum) {
  nlohmann::ordered_json coordinates = nlohmann::ordered_json::array();
  std::optional<LocalTangentPlane> plane;
  if (datum) plane.emplace(*datum);
  for (const Vec2& p : r.waypoints) {
    if (plane) {
      const std::array<double, 2> g = geoJsonPosition(*plane, p);
      coordinates.push_back({g[0], g[1]});
    } else {
      coordinates.push_back({p.x(), p.y()});
    }
  }
  nlohmann::ordered_json properties;
  properties["frame"] = plane ? "WGS84 longitude, latitude in degrees" : "field ENU metres";
  if (datum)  // the origin of --from and --to: where the file's metres were
    properties["datum"] = {{"latitude", datum->latitude},
                           {"longitude", datum->longitude},
                           {"altitude", datum->altitude}};
  properties["field"] = field.name();
  properties["outcome"] = std::string(toString(r.outcome));
  properties["length_m"] = r.length;
  properties["planner"] = o.planner;
  properties["clearance_m"] = o.clearance;
  properties["seed"] = seed;
  properties["work"] = r.work;
  nlohmann::ordered_json j;
  j["type"] = "Feature";
  j["properties"] = properties;
  j["geometry"] = {{"type", "LineString"}, {"coordinates", coordinates}};
  return j.dump(2) + "\n";
}

void drawPath(const std::string& file, const Field& field, const PathResult& r,
              const PathPlannerOptions& o, const Vec2& from, const Vec2& to) {
  Box2 box = field.bounds();
  const Vec2 pad(0.3, 0.3);
  box.min -= pad;
  box.max += pad;
  Canvas canvas(file, box, 900, 60);
  const Colour ink{0.1, 0.1, 0.1, 1}, band{0.85, 0.35, 0.2, 0.25}, route{0.1, 0.35, 0.8, 1};
  canvas.fillBackground({1, 1, 1, 1});
  canvas.fillPolygon(field.region(), {0.93, 0.93, 0.93, 1});
  // The clearance: a band of that half-width along every wall and rock edge.
  const double bandPx = canvas.metresToPx(2.0 * o.clearance);
  canvas.strokeRing(field.outer(), band, bandPx);
  for (const Ring& h : field.holes()) {
    canvas.strokeRing(h, band, bandPx);
    canvas.fillRing(h, {0.45, 0.4, 0.35, 1});
    canvas.strokeRing(h, ink, 1.0);
  }
  canvas.strokeRing(field.outer(), ink, 2.5);
  if (field.hasZone()) canvas.fillRing(field.zone().ring(), {0.15, 0.15, 0.15, 0.35});
  canvas.polyline(r.waypoints, route, 2.5);
  for (const Vec2& w : r.waypoints) canvas.dot(w, 3.0, route);
  canvas.dot(from, 6.0, {0.1, 0.6, 0.2, 1});
  canvas.dot(to, 6.0, {0.8, 0.1, 0.1, 1});
  canvas.caption(0, "path " + std::string(toString(r.outcome)) + ", " + fixedText(r.length, 2) +
                        " m, " + std::to_string(r.waypoints.size()) + " waypoints; " + o.planner +
                        ", clearance " + fixedText(o.clearance, 3) + " m");
  canvas.legendItem(0, {0.1, 0.6, 0.2, 1}, "start");
  canvas.legendItem(1, {0.8, 0.1, 0.1, 1}, "goal");
  canvas.legendItem(2, band, "clearance");
  canvas.save();
}

void runPath(const PathArgs& a) {
  namespace fs = std::filesystem;
  // Everything that can be checked before planning is checked first.
  if (a.out.empty()) throw InputError("--out: empty file name");
  if (!a.picture.empty()) {
    const std::string ext = fs::path(a.picture).extension().string();
    if (ext != ".png" && ext != ".svg")
      throw InputError("--picture '" + a.picture + "': the name must end in .png or .svg");
    std::error_code e1, e2;
    if (fs::weakly_canonical(a.picture, e1) == fs::weakly_canonical(a.out, e2))
      throw InputError("--picture '" + a.picture + "': the same file as --out");
  }
  for (const std::string& file : {a.out, a.picture}) {
    if (file.empty()) continue;
    const fs::path parent = fs::path(file).parent_path();
    std::error_code ec;
    if (!parent.empty() && !fs::is_directory(parent, ec))
      throw InputError("'" + file + "': the folder " + parent.string() + " does not exist");
  }
  const Vec2 from = parsePoint("--from", a.from);
  const Vec2 to = parsePoint("--to", a.to);
  const std::uint64_t seed = parseSeedOption(a.seed);
  if (!std::isfinite(a.timeLimit) || a.timeLimit <= 0.0)
    throw InputError("--time-limit: must be a positive number of seconds");

  PathPlannerOptions options;
  options.planner = a.planner;
  options.workBudget = a.budget;
  // The default clearance is the rover's footprint radius: half the diagonal of its body.
  const RoverBodyParams body;
  options.clearance =
      a.clearanceOpt->count() > 0 ? a.clearance : 0.5 * std::hypot(body.length, body.width);
  if (!std::isfinite(options.clearance) || options.clearance < 0.0)
    throw InputError("--clearance: must be a distance >= 0 m, got " + shortText(a.clearance));
  if (options.workBudget < 1) throw InputError("--budget: must be at least 1");
  const LoadedField loaded = loadFieldArgs(a.field, seed);
  const Field& field = loaded.field;
  printDatum(loaded, std::cout);
  PathPlanner planner = [&] {
    try {
      return PathPlanner(field, options, seed);
    } catch (const UnknownNameError& e) {
      throw InputError(std::string("--planner: ") + e.what());
    }
  }();

  // The only clock read: an outer guard, reported as a timeout; the budget decides otherwise.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(a.timeLimit));
  const PathResult r = planner.plan(Pose2{from, 0.0}, to, 0,
                                    [&] { return std::chrono::steady_clock::now() > deadline; });

  std::cout << "path " << toString(r.outcome) << ": " << field.name() << ", " << options.planner
            << ", clearance " << fixedText(options.clearance, 3) << " m, seed " << seed << ", work "
            << r.work << "\n";
  if (!r.found()) {
    switch (r.outcome) {
      case PathOutcome::InvalidStart:
        std::cout << "no path: the start is in or closer than the clearance to a wall or rock\n";
        break;
      case PathOutcome::InvalidGoal:
        std::cout << "no path: the goal is in or closer than the clearance to a wall or rock\n";
        break;
      case PathOutcome::Approximate:
        std::cout << "no path: the goal was not reached (closest " << fixedText(r.goalDistance, 3)
                  << " m away); it may be enclosed, or raise --budget\n";
        break;
      default:
        std::cout << "no path: " << (r.cancelled ? "the time limit ran out" : "the budget ran out")
                  << " before any path was found\n";
        break;
    }
    throw CommandOutcome{kExitNoPath};
  }
  std::cout << "length " << fixedText(r.length, 3) << " m, " << r.waypoints.size()
            << " waypoints\n";

  const std::string geo = pathGeoJson(r, field, options, seed, loaded.datum);
  StagedFiles files;
  if (!a.picture.empty())  // the temporary keeps the extension: the picture's format follows it
    drawPath(files.reserve(a.picture, fs::path(a.picture).extension().string()), field, r, options,
             from, to);
  files.write(a.out, geo);
  const std::vector<std::string> written = files.commit();
  std::cout << "wrote";
  for (const std::string& target : written) std::cout << " " << target;
  std::cout << "\n";
}

}  // namespace

void addPathCommand(CLI::App& app) {
  auto args = std::make_shared<PathArgs>();
  std::string planners;
  for (const std::string& n : PathPlanner::plannerNames())
    planners += (planners.empty() ? "" : ", ") + n;
  CLI::App* cmd = app.add_subcommand(
      "path",
      "Plan a collision-free path for one rover (OMPL, docs/PATHS.md) and write it as a GeoJSON "
      "LineString: WGS84 longitude, latitude when the field is geographic (--from and --to stay "
      "metres east, north of the datum), else local metres. Exit 0: a path; 3: no path "
      "(outcome printed, nothing written); 2: bad input.");
  addFieldOptions(*cmd, args->field);
  cmd->add_option("--from", args->from,
                  "start X,Y in metres (field frame; east, north of the datum for a geographic "
                  "field)")
      ->required();
  cmd->add_option("--to", args->to, "goal X,Y in metres (field frame)")->required();
  args->clearanceOpt = cmd->add_option(
      "--clearance", args->clearance,
      "metres kept from walls and rocks (default: the rover's footprint radius, 0.214)");
  cmd->add_option("--planner", args->planner, "planner: " + planners)->capture_default_str();
  cmd->add_option("--seed", args->seed,
                  "seed of the planner's samplers (and of a preset's rocks), an integer >= 0")
      ->type_name("UINT")
      ->capture_default_str();
  cmd->add_option("--budget", args->budget,
                  "work budget: validity checks + motion checks + planner iterations")
      ->capture_default_str();
  cmd->add_option("--time-limit", args->timeLimit,
                  "seconds before planning is abandoned as a timeout (an outer guard; the "
                  "budget is what makes results reproducible)")
      ->capture_default_str();
  cmd->add_option("--out", args->out,
                  "GeoJSON file to write (WGS84 when the field is geographic, else local metres)")
      ->capture_default_str();
  cmd->add_option("--picture", args->picture, "also draw the path (.png or .svg)");
  cmd->callback([args]() { runPath(*args); });
}

}  // namespace swarmplan::cli
