// PackedBins against a model of its contract: per cell a list with the newest item first, an
// item moved within its cell keeping its place and its new position, an item moved to another
// cell going to that cell's front, a removed item leaving the others in order. Random inserts,
// moves (within and across cells), removals and re-inserts, compared after every operation
// by box queries: the items, their order and their positions.

#include <gtest/gtest.h>

#include <algorithm>
#include <list>
#include <utility>
#include <vector>

#include "PackedBins.hpp"
#include "swarmplan/maps/Random.hpp"

namespace swarmplan {
namespace {

struct Model {
  detail::UniformGrid grid;
  std::vector<std::list<int>> cells;  // per cell, newest first
  std::vector<Vec2> position;
  std::vector<int> cellOf;

  Model(const detail::UniformGrid& g, int items)
      : grid(g),
        cells(static_cast<std::size_t>(g.cellCount())),
        position(static_cast<std::size_t>(items), Vec2(0.0, 0.0)),
        cellOf(static_cast<std::size_t>(items), -1) {}

  void insert(int i, const Vec2& p) {
    const int c = grid.cellOf(p);
    cells[static_cast<std::size_t>(c)].push_front(i);
    cellOf[static_cast<std::size_t>(i)] = c;
    position[static_cast<std::size_t>(i)] = p;
  }
  void remove(int i) {
    cells[static_cast<std::size_t>(cellOf[static_cast<std::size_t>(i)])].remove(i);
    cellOf[static_cast<std::size_t>(i)] = -1;
  }
  void move(int i, const Vec2& p) {
    if (grid.cellOf(p) == cellOf[static_cast<std::size_t>(i)]) {
      position[static_cast<std::size_t>(i)] = p;
      return;
    }
    remove(i);
    insert(i, p);
  }
  [[nodiscard]] std::vector<std::pair<int, Vec2>> query(const Vec2& lo, const Vec2& hi) const {
    std::vector<std::pair<int, Vec2>> out;
    const detail::CellRange r = grid.cells(lo, hi);
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx)
        for (const int i : cells[static_cast<std::size_t>(grid.index(cx, cy))])
          out.emplace_back(i, position[static_cast<std::size_t>(i)]);
    return out;
  }
};

std::vector<std::pair<int, Vec2>> query(const detail::PackedBins& bins, const Vec2& lo,
                                        const Vec2& hi) {
  std::vector<std::pair<int, Vec2>> out;
  bins.forEach(lo, hi, [&](int i, const Vec2& p) { out.emplace_back(i, p); });
  return out;
}

TEST(PackedBins, QueriesFollowTheNewestFirstOrderThroughMovesRemovalsAndReinserts) {
  const Box2 box{Vec2(-3.0, -3.0), Vec2(3.0, 3.0)};
  const detail::UniformGrid grid(box, 1.0);  // 36 cells
  constexpr int kItems = 60;
  detail::PackedBins bins(grid, kItems);
  Model model(grid, kItems);
  Rng rng(17);
  auto randomPoint = [&] { return Vec2(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)); };
  // A pile: many items in a few cells, so that cells hold long arrays.
  for (int i = 0; i < kItems; ++i) {
    const Vec2 p = i < 40 ? Vec2(rng.uniform(0.0, 1.5), rng.uniform(0.0, 1.5)) : randomPoint();
    bins.insert(i, p);
    model.insert(i, p);
  }
  int movedWithin = 0, movedAcross = 0, removed = 0;
  for (int step = 0; step < 4000; ++step) {
    const int i = static_cast<int>(rng.below(kItems));
    const double u = rng.uniform();
    if (!bins.contains(i)) {
      ASSERT_EQ(model.cellOf[static_cast<std::size_t>(i)], -1);
      const Vec2 p = randomPoint();
      bins.insert(i, p);
      model.insert(i, p);
    } else if (u < 0.15) {
      bins.remove(i);
      model.remove(i);
      ++removed;
    } else {
      // Half the moves are a nudge (mostly within the cell), half a jump anywhere.
      const Vec2 from = model.position[static_cast<std::size_t>(i)];
      const Vec2 p = u < 0.6 ? (from + Vec2(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)))
                                   .cwiseMax(box.min)
                                   .cwiseMin(box.max)
                             : randomPoint();
      (grid.cellOf(p) == grid.cellOf(from) ? movedWithin : movedAcross) += 1;
      bins.move(i, p);
      model.move(i, p);
    }
    ASSERT_EQ(bins.contains(i), model.cellOf[static_cast<std::size_t>(i)] >= 0);
    const Vec2 lo = randomPoint();
    const Vec2 hi = lo + Vec2(rng.uniform(0.0, 2.0), rng.uniform(0.0, 2.0));
    ASSERT_EQ(query(bins, lo, hi), model.query(lo, hi)) << "step " << step;
  }
  ASSERT_EQ(query(bins, box.min, box.max), model.query(box.min, box.max));
  // Every kind of operation happened often.
  EXPECT_GT(movedWithin, 300);
  EXPECT_GT(movedAcross, 300);
  EXPECT_GT(removed, 300);
}

}  // namespace
}  // namespace swarmplan
