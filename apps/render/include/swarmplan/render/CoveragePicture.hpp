#pragma once
// CoveragePicture: a picture of what a swarm saw and shared (docs/MAPS.md), drawn with Canvas
// in the field frame (metres, y up): a heat map of how often the cameras saw each cell
// (CoverageGrid, logarithmic colour scale with a colour bar; unseen cells stay ground
// coloured), the shared map's visited points and obstacle cells (SharedMap), the field's
// walls, rocks and collection zone, and a caption with the coverage fraction. Either part may be
// missing: a saved map alone (`swarmplan map --map`) has no grid, and then a field is optional.
// PNG or SVG by the file's extension. Stateless apart from its options.

#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/CoverageGrid.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/render/Canvas.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {

/// What a coverage picture draws. Pointers may be null; what they point to must outlive save().
struct CoverageScene {
  const CoverageGrid* grid = nullptr;  ///< camera counts (and the field they were counted on)
  std::optional<Field> field;          ///< drawn when given; else the grid's field, if any
  std::vector<Vec2> visited;           ///< visited cell centres (SharedMap::visited)
  std::vector<Vec2> obstacles;         ///< obstacle cell centres (SharedMap::obstacles)
  double mapResolution = 0.1;          ///< m, drawn size of an obstacle cell
  std::string label;                   ///< second caption line (scenario, strategy, seed, ...)

  /// The scene of a finished run: its grid, field and final map.
  [[nodiscard]] static CoverageScene ofRun(const RunResult& run);
  /// The scene of a map alone, optionally over a field.
  [[nodiscard]] static CoverageScene ofMap(const SharedMap& map, std::optional<Field> field);
};

struct CoveragePictureOptions {
  int widthPx = 1000;         ///< picture width; the height follows the field's aspect
  double visitedDotPx = 1.6;  ///< minimum radius of a visited point (grows with the cell)
};

class CoveragePicture {
 public:
  explicit CoveragePicture(CoveragePictureOptions options = {});

  /// The caption under the picture: the coverage fraction of the free area (with a grid),
  /// the shared map's cell counts, and the scene's label (when given), one line each.
  [[nodiscard]] std::vector<std::string> captionLines(const CoverageScene& scene) const;
  /// The world box drawn (field, grid and map points, a margin, and room for the colour bar).
  /// InputError when there is nothing to draw.
  [[nodiscard]] Box2 worldBox(const CoverageScene& scene) const;
  /// The colour of a cell seen `count` times when the most seen cell has `maxCount`
  /// (logarithmic, so that single passes and the busy paths near home both show); alpha 0 for 0.
  [[nodiscard]] static Colour countColour(std::uint32_t count, std::uint32_t maxCount);
  /// Draws `scene` to `path` (.png or .svg), all or nothing.
  void save(const CoverageScene& scene, const std::string& path) const;

 private:
  CoveragePictureOptions options_;
};

}  // namespace swarmplan
