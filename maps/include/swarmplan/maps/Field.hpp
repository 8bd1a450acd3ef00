#pragma once
// Field: the walled area the rovers work in, in the field frame (ENU metres, origin at the
// centre of the collection zone, or of the datum for a field read in geographic coordinates).
// The outer ring is the wall line; holes are obstacles (rocks) that rovers must not enter. The
// collection zone is optional: planning (partition, coverage, export) needs none, a simulated
// or real Swarmathon round does (zone() throws when there is none). A Field is always valid:
// Field::create repairs ring orientation (outer counter-clockwise, holes clockwise) and repeated
// vertices, and rejects everything else with an InputError. Immutable after creation; safe to share
// between threads.

#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

/// The square collection zone ("home", nest), axis-aligned.
struct CollectionZone {
  Vec2 centre{0.0, 0.0};
  double side = 1.0;  ///< m (the rules: 1 m; the reference simulator: 1.016 m)

  [[nodiscard]] bool contains(const Vec2& p) const {
    return std::abs(p.x() - centre.x()) <= 0.5 * side && std::abs(p.y() - centre.y()) <= 0.5 * side;
  }
  [[nodiscard]] Ring ring() const { return squareRing(centre, side); }
};

class Field {
 public:
  /// Validates and repairs `region` and `zone`. `source` (a file name or preset) is named in
  /// every error message. Throws InputError for: rings with fewer than 3 distinct vertices,
  /// self-intersecting rings, zero area, holes outside the outer ring or overlapping each other,
  /// a zone that is not inside the free area.
  static Field create(std::string name, PolygonWithHoles region, CollectionZone zone,
                      const std::string& source = "");
  /// As above; without a zone the field is for planning only (hasZone() is false).
  static Field createWithOptionalZone(std::string name, PolygonWithHoles region,
                                      std::optional<CollectionZone> zone,
                                      const std::string& source = "");

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const PolygonWithHoles& region() const { return region_; }
  [[nodiscard]] const Ring& outer() const { return region_.outer; }
  [[nodiscard]] const std::vector<Ring>& holes() const { return region_.holes; }
  [[nodiscard]] bool hasZone() const { return zone_.has_value(); }
  /// The collection zone; throws InputError naming the field when it has none.
  [[nodiscard]] const CollectionZone& zone() const;
  [[nodiscard]] const std::optional<CollectionZone>& optionalZone() const { return zone_; }
  /// Where rovers start from and where sectors meet: the zone's centre, or, without a zone, a
  /// point of the free area (the centroid when it is free, else the middle of the longest free
  /// chord through the field's middle row).
  [[nodiscard]] const Vec2& home() const { return home_; }
  /// Free area: outer minus holes (m^2).
  [[nodiscard]] double area() const { return area_; }
  [[nodiscard]] const Box2& bounds() const { return bounds_; }
  /// True when p lies in the free area (inside the walls, outside every hole).
  [[nodiscard]] bool contains(const Vec2& p) const { return swarmplan::contains(region_, p); }
  /// Distance from p to the nearest wall or hole edge (m).
  [[nodiscard]] double clearance(const Vec2& p) const { return distanceToBoundary(region_, p); }

 private:
  Field() = default;
  std::string name_;
  PolygonWithHoles region_;
  std::optional<CollectionZone> zone_;
  Vec2 home_{0.0, 0.0};
  double area_ = 0.0;
  Box2 bounds_;
};

/// Repairs a ring in place: drops a repeated closing vertex and consecutive duplicates.
void removeRepeatedVertices(Ring& ring, double tolerance = 1e-12);

}  // namespace swarmplan
