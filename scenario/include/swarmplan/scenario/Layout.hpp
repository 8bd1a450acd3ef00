#pragma once
// Layout: the objects of a competition round read from a file instead of drawn from a cube
// distribution: cubes (centres) and rocks (centre and heading), in the field frame (metres,
// radians; the Swarmathon simulator's world frame, collection zone at the origin). Walls and
// the zone are not part of a layout: the arena comes from the scenario.
// Read from a Gazebo world file (SDF 1.4 / 1.6, `.world` or `.sdf`: `at<N>` models are cubes,
// `rock_barrier[_<N>]` models are rocks, the `<state>` block's poses win over the declared
// ones) or from a CSV of `kind,x,y[,yaw,size]` rows (docs/FORMATS.md). Plain values; safe to
// share between threads.

#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan {

enum class LayoutKind { Cube, Rock };

struct LayoutObject {
  LayoutKind kind = LayoutKind::Cube;
  std::string name;  ///< the model's name (SDF) or "line N" (CSV), for messages
  Vec2 position{0.0, 0.0};
  double yaw = 0.0;   ///< rad, counter-clockwise from +x
  double size = 0.0;  ///< m, the CSV's size column; 0 when not given (see LayoutParams)
};

struct Layout {
  std::string source;                     ///< the file read
  std::vector<LayoutObject> cubes;        ///< in file order
  std::vector<LayoutObject> rocks;        ///< in file order
  std::vector<std::string> unrecognised;  ///< models left out, by name, in file order
};

/// The numbers a layout's objects are turned into geometry with (parameters `layout.*`).
struct LayoutParams {
  /// m, a rock's footprint across the model's x and along its y (the long axis): the
  /// bounding box of the competition's rock_barrier mesh. A CSV row's size is the length; the
  /// width keeps this ratio.
  double rockWidth = 0.635;
  double rockLength = 1.077;
  /// m, two cube centres closer than this are one spot (an error).
  double sameSpot = 0.01;

  void describe(ParameterTable& table, const std::string& prefix);
};

/// Reads a layout by the file's extension: `.world` / `.sdf` (SDF), `.csv`. InputError names
/// the file (unreadable, another extension, malformed XML or CSV, an impossible value).
[[nodiscard]] Layout readLayout(const std::string& path);
/// A Gazebo world (SDF) in memory; `source` names it in errors.
[[nodiscard]] Layout parseSdfLayout(const std::string& text, const std::string& source);
/// `kind,x,y[,yaw,size]` rows in memory (an optional header row starting with `kind`, blank
/// lines and `#` comments skipped); `source` names it in errors.
[[nodiscard]] Layout parseCsvLayout(const std::string& text, const std::string& source);
/// The objects as `kind,x,y,yaw` rows under that header, cubes then rocks, numbers in their
/// shortest form that reads back to the same double.
[[nodiscard]] std::string layoutCsv(const Layout& layout);
/// "SOURCE: N model(s) not recognised, left out: a, b, c", or "" when every model was used.
[[nodiscard]] std::string unrecognisedWarning(const Layout& layout);

/// A rock's footprint: a rectangle about its position turned by its yaw (counter-clockwise).
[[nodiscard]] Ring rockFootprint(const LayoutObject& rock, const LayoutParams& params);
/// `field` with the layout's rocks as more holes. InputError naming the layout and the field
/// when a rock crosses a wall, the zone or another rock.
[[nodiscard]] Field withLayoutRocks(const Field& field, const Layout& layout,
                                    const LayoutParams& params);
/// The cube centres of `layout` on `field` (which already has the rocks as holes). InputError
/// naming the layout and the cube for a cube outside the field or inside a rock, two cubes on
/// one spot (`params.sameSpot`), or a size that is not the world's `cubeSize` (cubes.size).
[[nodiscard]] std::vector<Vec2> layoutCubes(const Layout& layout, const Field& field,
                                            const LayoutParams& params, double cubeSize);
/// The cube centres of `layout` with no field: InputError for two cubes on one spot or a cube
/// inside one of its rocks.
[[nodiscard]] std::vector<Vec2> layoutCubes(const Layout& layout, const LayoutParams& params);

}  // namespace swarmplan
