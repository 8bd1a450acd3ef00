#pragma once
// PointBins: points (rover centres) binned per cell of a UniformGrid by a counting sort,
// rebuilt from scratch every tick in O(points + cells) without allocating once warm. Within a
// cell, points keep index order, so iteration is deterministic. Not thread-safe.

#include <vector>

#include "UniformGrid.hpp"

namespace swarmplan::detail {

class PointBins {
 public:
  explicit PointBins(const UniformGrid& grid = {}) : grid_(grid) {
    start_.assign(static_cast<std::size_t>(grid.cellCount()) + 1, 0);
  }

  template <class PositionOf>
  void rebuild(int count, PositionOf&& positionOf) {
    cell_.resize(static_cast<std::size_t>(count));
    items_.resize(static_cast<std::size_t>(count));
    std::fill(start_.begin(), start_.end(), 0);
    for (int i = 0; i < count; ++i) {
      cell_[i] = grid_.cellOf(positionOf(i));
      ++start_[cell_[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    fill_.assign(start_.begin(), start_.end() - 1);
    positions_.resize(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
      const int slot = fill_[cell_[i]]++;
      items_[slot] = i;
      positions_[slot] = positionOf(i);
    }
  }

  [[nodiscard]] const UniformGrid& grid() const { return grid_; }
  [[nodiscard]] int cellOfItem(int i) const { return cell_[i]; }

  /// Calls f(index, position) for every point binned in a cell overlapping [lo, hi]; the
  /// positions are the ones given at rebuild, stored in cell order (cache-friendly scans).
  template <class F>
  void forEachWithPosition(const Vec2& lo, const Vec2& hi, F&& f) const {
    const CellRange r = grid_.cells(lo, hi);
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx) {
        const int c = grid_.index(cx, cy);
        for (int k = start_[c]; k < start_[c + 1]; ++k) f(items_[k], positions_[k]);
      }
  }
  /// True if no point is binned in cell (cx, cy).
  [[nodiscard]] bool emptyCell(int cx, int cy) const {
    const int c = grid_.index(cx, cy);
    return start_[c] == start_[c + 1];
  }
  /// Calls f(index, position) for every point binned in cell (cx, cy), in index order.
  template <class F>
  void forEachInCell(int cx, int cy, F&& f) const {
    const int c = grid_.index(cx, cy);
    for (int k = start_[c]; k < start_[c + 1]; ++k) f(items_[k], positions_[k]);
  }
  /// Calls f(index) for every point binned in a cell overlapping [lo, hi].
  template <class F>
  void forEach(const Vec2& lo, const Vec2& hi, F&& f) const {
    forEachWithPosition(lo, hi, [&f](int index, const Vec2&) { f(index); });
  }

 private:
  UniformGrid grid_;
  std::vector<int> start_;
  std::vector<int> fill_;
  std::vector<int> cell_;
  std::vector<int> items_;
  std::vector<Vec2> positions_;
};

}  // namespace swarmplan::detail
