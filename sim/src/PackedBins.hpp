#pragma once
// PackedBins: items (cubes on the ground) binned per cell of a UniformGrid, each cell's items
// and their positions side by side in one array, so that a query reads memory in order and
// hands the caller each item's position with its index (no dependent load per item).
// Iteration order within a cell is the newest first: an item inserted later comes before the
// ones already there, and an item that moves within its cell keeps its place. Moving an item
// to another cell, removing it (a grab) or inserting it (a release) costs the items of the
// cells concerned, a few at most but for piles. The order is a deterministic function of the
// run. Not thread-safe for writing; queries may run concurrently.

#include <cstddef>
#include <vector>

#include "UniformGrid.hpp"

namespace swarmplan::detail {

class PackedBins {
 public:
  PackedBins() = default;
  PackedBins(const UniformGrid& grid, int items)
      : grid_(grid),
        cells_(static_cast<std::size_t>(grid.cellCount())),
        cell_(static_cast<std::size_t>(items), -1),
        slot_(static_cast<std::size_t>(items), 0) {}

  [[nodiscard]] bool contains(int i) const { return cell_[static_cast<std::size_t>(i)] >= 0; }

  void insert(int i, const Vec2& p) {
    const int c = grid_.cellOf(p);
    std::vector<Item>& items = cells_[static_cast<std::size_t>(c)];
    cell_[static_cast<std::size_t>(i)] = c;
    slot_[static_cast<std::size_t>(i)] = items.size();
    items.push_back(Item{p.x(), p.y(), i});  // the array's end is the cell's front
  }
  void remove(int i) {
    const int c = cell_[static_cast<std::size_t>(i)];
    if (c < 0) return;
    std::vector<Item>& items = cells_[static_cast<std::size_t>(c)];
    const std::size_t s = slot_[static_cast<std::size_t>(i)];
    items.erase(items.begin() + static_cast<std::ptrdiff_t>(s));
    for (std::size_t k = s; k < items.size(); ++k)
      slot_[static_cast<std::size_t>(items[k].index)] = k;
    cell_[static_cast<std::size_t>(i)] = -1;
  }
  /// Call after item i moved to p.
  void move(int i, const Vec2& p) {
    const int c = cell_[static_cast<std::size_t>(i)];
    if (c == grid_.cellOf(p)) {
      Item& item = cells_[static_cast<std::size_t>(c)][slot_[static_cast<std::size_t>(i)]];
      item.x = p.x();
      item.y = p.y();
      return;
    }
    remove(i);
    insert(i, p);
  }

  /// Calls f(index, position) for every item in a cell overlapping [lo, hi]. f must not move
  /// items.
  template <class F>
  void forEach(const Vec2& lo, const Vec2& hi, F&& f) const {
    const CellRange r = grid_.cells(lo, hi);
    for (int cy = r.y0; cy <= r.y1; ++cy) {
      const std::vector<Item>* row = cells_.data() + grid_.index(0, cy);
      for (int cx = r.x0; cx <= r.x1; ++cx) {
        const Item* first = row[cx].data();
        for (const Item* item = first + row[cx].size(); item != first;) {
          --item;
          f(item->index, Vec2(item->x, item->y));
        }
      }
    }
  }

 private:
  struct Item {
    double x, y;
    int index;
  };
  UniformGrid grid_;
  std::vector<std::vector<Item>> cells_;
  std::vector<int> cell_;          ///< per item, its cell or -1
  std::vector<std::size_t> slot_;  ///< per item in a cell, its place in the cell's array
};

}  // namespace swarmplan::detail
