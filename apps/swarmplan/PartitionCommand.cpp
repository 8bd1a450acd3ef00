// `swarmplan partition`: split a field among N rovers, plan a coverage path in each part, and
// write plan.json (docs/PLAN_FORMAT.md), optionally plan.geojson and a picture. Every output
// is written only after the whole plan succeeded, each one atomically.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "Commands.hpp"
#include "FieldOptions.hpp"
#include "StagedFiles.hpp"
#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/SeedOption.hpp"
#include "swarmplan/planners/plan/Plan.hpp"
#include "swarmplan/render/NumberText.hpp"
#include "swarmplan/render/PlanPicture.hpp"
#include "swarmplan/scenario/WorldParams.hpp"

namespace swarmplan::cli {

namespace {

struct PartitionArgs {
  FieldArgs field;
  int rovers = 0;
  std::string method = "sectors";
  double swath = 0.0;
  double headingDeg = 0.0;
  double inset = 0.0;
  std::string pattern = "lawnmower";
  std::string seed = "1";
  std::string out = "plan.json";
  std::string geojson;
  std::string picture;
  // Which optional values were given (their defaults come from the field and the world).
  const CLI::Option* roversOpt = nullptr;
  const CLI::Option* swathOpt = nullptr;
  const CLI::Option* headingOpt = nullptr;
  const CLI::Option* insetOpt = nullptr;
};

const char* yesNo(bool b) {
  return b ? "yes" : "no";
}

// Names the option in errors thrown by a parser of names (method, pattern).
template <typename Parse>
auto parseNamed(const std::string& option, const std::string& value, Parse parse) {
  try {
    return parse(value);
  } catch (const InputError& e) {
    throw InputError(option + " '" + value + "': " + e.what());
  }
}

void requireFinite(const std::string& option, double v) {
  if (!std::isfinite(v)) throw InputError(option + ": expected a finite number");
}

void printSummary(const Plan& plan, const Field& field, std::ostream& out) {
  const PartitionCertificate& c = plan.partition.certificate;
  out << "field " << field.name() << ": " << fixedText(field.area(), 2) << " m2 free, "
      << field.holes().size() << " rocks; " << plan.routes.size() << " rovers, method "
      << toString(plan.partition.method) << "\n";
  out << "coverage: " << toString(plan.coverage.pattern) << ", swath "
      << fixedText(plan.coverage.swathWidth, 3) << " m, inset " << fixedText(plan.coverage.inset, 3)
      << " m\n";
  out << "certificate: disjoint " << yesNo(c.disjoint) << ", union error "
      << shortText(c.unionRelativeError) << ", area imbalance "
      << fixedText(c.areaImbalancePercent, 2) << " %, work imbalance "
      << fixedText(c.workImbalancePercent, 2) << " %, all connected " << yesNo(c.allConnected)
      << ", all convex " << yesNo(c.allConvex) << "\n";
  for (std::size_t i = 0; i < plan.partition.parts.size(); ++i) {
    const Part& p = plan.partition.parts[i];
    out << "  part " << i << ": rover " << p.rover << ", " << fixedText(p.area, 2) << " m2, work "
        << fixedText(p.work, 1) << " m";
    if (i < plan.paths.size()) {
      const CoveragePath& path = plan.paths[i];
      out << ", path " << fixedText(path.length, 1) << " m, " << path.turns << " turns, covered "
          << fixedText(100.0 * path.certificate.coveredFraction, 1) << " % ("
          << fixedText(100.0 * coveredOfReachable(path.certificate), 1) << " % of the reachable)";
    }
    out << (p.connected ? "" : ", disconnected") << "\n";
    if (i < plan.paths.size() && !plan.paths[i].certificate.left.empty())
      out << "    left: " << plan.paths[i].certificate.left << "\n";
  }
}

void runPartition(const PartitionArgs& a) {
  // Everything that can be checked without planning is checked first.
  namespace fs = std::filesystem;
  if (!a.picture.empty()) {
    const std::string ext = fs::path(a.picture).extension().string();
    if (ext != ".png" && ext != ".svg")
      throw InputError("--picture '" + a.picture + "': the name must end in .png or .svg");
  }
  if (a.out.empty()) throw InputError("--out: empty file name");
  {
    std::set<std::string> seen;
    for (const std::string& p : {a.out, a.geojson, a.picture}) {
      if (p.empty()) continue;
      std::error_code ec;
      const fs::path canonical = fs::weakly_canonical(p, ec);
      if (!seen.insert(ec ? p : canonical.string()).second)
        throw InputError("output '" + p + "' is named twice (--out, --geojson, --picture)");
    }
  }
  const PartitionMethod method = parseNamed(
      "--method", a.method, [](const std::string& s) { return parsePartitionMethod(s); });
  const CoveragePattern pattern = parseNamed(
      "--pattern", a.pattern, [](const std::string& s) { return parseCoveragePattern(s); });

  const LoadedField loaded = loadFieldArgs(a.field, parseSeedOption(a.seed));
  const Field& field = loaded.field;

  int rovers = ArenaPreset{}.rovers;
  // A preset, named directly or through a YAML `preset:` key, gives its own rover count.
  for (const ArenaPreset& p : arenaPresets())
    if (p.name == a.field.field || p.name == field.name()) rovers = p.rovers;
  if (a.roversOpt->count() > 0) rovers = a.rovers;
  if (rovers < 1) throw InputError("--rovers: must be at least 1, got " + std::to_string(rovers));

  CoverageOptions coverage;
  coverage.pattern = pattern;
  coverage.swathWidth = a.swathOpt->count() > 0 ? a.swath : CameraParams{}.footprintWidth();
  coverage.inset = a.insetOpt->count() > 0 ? a.inset : RoverBodyParams{}.contactRadius;
  requireFinite("--swath", coverage.swathWidth);
  requireFinite("--inset", coverage.inset);
  if (!(coverage.swathWidth > 0.0))
    throw InputError("--swath: must be positive, got " + shortText(coverage.swathWidth));
  if (coverage.inset < 0.0)
    throw InputError("--inset: must be zero or positive, got " + shortText(coverage.inset));
  if (a.headingOpt->count() > 0) {
    requireFinite("--heading", a.headingDeg);
    // Any finite direction is valid; reduced to [-180, 180] first so that a huge value does
    // not lose every digit in the conversion to radians.
    coverage.heading = std::remainder(a.headingDeg, 360.0) * kPi / 180.0;
  }

  PartitionOptions partition;
  partition.method = method;
  partition.heading = coverage.heading;
  partition.swathWidth = coverage.swathWidth;
  // The size of the work is checked before anything is built per rover.
  checkPlanRequest(field, rovers, partition, coverage);
  // The rules' start poses, around wherever this field's zone is (its home without a zone).
  partition.starts = swarmathonStartPoses(rovers);
  for (Pose2& s : partition.starts) s.position += field.home();

  Plan plan = makePlan(field, rovers, partition, coverage);
  plan.datum = loaded.datum;
  const std::string planText = planToJson(plan);
  const std::string geoText = a.geojson.empty() ? std::string() : planToGeoJson(plan);

  // All or nothing (StagedFiles): files that existed before keep their contents on failure.
  StagedFiles files;
  if (!a.picture.empty()) {
    PlanPictureOptions picture;
    picture.starts = partition.starts;
    // The temporary keeps the extension: the picture's format follows it.
    savePlanPicture(plan, files.reserve(a.picture, fs::path(a.picture).extension().string()),
                    picture);
  }
  files.write(a.out, planText);
  if (!a.geojson.empty()) files.write(a.geojson, geoText);
  const std::vector<std::string> written = files.commit();

  printDatum(loaded, std::cout);
  printSummary(plan, field, std::cout);
  std::cout << "wrote";
  for (const std::string& p : written) std::cout << " " << p;
  std::cout << "\n";
}

}  // namespace

void addPartitionCommand(CLI::App& app) {
  auto args = std::make_shared<PartitionArgs>();
  CLI::App* cmd = app.add_subcommand(
      "partition",
      "Split a field among N rovers (equal areas, one part each), plan a coverage path in each "
      "part and write plan.json (docs/PLAN_FORMAT.md).");
  addFieldOptions(*cmd, args->field);
  args->roversOpt =
      cmd->add_option("--rovers", args->rovers, "number of rovers (default: the preset's, else 3)");
  cmd->add_option("--method", args->method, "partition method: strips, sectors or balanced")
      ->capture_default_str();
  args->swathOpt = cmd->add_option("--swath", args->swath,
                                   "swath width in metres (default: the camera footprint width)");
  args->headingOpt = cmd->add_option(
      "--heading", args->headingDeg,
      "swath and strip direction in degrees, counter-clockwise from east (default: fewest turns)");
  args->insetOpt =
      cmd->add_option("--inset", args->inset,
                      "metres kept from walls and rocks (default: the rover's contact radius)");
  cmd->add_option("--pattern", args->pattern,
                  "coverage pattern: lawnmower, spiral, spiral-in or spiral-out")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed for presets with rocks, an integer >= 0")
      ->type_name("UINT")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "plan file to write")->capture_default_str();
  cmd->add_option("--geojson", args->geojson,
                  "also write the field, parts and paths as GeoJSON (WGS84 when the plan has a "
                  "datum, else local metres)");
  cmd->add_option("--picture", args->picture, "also draw the plan (.png or .svg)");
  cmd->callback([args]() { runPartition(*args); });
}

}  // namespace swarmplan::cli
