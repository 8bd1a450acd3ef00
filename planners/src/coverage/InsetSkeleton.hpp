#pragma once
// Internal to planners/src/coverage. Inward offsets of a part by its straight skeleton (CGAL,
// Epick; CGAL stays in InsetSkeleton.cpp). The skeleton of each piece is built once, so that a
// spiral can ask for many offset distances cheaply. Offsets are mitred (straight skeleton), so
// at a reflex corner the offset lies exactly `distance` from both edges and at a convex corner
// slightly more than `distance` from the corner point: never closer than `distance` to the part.
// Metres, any frame. Input rings must be simple and oriented (outer CCW, holes CW, holes inside
// the outer, disjoint). Immutable after construction; const members are thread-safe.

#include <memory>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan::coverage {

class InsetSkeleton {
 public:
  /// Throws InputError naming the piece when CGAL cannot build a skeleton (not simple).
  explicit InsetSkeleton(const std::vector<PolygonWithHoles>& pieces);
  ~InsetSkeleton();
  InsetSkeleton(InsetSkeleton&&) noexcept;
  InsetSkeleton& operator=(InsetSkeleton&&) noexcept;
  InsetSkeleton(const InsetSkeleton&) = delete;
  InsetSkeleton& operator=(const InsetSkeleton&) = delete;

  /// The part with outer boundaries moved in and holes grown by `distance` (m, >= 0). A piece may
  /// split into several or vanish; the result is oriented (outer CCW, holes CW).
  [[nodiscard]] std::vector<PolygonWithHoles> offset(double distance) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan::coverage
