#pragma once
// Internal to planners/src/coverage. A region made of disjoint polygons with holes, with the
// tolerant predicates the coverage planners rely on: is a point / a whole segment inside (the
// closed region, boundary within `tolerance` counts as inside), and the inside intervals of a
// horizontal line. Edges are bucketed in horizontal bands so that the (mostly horizontal)
// queries of the lawnmower touch few edges. Metres, any frame; rings oriented (outer CCW,
// holes CW). Immutable after construction; const members are thread-safe.

#include <utility>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan::coverage {

struct Segment {
  Vec2 a;
  Vec2 b;
};

using Interval = std::pair<double, double>;

class CoverageRegion {
 public:
  CoverageRegion(std::vector<PolygonWithHoles> pieces, double tolerance);

  [[nodiscard]] const std::vector<PolygonWithHoles>& pieces() const { return pieces_; }
  [[nodiscard]] const std::vector<Segment>& edges() const { return edges_; }
  [[nodiscard]] bool empty() const { return edges_.empty(); }
  [[nodiscard]] double tolerance() const { return tolerance_; }
  [[nodiscard]] const Box2& box() const { return box_; }

  /// Inside, or within tolerance of the boundary.
  [[nodiscard]] bool containsPoint(const Vec2& p) const;
  /// Strictly inside by the even-odd rule (no tolerance).
  [[nodiscard]] bool insideEvenOdd(const Vec2& p) const;
  /// Every point of the closed segment ab lies in the closed region (within tolerance).
  [[nodiscard]] bool containsSegment(const Vec2& a, const Vec2& b) const;
  /// Sorted parameters in [0, 1] where ab meets the boundary, with 0 and 1 included: between
  /// two consecutive ones the segment is entirely inside or entirely outside.
  [[nodiscard]] std::vector<double> boundaryContacts(const Vec2& a, const Vec2& b) const;
  /// Whether the closed segment ab can lie in the region: false only when its midpoint lies
  /// outside and farther than a few tolerances from the boundary, which containsSegment(a, b)
  /// never accepts. A cheap test (the edges of the midpoint's bands) before the full one.
  [[nodiscard]] bool mayContainSegment(const Vec2& a, const Vec2& b) const;
  [[nodiscard]] double distanceToBoundary(const Vec2& p) const;
  /// Sorted, disjoint x-intervals of the line y = const inside the region.
  [[nodiscard]] std::vector<Interval> scanline(double y) const;

 private:
  template <class Visit>
  void forEdgesInBands(double ylo, double yhi, Visit&& visit) const;

  std::vector<PolygonWithHoles> pieces_;
  std::vector<Segment> edges_;
  Box2 box_;
  double tolerance_;
  double bandHeight_ = 1.0;
  std::vector<std::vector<int>> bands_;  ///< edge indices per horizontal band
  std::vector<std::size_t> firstBand_;   ///< per edge, the lowest band it is in
};

}  // namespace swarmplan::coverage
