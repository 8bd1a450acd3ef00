// `swarmplan map`: draw a coverage picture again from a saved run directory (coverage.json and
// map.bt), or draw a saved shared map (.bt/.ot) alone, optionally over a field. One output file,
// written all or nothing.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "Commands.hpp"
#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/SeedOption.hpp"
#include "swarmplan/maps/SharedMap.hpp"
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
  int width = 1000;
};

void requirePictureName(const std::string& out) {
  const std::string ext = fs::path(out).extension().string();
  if (ext != ".png" && ext != ".svg")
    throw InputError("--out '" + out + "': the name must end in .png or .svg");
}

void printDone(const CoveragePicture& picture, const CoverageScene& scene, const std::string& out) {
  std::cout << "swarmplan map: wrote " << out << "\n";
  for (const std::string& line : picture.captionLines(scene)) std::cout << "  " << line << "\n";
}

void runMapCommand(const MapOptions& o) {
  if (o.run.empty() == o.map.empty())
    throw InputError("map: give exactly one of --run DIR and --map FILE");
  if (!o.run.empty() && !o.field.empty())
    throw InputError("--field: only with --map (a run directory holds its own field)");
  if (o.width < 200 || o.width > 10000)
    throw InputError("--width " + std::to_string(o.width) + ": must be in [200, 10000]");
  requirePictureName(o.out);
  CoveragePictureOptions pictureOptions;
  pictureOptions.widthPx = o.width;
  const CoveragePicture picture(pictureOptions);

  if (!o.run.empty()) {
    if (!fs::is_directory(o.run))
      throw InputError("--run '" + o.run + "': not a directory");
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
    picture.save(scene, o.out);
    printDone(picture, scene, o.out);
    return;
  }

  const SharedMap map = SharedMap::load(o.map);
  std::optional<Field> field;
  if (!o.field.empty()) field = loadField(o.field, parseSeedOption(o.seed));
  CoverageScene scene = CoverageScene::ofMap(map, std::move(field));
  scene.label = "map " + fs::path(o.map).filename().string() +
                (o.field.empty() ? std::string() : " over field " + o.field);
  picture.save(scene, o.out);
  printDone(picture, scene, o.out);
}

}  // namespace

void addMapCommand(CLI::App& app) {
  auto options = std::make_shared<MapOptions>();
  CLI::App* cmd = app.add_subcommand(
      "map", "Draw a coverage picture: from a saved run, or a saved shared map (.bt/.ot).");
  cmd->footer(
      "With --run DIR (a `swarmplan sim` output directory) draws DIR/coverage.json (how often\n"
      "the cameras saw each cell) and DIR/map.bt (the swarm's visited points and obstacles), as\n"
      "`swarmplan sim --picture` does into DIR/coverage.png. With --map FILE draws a shared map\n"
      "alone, over --field when given. The picture is PNG or SVG by --out's extension and is\n"
      "written all or nothing. File formats: docs/FORMATS.md; pictures: docs/MAPS.md.");
  MapOptions& o = *options;
  CLI::Option* run =
      cmd->add_option("--run", o.run, "a sim output directory (coverage.json, map.bt)")
          ->type_name("DIR");
  CLI::Option* map = cmd->add_option("--map", o.map, "a shared map file: OctoMap .bt or .ot")
                         ->type_name("FILE");
  run->excludes(map);
  cmd->add_option("--field", o.field,
                  "with --map: field preset (see `swarmplan scenarios`) or GeoJSON/YAML file to "
                  "draw under the map")
      ->type_name("PRESET|FILE");
  cmd->add_option("--seed", o.seed, "seed for field presets with rocks, an integer >= 0")
      ->type_name("S")
      ->capture_default_str();
  cmd->add_option("--width", o.width, "picture width in pixels, in [200, 10000]")
      ->type_name("PX")
      ->capture_default_str();
  cmd->add_option("--out", o.out, "the picture to write: FILE.png or FILE.svg")
      ->type_name("FILE")
      ->required();
  cmd->callback([options] { runMapCommand(*options); });
}

}  // namespace swarmplan::cli
