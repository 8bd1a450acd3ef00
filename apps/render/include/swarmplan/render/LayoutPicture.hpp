#pragma once
// LayoutPicture: a picture of a layout file's objects (scenario/Layout.hpp), so that a user can
// check what was read: cubes as dots coloured by the size of their pile (single linkage), rocks
// as their footprints, the collection zone at the origin, and the field's walls when a field is
// given (else the box of the objects). Field frame, metres, y up; PNG or SVG by the file's
// extension, all or nothing. Stateless apart from its options.

#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/scenario/Layout.hpp"

namespace swarmplan {

struct LayoutPictureOptions {
  int widthPx = 1000;
  double cubeSide = 0.05;     ///< m, drawn size of a cube (at least cubeRadiusPx)
  double cubeRadiusPx = 2.0;  ///< smallest radius of a cube's dot
  double zoneSide = 1.0;      ///< m, the zone drawn without a field
};

/// What a layout picture draws. `clusters` are the cube indices of each pile.
struct LayoutScene {
  Layout layout;
  LayoutParams params;
  std::optional<Field> field;  ///< with the rocks as holes, when a scenario was given
  std::vector<std::vector<int>> clusters;
  double linkDistance = 0.16;  ///< m, for the caption
};

class LayoutPicture {
 public:
  explicit LayoutPicture(LayoutPictureOptions options = {});

  /// The caption: counts of cubes, rocks and piles, and the piles by size.
  [[nodiscard]] std::vector<std::string> captionLines(const LayoutScene& scene) const;
  /// The world box drawn: the field's bounds, or the objects' and the zone's, with a margin.
  [[nodiscard]] Box2 worldBox(const LayoutScene& scene) const;
  void save(const LayoutScene& scene, const std::string& path) const;

 private:
  LayoutPictureOptions options_;
};

}  // namespace swarmplan
