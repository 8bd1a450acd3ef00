#pragma once
// StaticEdgeGrid: the Field's wall edges (outer ring) and rock edges (holes), bucketed per cell
// of a UniformGrid so that contact and sonar queries touch only nearby edges. Built once; a
// query marks edges it has visited so that an edge spanning many cells is reported once.
// Free space is on the left of every edge (outer ring counter-clockwise, holes clockwise).
// Not thread-safe (the visit marks).

#include <cstdint>
#include <vector>

#include "UniformGrid.hpp"
#include "swarmplan/maps/Field.hpp"

namespace swarmplan::detail {

enum class EdgeKind : std::uint8_t { Wall, Rock };

struct Edge {
  Vec2 a, b;
  EdgeKind kind = EdgeKind::Wall;
};

class StaticEdgeGrid {
 public:
  StaticEdgeGrid() = default;
  StaticEdgeGrid(const Field& field, const UniformGrid& grid);

  [[nodiscard]] const std::vector<Edge>& edges() const { return edges_; }

  /// forEach(p - (h, h), p + (h, h), f) for h up to half a cell, with the common empty case
  /// answered from p's cell alone (no edge registered in it or its eight neighbours).
  template <class F>
  void forEachNear(const Vec2& p, double h, F&& f) {
    if (noneNear(p, h)) return;
    forEach(p - Vec2(h, h), p + Vec2(h, h), f);
  }
  /// True when forEachNear(p, h, f) would surely call f for no edge (h up to half a cell; false
  /// means "maybe").
  [[nodiscard]] bool noneNear(const Vec2& p, double h) const {
    return h <= 0.5 * grid_.cellSize() && !near_.empty() &&
           !near_[static_cast<std::size_t>(grid_.cellOf(p))];
  }

  /// Prepares noneWithin() for boxes reaching up to h from their point (any h >= 0).
  void prepareReach(double h);
  /// True when no edge is registered in any cell of a box within the prepared reach of p
  /// (forEach over such a box calls f for no edge); false means "maybe".
  [[nodiscard]] bool noneWithin(const Vec2& p) const {
    return !within_.empty() && !within_[static_cast<std::size_t>(grid_.cellOf(p))];
  }

  /// Calls f(const Edge&) once for every edge registered in a cell overlapping [lo, hi].
  template <class F>
  void forEach(const Vec2& lo, const Vec2& hi, F&& f) {
    const CellRange r = grid_.cells(lo, hi);
    if (entriesIn(r) == 0) return;  // most queries, away from walls and rocks
    if (++stamp_ == 0) {            // wrapped: reset the marks
      std::fill(mark_.begin(), mark_.end(), 0u);
      stamp_ = 1;
    }
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx) {
        const int c = grid_.index(cx, cy);
        for (int k = start_[c]; k < start_[c + 1]; ++k) {
          const int e = items_[k];
          if (mark_[e] == stamp_) continue;
          mark_[e] = stamp_;
          f(edges_[e]);
        }
      }
  }

 private:
  UniformGrid grid_;
  std::vector<Edge> edges_;
  std::vector<int> start_;  ///< CSR: cell c holds items_[start_[c], start_[c + 1])
  std::vector<int> items_;
  /// Entries in the cells [x0, x1] x [y0, y1]: O(1) from the summed-area table.
  [[nodiscard]] int entriesIn(const CellRange& r) const {
    const int w = grid_.nx() + 1;
    return summed_[(r.y1 + 1) * w + r.x1 + 1] - summed_[r.y0 * w + r.x1 + 1] -
           summed_[(r.y1 + 1) * w + r.x0] + summed_[r.y0 * w + r.x0];
  }

  std::vector<int> summed_;           ///< (nx + 1) x (ny + 1): entries in the cells below and left
  std::vector<std::uint8_t> near_;    ///< per cell: entries in the 3 x 3 cells around it
  std::vector<std::uint8_t> within_;  ///< per cell: entries within the prepared reach
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
};

}  // namespace swarmplan::detail
