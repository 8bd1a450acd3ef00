// PointBins against a brute-force binning: every cell lists exactly its points, in index order,
// with their positions, whether the rebuild took the counting sort (many points for the cells)
// or the sparse sort (few), and across rebuilds that switch between the two and move points
// out of the cells they occupied (a cell left stale by the sparse clearing would show here).

#include <gtest/gtest.h>

#include <vector>

#include "PointBins.hpp"
#include "swarmplan/maps/Random.hpp"

namespace swarmplan {
namespace {

void expectBinnedAsBruteForce(const detail::PointBins& bins, const std::vector<Vec2>& points) {
  const detail::UniformGrid& grid = bins.grid();
  for (int cy = 0; cy < grid.ny(); ++cy)
    for (int cx = 0; cx < grid.nx(); ++cx) {
      std::vector<int> expected;
      for (std::size_t i = 0; i < points.size(); ++i)
        if (grid.cellOf(points[i]) == grid.index(cx, cy)) expected.push_back(static_cast<int>(i));
      std::vector<int> listed;
      bins.forEachInCell(cx, cy, [&](int i, const Vec2& p) {
        listed.push_back(i);
        EXPECT_EQ(p, points[static_cast<std::size_t>(i)]);
      });
      ASSERT_EQ(listed, expected) << "cell " << cx << ", " << cy;
      EXPECT_EQ(bins.emptyCell(cx, cy), expected.empty());
    }
  // A box query visits the points of the cells it overlaps, each once.
  std::vector<int> seen(points.size(), 0);
  bins.forEach(Vec2(-100.0, -100.0), Vec2(100.0, 100.0),
               [&](int i) { ++seen[static_cast<std::size_t>(i)]; });
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(seen[i], 1) << i;
}

TEST(PointBins, ListEveryCellsPointsInIndexOrderForFewAndManyPoints) {
  const Box2 box{Vec2(-10.0, -10.0), Vec2(10.0, 10.0)};
  detail::PointBins bins(detail::UniformGrid(box, 1.0));  // 400 cells
  Rng rng(3);
  // 3 and 40 points take the sparse sort, 60 and 500 the counting sort; in this order the
  // rebuilds go sparse -> dense -> sparse -> dense -> sparse.
  for (const int n : {3, 60, 40, 500, 3, 3, 40}) {
    std::vector<Vec2> points;
    for (int i = 0; i < n; ++i) {
      // Half of them in a corner, so that cells hold several points.
      const double s = rng.bernoulli(0.5) ? 2.0 : 9.9;
      points.emplace_back(rng.uniform(-s, s), rng.uniform(-s, s));
    }
    bins.rebuild(n, [&](int i) { return points[static_cast<std::size_t>(i)]; });
    expectBinnedAsBruteForce(bins, points);
  }
}

}  // namespace
}  // namespace swarmplan
