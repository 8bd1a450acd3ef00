// Single-linkage clusters (scenario/LayoutClusters.hpp): chains join, gaps split, the result
// does not depend on the order of the points.

#include <gtest/gtest.h>

#include <algorithm>

#include "ErrorOf.hpp"
#include "swarmplan/scenario/LayoutClusters.hpp"

namespace swarmplan {
namespace {

TEST(LayoutClusters, AChainWithinTheLinkIsOnePile) {
  // A chain of 0.15 m steps is one pile at 0.16 m though its ends are 0.6 m apart...
  std::vector<Vec2> chain;
  for (int i = 0; i < 5; ++i) chain.emplace_back(0.15 * i, 0.0);
  EXPECT_EQ(singleLinkageClusters(chain, 0.16).size(), 1u);
  // ...and five singles at 0.14 m.
  EXPECT_EQ(singleLinkageClusters(chain, 0.14).size(), 5u);
}

TEST(LayoutClusters, CountsPilesBySizeWhateverTheOrder) {
  std::vector<Vec2> points;
  // A 3x3 grid at 0.1 m pitch, a pair, and three singles far apart.
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) points.emplace_back(2.0 + 0.1 * c, 0.1 * r);
  points.emplace_back(-2.0, 0.0);
  points.emplace_back(-2.0, 0.1);
  points.emplace_back(0.0, 3.0);
  points.emplace_back(0.0, -3.0);
  points.emplace_back(3.0, 3.0);
  std::vector<Vec2> reversed(points.rbegin(), points.rend());
  for (const auto* set : {&points, &reversed}) {
    const auto clusters = singleLinkageClusters(*set, 0.16);
    const std::map<int, int> counts = clusterSizeCounts(clusters);
    EXPECT_EQ(counts, (std::map<int, int>{{1, 3}, {2, 1}, {9, 1}}));
    // Every point in exactly one cluster, indices ascending.
    std::vector<int> all;
    for (const auto& c : clusters) {
      EXPECT_TRUE(std::is_sorted(c.begin(), c.end()));
      all.insert(all.end(), c.begin(), c.end());
    }
    std::sort(all.begin(), all.end());
    for (int i = 0; i < static_cast<int>(all.size()); ++i)
      EXPECT_EQ(all[static_cast<std::size_t>(i)], i);
    EXPECT_EQ(all.size(), set->size());
  }
  EXPECT_NE(testing::errorOf([&] { (void)singleLinkageClusters(points, -1.0); }), "");
}

}  // namespace
}  // namespace swarmplan
