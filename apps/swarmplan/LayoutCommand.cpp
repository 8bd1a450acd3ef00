// `swarmplan layout`: read a competition layout (a Gazebo world file or a CSV, scenario/
// Layout.hpp), print what was read (counts, piles by single linkage), and optionally write its
// objects as CSV rows and draw them. With --scenario the layout is checked on that scenario's
// field exactly as `swarmplan sim --layout` would; without it, only against itself. Outputs
// are written all or nothing.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Commands.hpp"
#include "StagedFiles.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/render/LayoutPicture.hpp"
#include "swarmplan/render/NumberText.hpp"
#include "swarmplan/scenario/Layout.hpp"
#include "swarmplan/scenario/LayoutClusters.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"

namespace swarmplan::cli {

namespace {

namespace fs = std::filesystem;

struct LayoutOptions {
  std::string file;
  std::string out;
  std::string picture;
  std::string scenario;
  double link = 0.16;  ///< m, the single-linkage distance of the pile count
  std::vector<std::string> params;
};

/// "1 cube", "2 cubes".
std::string counted(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string pileSummary(const std::vector<std::vector<int>>& clusters) {
  const std::map<int, int> counts = clusterSizeCounts(clusters);
  std::string out;
  for (auto it = counts.rbegin(); it != counts.rend(); ++it)
    out +=
        (out.empty() ? "" : ", ") + std::to_string(it->second) + " of " + std::to_string(it->first);
  return out.empty() ? "none" : out;
}

void runLayoutCommand(const LayoutOptions& o) {
  if (!o.picture.empty()) {
    const std::string ext = fs::path(o.picture).extension().string();
    if (ext != ".png" && ext != ".svg")
      throw InputError("--picture '" + o.picture + "': the name must end in .png or .svg");
  }
  if (!(o.link >= 0.0)) throw InputError("--link " + fixedText(o.link, 3) + ": must be >= 0 m");

  LayoutScene scene;
  scene.linkDistance = o.link;
  double cubeSide = LayoutPictureOptions{}.cubeSide;
  std::vector<Vec2> cubes;
  if (!o.scenario.empty()) {
    // The scenario's field with the layout's rocks, and every check of `sim --layout`.
    ScenarioOverrides overrides;
    overrides.layout = o.file;
    overrides.params = o.params;
    const Scenario s = resolveScenario(readScenarioSource(o.scenario), overrides);
    scene.layout = *s.layout;
    scene.params = s.layoutParams;
    scene.field = s.buildField();
    cubes = s.layoutCubeCentres(*scene.field);
    cubeSide = s.world.cubes.size;
  } else {
    ParameterTable table;
    scene.params.describe(table, "layout.");
    for (const std::string& assignment : o.params) {
      try {
        const auto [name, value] = splitAssignment(assignment);
        if (!table.has(name))
          throw UnknownNameError(
              "not a layout parameter (layout.rock_width, layout.rock_length, "
              "layout.same_spot; others need --scenario)");
        table.set(name, value);
      } catch (const InputError& e) {
        throw InputError("--param '" + assignment + "': " + e.what());
      }
    }
    scene.layout = readLayout(o.file);
    cubes = layoutCubes(scene.layout, scene.params);
  }
  scene.clusters = singleLinkageClusters(cubes, o.link);

  StagedFiles staged;
  if (!o.out.empty()) staged.write(o.out, layoutCsv(scene.layout));
  if (!o.picture.empty()) {
    LayoutPictureOptions pictureOptions;
    pictureOptions.cubeSide = cubeSide;
    LayoutPicture(pictureOptions)
        .save(scene, staged.reserve(o.picture, fs::path(o.picture).extension().string()));
  }
  const std::vector<std::string> written = staged.commit();

  const std::string warning = unrecognisedWarning(scene.layout);
  if (!warning.empty()) std::cerr << "swarmplan: warning: " << oneLine(warning) << "\n";
  std::cout << "swarmplan layout: " << scene.layout.source << ": "
            << counted(scene.layout.cubes.size(), "cube") << ", "
            << counted(scene.layout.rocks.size(), "rock") << "\n"
            << "piles (single linkage at " << o.link
            << " m): " << counted(scene.clusters.size(), "pile") << ": "
            << pileSummary(scene.clusters) << "\n";
  if (scene.field)
    std::cout << "field " << scene.field->name() << ": every cube inside, none in a rock or on "
              << "another's spot\n";
  for (const std::string& w : written) std::cout << "wrote " << w << "\n";
}

}  // namespace

void addLayoutCommand(CLI::App& app) {
  auto options = std::make_shared<LayoutOptions>();
  LayoutOptions& o = *options;
  CLI::App* cmd = app.add_subcommand(
      "layout",
      "Read a competition layout (a Gazebo .world/.sdf file or a kind,x,y[,yaw,size] CSV), "
      "print what was read, and write it as CSV rows or a picture.");
  cmd->footer(
      "Cubes are the models at0, at1, ...; rocks rock_barrier, rock_barrier_0, ... (their\n"
      "footprint: layout.rock_width x layout.rock_length); the <state> block's poses win; other\n"
      "models are listed in one warning. Piles are counted by single linkage (--link). With\n"
      "--scenario the layout is checked on that scenario's field as `swarmplan sim --layout`\n"
      "does. --out writes kind,x,y,yaw rows (docs/FORMATS.md). On any error nothing is written.");
  cmd->add_option("file", o.file, "the layout: .world, .sdf or .csv")->required();
  cmd->add_option("--out", o.out, "write the objects as kind,x,y,yaw CSV rows")
      ->type_name("FILE.csv");
  cmd->add_option("--picture", o.picture, "draw the objects (the field's walls with --scenario)")
      ->type_name("FILE.png|svg");
  cmd->add_option("--link", o.link, "m, the single-linkage distance that joins cubes into piles")
      ->capture_default_str()
      ->type_name("M");
  cmd->add_option("--scenario", o.scenario,
                  "check the layout on this scenario's field (a preset or a YAML file)")
      ->type_name("NAME|FILE");
  cmd->add_option("--param", o.params,
                  "name=value, repeatable: layout.* (and, with --scenario, any scenario "
                  "parameter)")
      ->type_name("NAME=VALUE");
  cmd->callback([options] { runLayoutCommand(*options); });
}

}  // namespace swarmplan::cli
