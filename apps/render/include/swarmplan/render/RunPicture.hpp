#pragma once
// RunPicture: a picture of one simulated round (a RunResult), drawn with Canvas in the field
// frame (metres, y up): the arena and its walls, rocks, the collection zone, the cubes left in
// the field (dots) and those collected (in the zone), each rover's true track in its own
// colour, start poses (arrows) and final positions, and a caption naming scenario, strategy,
// distribution, noise, seed, collected/total and contacts. PNG or SVG by the file's extension.
// Stateless apart from its options; thread-safe for distinct output paths.

#include <string>
#include <utility>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/render/Canvas.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {

struct RunPictureOptions {
  int widthPx = 1000;             ///< picture width; the height follows the field's aspect
  double trackWidthPx = 1.2;      ///< line width of a rover track
  double cubeRadiusPx = 2.0;      ///< minimum dot radius of a cube (grows with the cube size)
  double cubeSide = 0.05;         ///< m, drawn size of a cube (WorldParams::cubes.size)
  double startArrowLength = 0.5;  ///< m, length of a start-pose arrow
  int maxLegendRovers = 12;       ///< rovers named in the legend; the rest are summarised
  /// Start poses to mark (e.g. Scenario::resolvedStartPoses()); empty: the first track point
  /// of each rover is marked with a dot only.
  std::vector<Pose2> startPoses;
};

class RunPicture {
 public:
  explicit RunPicture(RunPictureOptions options = {});

  /// The world box drawn: the field's bounds (or, without a field, every track point and
  /// cube), grown by a small margin. Throws InputError when there is nothing to draw.
  [[nodiscard]] Box2 worldBox(const RunResult& run) const;
  /// The caption lines under the picture.
  [[nodiscard]] std::vector<std::string> captionLines(const RunResult& run) const;
  /// The legend under the caption, in order: cube in field, cube collected, rock, collection
  /// zone, then one entry per named rover (and "+N more rovers").
  [[nodiscard]] std::vector<std::pair<std::string, Colour>> legend(const RunResult& run) const;
  /// The colour of rover `rover`'s track, markers and carried cube: the distinct palette
  /// without the hues that would be mistaken for cubes or rocks (green, brown, grey).
  [[nodiscard]] static Colour roverColour(int rover, double alpha = 1.0);
  /// Draws `run` to `path` (.png or .svg), all or nothing. Throws InputError for a bad
  /// extension or an unwritable path.
  void save(const RunResult& run, const std::string& path) const;

 private:
  RunPictureOptions options_;
};

}  // namespace swarmplan
