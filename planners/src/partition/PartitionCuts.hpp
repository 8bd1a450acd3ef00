#pragma once
// Internal to planners/src/partition: the one-dimensional cut solvers (equal-area strips and
// sectors), the fewest-turns heading search, and the cell-graph balancer. No CGAL here: these
// work on double rings whose interior lies to their left (outer rings counter-clockwise, holes
// clockwise), any number of them (a field, or what is left of one after sweeping).
// Field frame, metres, radians. Pure functions; thread-safe.

#include <vector>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan::partition_detail {

/// Rings with the interior on their left; the area is the sum of their signed areas.
using RingSet = std::vector<Ring>;

[[nodiscard]] double totalSignedArea(const RingSet& rings);

/// Area of the interior where normal . p < c (normal of unit length). Exact up to rounding:
/// the shoelace integral -int v du over each edge's part below the cut.
[[nodiscard]] double areaBelow(const RingSet& rings, const Vec2& normal, double c);

/// Projections of the interior onto `normal`: [min, max].
struct Extent {
  double min = 0.0;
  double max = 0.0;
};
[[nodiscard]] Extent projectionExtent(const RingSet& rings, const Vec2& normal);

/// The n-1 offsets c_1 < ... < c_{n-1} along `normal` that split the interior into n slabs of
/// equal area. A(c) is quadratic between vertex projections: the interval is found by
/// bisection over the breakpoints, the quadratic is solved in closed form, then polished by
/// Newton steps on A itself (relative error ~1e-14 of the total area).
[[nodiscard]] std::vector<double> equalAreaCuts(const RingSet& rings, const Vec2& normal, int n,
                                                bool polish = true);

/// Strip normal for a strip heading: the cuts are lines along (cos h, sin h).
[[nodiscard]] Vec2 stripNormal(double heading);

/// Estimated lawnmower turns of n equal-area strips at `heading`: sum over strips of
/// ceil(width across / swath).
[[nodiscard]] long estimatedTurns(const RingSet& rings, double heading, int n, double swath);

/// The heading (in [0, pi)) with the fewest estimated turns among the edge directions of the
/// counter-clockwise rings and `steps` evenly spaced headings in [0, pi). Ties: the first one
/// in ascending order of heading.
[[nodiscard]] double fewestTurnsHeading(const RingSet& rings, int n, double swath, int steps);

/// Area of the interior inside the wedge of angles [start, start + sweep] about `centre`
/// (0 <= sweep <= 2 pi). Triangle fan from the centre over each edge's part in the wedge;
/// the centre must not lie on an edge.
[[nodiscard]] double wedgeArea(const RingSet& rings, const Vec2& centre, double start,
                               double sweep);

/// The n-1 sweeps 0 < s_1 < ... < s_{n-1} < 2 pi from `start` such that the wedges between
/// consecutive rays have equal area; Newton steps safeguarded by bisection, to a relative
/// residual of 1e-13 of the total area.
[[nodiscard]] std::vector<double> equalAreaSweeps(const RingSet& rings, const Vec2& centre,
                                                  double start, int n);

/// The cells of a decomposed region: a graph to grow connected parts on.
struct CellGraph {
  std::vector<double> area;                  ///< m^2
  std::vector<double> travel;                ///< m, straight-line distance from home to the cell
  std::vector<Vec2> centroid;                ///< m
  std::vector<std::vector<int>> neighbours;  ///< cells sharing an edge of positive length
};

struct BalanceResult {
  std::vector<int> label;  ///< part of each cell, in [0, n)
  int moves = 0;           ///< rebalancing moves applied
};

/// Grows n parts (seeded far apart by farthest-point sampling on the graph, grown lightest
/// first) and rebalances them by moving boundary cells from heavier to lighter neighbours
/// while every part stays connected (articulation-point check). Work of a part = area / swath
/// + 2 x min travel over its cells. Cells in a connected component that got no seed go to the
/// lightest part (that part is then not connected). Deterministic.
[[nodiscard]] BalanceResult balanceCells(const CellGraph& graph, int n, double swath);

/// Work of one set of cells as balanceCells counts it.
[[nodiscard]] double cellWork(const CellGraph& graph, const std::vector<int>& cells, double swath);

}  // namespace swarmplan::partition_detail
