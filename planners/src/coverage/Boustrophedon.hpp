#pragma once
// Internal to planners/src/coverage. Boustrophedon (lawnmower) coverage of an already inset
// region: per piece, sweep lines parallel to the heading, the first and last so that their swath
// reaches the part's edge (half a swath less the inset from the inset region's boundary) and at
// most a swath apart (the last pass overlaps its neighbour when the width is not a multiple of
// the swath); the inside intervals of consecutive lines are grouped into boustrophedon cells (an
// interval continues a cell when it overlaps exactly one interval below and that one overlaps only
// it above); where a cell's region goes on beyond the reach of its end swath and the next line does
// not cover it (beside a hole, in the inner corner of an L), one more pass closes the gap. Cells
// are visited greedily by nearest entry (4 per cell: bottom or top, left or right), every link is
// straight when it stays inside and routed through the visibility graph otherwise. Metres, radians,
// field frame. Pure.

#include <cmath>
#include <optional>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan::coverage {

/// Waypoints covering `inset` with swaths along `heading`. Links between pieces of `inset` are
/// routed inside `transit` (the part shrunk by a hair) when they cannot stay in `inset`.
/// `insetDistance` is how far `inset` lies inside the part (m).
[[nodiscard]] std::vector<Vec2> planBoustrophedon(const std::vector<PolygonWithHoles>& inset,
                                                  const std::vector<PolygonWithHoles>& transit,
                                                  double swathWidth, double heading,
                                                  std::optional<Vec2> start, double tolerance,
                                                  double insetDistance);

/// Appends one pass round every ring of `inset` (outer rings and holes, nearest first, linked
/// inside `inset` or `transit`): a headland that reaches what the swath ends leave along walls
/// and rocks. Used when the lawnmower alone covers less than 99 % of what can be reached.
void appendBoundaryPasses(std::vector<Vec2>& path, const std::vector<PolygonWithHoles>& inset,
                          const std::vector<PolygonWithHoles>& transit, double tolerance);

/// Swath direction in [0, pi) with the fewest turns: minimises the boundary length projected
/// across the sweep, which is proportional to the number of swath ends. The minimum of that
/// piecewise-sinusoidal cost lies on an edge direction; a 5 degree sweep is tried as well.
[[nodiscard]] double fewestTurnsHeading(const std::vector<PolygonWithHoles>& region);

/// Field frame -> sweep frame (heading along +x) and back.
[[nodiscard]] inline Vec2 toSweepFrame(const Vec2& p, double heading) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * p.x() + s * p.y(), -s * p.x() + c * p.y()};
}
[[nodiscard]] inline Vec2 fromSweepFrame(const Vec2& p, double heading) {
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}
[[nodiscard]] std::vector<PolygonWithHoles> toSweepFrame(
    const std::vector<PolygonWithHoles>& pieces, double heading);

}  // namespace swarmplan::coverage
