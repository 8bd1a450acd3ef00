#pragma once
// LinkedBins: items (cubes on the ground) binned per cell of a UniformGrid in intrusive
// doubly-linked lists, so that moving, removing (a grab) and re-inserting (a release) one item
// is O(1) and never allocates. Iteration order within a cell is the insertion order, which is
// a deterministic function of the run. Not thread-safe.

#include <vector>

#include "UniformGrid.hpp"

namespace swarmplan::detail {

class LinkedBins {
 public:
  LinkedBins() = default;
  LinkedBins(const UniformGrid& grid, int items)
      : grid_(grid),
        head_(static_cast<std::size_t>(grid.cellCount()), -1),
        next_(static_cast<std::size_t>(items), -1),
        prev_(static_cast<std::size_t>(items), -1),
        cell_(static_cast<std::size_t>(items), -1) {}

  [[nodiscard]] bool contains(int i) const { return cell_[i] >= 0; }

  void insert(int i, const Vec2& p) {
    const int c = grid_.cellOf(p);
    cell_[i] = c;
    prev_[i] = -1;
    next_[i] = head_[c];
    if (head_[c] >= 0) prev_[head_[c]] = i;
    head_[c] = i;
  }
  void remove(int i) {
    const int c = cell_[i];
    if (c < 0) return;
    if (prev_[i] >= 0)
      next_[prev_[i]] = next_[i];
    else
      head_[c] = next_[i];
    if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
    cell_[i] = next_[i] = prev_[i] = -1;
  }
  /// Call after item i moved to p.
  void move(int i, const Vec2& p) {
    if (cell_[i] == grid_.cellOf(p)) return;
    remove(i);
    insert(i, p);
  }

  /// Calls f(index) for every item in a cell overlapping [lo, hi]. f must not move items.
  template <class F>
  void forEach(const Vec2& lo, const Vec2& hi, F&& f) const {
    const CellRange r = grid_.cells(lo, hi);
    for (int cy = r.y0; cy <= r.y1; ++cy) {
      const int* row = head_.data() + grid_.index(0, cy);
      for (int cx = r.x0; cx <= r.x1; ++cx)
        for (int i = row[cx]; i >= 0; i = next_[i]) f(i);
    }
  }

 private:
  UniformGrid grid_;
  std::vector<int> head_;
  std::vector<int> next_;
  std::vector<int> prev_;
  std::vector<int> cell_;
};

}  // namespace swarmplan::detail
