#pragma once
// PointBins: points (rover centres) binned per cell of a UniformGrid, rebuilt from scratch
// every tick without allocating once warm. Many points for the cells: a counting sort,
// O(points + cells). Few (a handful of rovers in an arena of a few hundred cells): the points
// sorted by cell and only the cells they occupied last time cleared, O(points^2) with no
// per-cell work. Either way a cell's points are in index order, so iteration is
// deterministic and the same for both. Not thread-safe.

#include <algorithm>
#include <vector>

#include "UniformGrid.hpp"

namespace swarmplan::detail {

class PointBins {
 public:
  explicit PointBins(const UniformGrid& grid = {}) : grid_(grid) {
    range_.assign(static_cast<std::size_t>(grid.cellCount()), Range{});
  }

  template <class PositionOf>
  void rebuild(int count, PositionOf&& positionOf) {
    const std::size_t n = static_cast<std::size_t>(count);
    cell_.resize(n);
    items_.resize(n);
    positions_.resize(n);
    for (std::size_t i = 0; i < n; ++i) cell_[i] = grid_.cellOf(positionOf(static_cast<int>(i)));
    if (n * kSparse < range_.size()) {
      rebuildSparse(positionOf);
      return;
    }
    // Counting sort: each cell's count, then its range, then the points in index order.
    std::fill(range_.begin(), range_.end(), Range{});
    for (std::size_t i = 0; i < n; ++i) ++range_[static_cast<std::size_t>(cell_[i])].end;
    int at = 0;
    for (Range& r : range_) {
      r.begin = at;
      at += r.end;
      r.end = r.begin;  // the fill position, which ends at the range's end
    }
    for (std::size_t i = 0; i < n; ++i) {
      const int slot = range_[static_cast<std::size_t>(cell_[i])].end++;
      items_[static_cast<std::size_t>(slot)] = static_cast<int>(i);
      positions_[static_cast<std::size_t>(slot)] = positionOf(static_cast<int>(i));
    }
    occupiedKnown_ = false;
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
        const Range& range = range_[static_cast<std::size_t>(c)];
        for (int k = range.begin; k < range.end; ++k) f(items_[k], positions_[k]);
      }
  }
  /// True if no point is binned in cell (cx, cy).
  [[nodiscard]] bool emptyCell(int cx, int cy) const {
    const Range& range = range_[static_cast<std::size_t>(grid_.index(cx, cy))];
    return range.begin == range.end;
  }
  /// Calls f(index, position) for every point binned in cell (cx, cy), in index order.
  template <class F>
  void forEachInCell(int cx, int cy, F&& f) const {
    const Range& range = range_[static_cast<std::size_t>(grid_.index(cx, cy))];
    for (int k = range.begin; k < range.end; ++k) f(items_[k], positions_[k]);
  }
  /// Points binned at the last rebuild.
  [[nodiscard]] std::size_t size() const { return items_.size(); }
  /// Calls f(index, position) for every point, in cell order (index order within a cell).
  template <class F>
  void forEachPoint(F&& f) const {
    for (std::size_t k = 0; k < items_.size(); ++k) f(items_[k], positions_[k]);
  }
  /// Calls f(index) for every point binned in a cell overlapping [lo, hi].
  template <class F>
  void forEach(const Vec2& lo, const Vec2& hi, F&& f) const {
    forEachWithPosition(lo, hi, [&f](int index, const Vec2&) { f(index); });
  }

 private:
  /// Fewer points than cells / kSparse: the sparse rebuild.
  static constexpr std::size_t kSparse = 8;
  struct Range {
    int begin = 0, end = 0;  ///< the cell's points: items_[begin, end)
  };

  /// The points' indices sorted by (cell, index) by insertion (a stable sort of few points),
  /// then one range per occupied cell; the cells occupied at the last rebuild are cleared first.
  template <class PositionOf>
  void rebuildSparse(PositionOf& positionOf) {
    const std::size_t n = cell_.size();
    if (occupiedKnown_) {
      for (const int c : occupied_) range_[static_cast<std::size_t>(c)] = Range{};
    } else {
      std::fill(range_.begin(), range_.end(), Range{});
    }
    occupied_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const int c = cell_[i];
      std::size_t at = i;
      for (; at > 0 && cell_[static_cast<std::size_t>(items_[at - 1])] > c; --at)
        items_[at] = items_[at - 1];
      items_[at] = static_cast<int>(i);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const int i = items_[k];
      const int c = cell_[static_cast<std::size_t>(i)];
      Range& range = range_[static_cast<std::size_t>(c)];
      if (range.begin == range.end) {
        range.begin = static_cast<int>(k);
        occupied_.push_back(c);
      }
      range.end = static_cast<int>(k) + 1;
      positions_[k] = positionOf(i);
    }
    occupiedKnown_ = true;
  }

  UniformGrid grid_;
  std::vector<Range> range_;    ///< per cell
  std::vector<int> occupied_;   ///< the cells with points, after a sparse rebuild
  bool occupiedKnown_ = false;  ///< occupied_ lists every non-empty range
  std::vector<int> cell_;
  std::vector<int> items_;
  std::vector<Vec2> positions_;
};

}  // namespace swarmplan::detail
