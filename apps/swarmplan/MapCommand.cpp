// `swarmplan map`: draw a coverage picture again from a saved run directory (coverage.json and
// map.bt), or draw a saved shared map (.bt/.ot) alone, optionally over a field; and/or write the
// map's cells as CSV rows (x,y,state), so that the map can be read without OctoMap. Each output
// file is written all or nothing.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <tuple>
#include <vector>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "Commands.hpp"
#include "StagedFiles.hpp"
#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/SeedOption.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/maps/WorkLimits.hpp"
#include "swarmplan/render/CoveragePicture.hpp"

namespace swarmplan::cli {

namespace {

namespace fs = std::filesystem;

struct MapOptions {
  std::string run;
  std::string map;
  std::string field;
  std::string seed = "1";
  std::string out;
  std::string cells;
  int width = 1000;
};

void requirePictureName(const std::string& out) {
  const std::string ext = fs::path(out).extension().string();
  if (ext != ".png" && ext != ".svg")
    throw InputError("--out '" + out + "': the name must end in .png or .svg");
}

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// The map's cells as `x,y,state` rows (cell centres, field frame, m; state `visited` or
/// `occupied`; a cell in both layers gives two rows), ordered by x, y, state.
std::string cellsCsv(const SharedMap& map) {
  std::vector<std::tuple<double, double, const char*>> rows;
  std::vector<Vec2> points;
  map.visited(points);
  for (const Vec2& p : points) rows.emplace_back(p.x(), p.y(), "visited");
  points.clear();
  map.obstacles(points);
  for (const Vec2& p : points) rows.emplace_back(p.x(), p.y(), "occupied");
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) < std::get<0>(b);
    if (std::get<1>(a) != std::get<1>(b)) return std::get<1>(a) < std::get<1>(b);
    return std::string_view(std::get<2>(a)) < std::string_view(std::get<2>(b));
  });
  std::string csv = "x,y,state\n";
  for (const auto& [x, y, state] : rows) csv += number(x) + "," + number(y) + "," + state + "\n";
  return csv;
}

void printDone(const CoveragePicture& picture, const CoverageScene& scene, const std::string& out) {
  std::cout << "swarmplan map: wrote " << out << "\n";
  for (const std::string& line : picture.captionLines(scene)) std::cout << "  " << line << "\n";
}

/// Draws the picture (when --out) and writes the cells (when --cells), all or nothing.
void writeOutputs(const MapOptions& o, const SharedMap& map, const CoveragePicture& picture,
                  const CoverageScene& scene) {
  StagedFiles files;
  if (!o.out.empty())
    picture.save(scene, files.reserve(o.out, fs::path(o.out).extension().string()));
  if (!o.cells.empty()) files.write(o.cells, cellsCsv(map));
  files.commit();
  if (!o.out.empty()) printDone(picture, scene, o.out);
  if (!o.cells.empty())
    std::cout << "swarmplan map: wrote " << o.cells << " (" << map.visitedCells() << " visited, "
              << map.obstacleCells() << " occupied cells)\n";
}

void runMapCommand(const MapOptions& o) {
  if (o.run.empty() == o.map.empty())
    throw InputError("map: give exactly one of --run DIR and --map FILE");
  if (!o.run.empty() && !o.field.empty())
    throw InputError("--field: only with --map (a run directory holds its own field)");
  if (o.out.empty() && o.cells.empty())
    throw InputError("map: give --out FILE (a picture), --cells FILE.csv, or both");
  if (o.width < limits::kMinPictureWidth || o.width > limits::kMaxPictureWidth)
    throw InputError("--width " + std::to_string(o.width) + ": must be in [" +
                     std::to_string(limits::kMinPictureWidth) + ", " +
                     std::to_string(limits::kMaxPictureWidth) + "]");
  if (!o.out.empty()) requirePictureName(o.out);
  if (!o.cells.empty() && fs::path(o.cells).extension() != ".csv")
    throw InputError("--cells '" + o.cells + "': the name must end in .csv");
  CoveragePictureOptions pictureOptions;
  pictureOptions.widthPx = o.width;
  const CoveragePicture picture(pictureOptions);

  if (!o.run.empty()) {
    if (!fs::is_directory(o.run)) throw InputError("--run '" + o.run + "': not a directory");
    const std::string coveragePath = (fs::path(o.run) / "coverage.json").string();
    const std::string mapPath = (fs::path(o.run) / "map.bt").string();
    for (const std::string& p : {coveragePath, mapPath})
      if (!fs::exists(p))
        throw InputError("--run '" + o.run + "': no " + fs::path(p).filename().string() +
                         " (is it a `swarmplan sim` output directory?)");
    std::string label;
    const CoverageGrid grid = CoverageGrid::load(coveragePath, &label);
    const SharedMap map = SharedMap::load(mapPath);
    CoverageScene scene = CoverageScene::ofMap(map, std::nullopt);
    scene.grid = &grid;
    scene.label = label;
    writeOutputs(o, map, picture, scene);
    return;
  }

  const SharedMap map = SharedMap::load(o.map);
  std::optional<Field> field;
  if (!o.field.empty()) field = loadField(o.field, parseSeedOption(o.seed));
  CoverageScene scene = CoverageScene::ofMap(map, std::move(field));
  scene.label = "map " + fs::path(o.map).filename().string() +
                (o.field.empty() ? std::string() : " over field " + o.field);
  writeOutputs(o, map, picture, scene);
}

}  // namespace

void addMapCommand(CLI::App& app) {
  auto options = std::make_shared<MapOptions>();
  CLI::App* cmd = app.add_subcommand(
      "map",
      "Draw a coverage picture from a saved run or shared map (.bt/.ot), or write its cells as "
      "CSV.");
  cmd->footer(
      "With --run DIR (a `swarmplan sim` output directory) draws DIR/coverage.json (how often\n"
      "the cameras saw each cell) and DIR/map.bt (the swarm's visited points and obstacles), as\n"
      "`swarmplan sim --picture` does into DIR/coverage.png. With --map FILE draws a shared map\n"
      "alone, over --field when given. The picture is PNG or SVG by --out's extension. --cells\n"
      "FILE.csv writes the map's cells as x,y,state rows (cell centres in metres; state visited\n"
      "or occupied), readable without OctoMap. Each file is written all or nothing. File\n"
      "formats: docs/FORMATS.md; pictures: docs/MAPS.md.");
  MapOptions& o = *options;
  CLI::Option* run =
      cmd->add_option("--run", o.run, "a sim output directory (coverage.json, map.bt)")
          ->type_name("DIR");
  CLI::Option* map =
      cmd->add_option("--map", o.map, "a shared map file: OctoMap .bt or .ot")->type_name("FILE");
  run->excludes(map);
  cmd->add_option("--field", o.field,
                  "with --map: field preset (see `swarmplan scenarios`) or GeoJSON/YAML file to "
                  "draw under the map")
      ->type_name("PRESET|FILE");
  cmd->add_option("--seed", o.seed, "seed for field presets with rocks, an integer >= 0")
      ->type_name("S")
      ->capture_default_str();
  cmd->add_option("--width", o.width,
                  "picture width in pixels, in [" + std::to_string(limits::kMinPictureWidth) +
                      ", " + std::to_string(limits::kMaxPictureWidth) + "]")
      ->type_name("PX")
      ->capture_default_str();
  cmd->add_option("--out", o.out, "the picture to write: FILE.png or FILE.svg")->type_name("FILE");
  cmd->add_option("--cells", o.cells, "write the map's cells as x,y,state rows: FILE.csv")
      ->type_name("FILE.csv");
  cmd->callback([options] { runMapCommand(*options); });
}

}  // namespace swarmplan::cli
