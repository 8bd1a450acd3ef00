#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {
namespace {

using Matrix = std::vector<std::vector<double>>;

double totalCost(const Matrix& cost, const std::vector<int>& assignment) {
  double total = 0.0;
  for (std::size_t r = 0; r < cost.size(); ++r)
    total += cost[r][static_cast<std::size_t>(assignment[r])];
  return total;
}

bool isPermutation(std::vector<int> a) {
  std::sort(a.begin(), a.end());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != static_cast<int>(i)) return false;
  return true;
}

double bruteForce(const Matrix& cost) {
  std::vector<int> perm(cost.size());
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do best = std::min(best, totalCost(cost, perm));
  while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

Matrix randomMatrix(Rng& rng, std::size_t n, bool integer) {
  Matrix m(n, std::vector<double>(n));
  for (auto& row : m)
    for (double& v : row)
      v = integer ? static_cast<double>(rng.below(5)) : rng.uniform(-10.0, 10.0);
  return m;
}

TEST(Hungarian, EqualsBruteForceOnSmallMatrices) {
  Rng rng(1, RngCategory::Layout, 0);
  for (std::size_t n = 1; n <= 7; ++n)
    for (int trial = 0; trial < 40; ++trial) {
      const Matrix cost = randomMatrix(rng, n, trial % 2 == 0);  // integer costs: many ties
      const std::vector<int> a = hungarianAssignment(cost);
      ASSERT_EQ(a.size(), n);
      EXPECT_TRUE(isPermutation(a));
      EXPECT_NEAR(totalCost(cost, a), bruteForce(cost), 1e-9);
    }
}

TEST(Hungarian, LargeMatrixBeatsEveryCheapHeuristic) {
  Rng rng(2, RngCategory::Layout, 0);
  const std::size_t n = 80;
  const Matrix cost = randomMatrix(rng, n, false);
  const std::vector<int> a = hungarianAssignment(cost);
  ASSERT_TRUE(isPermutation(a));
  std::vector<int> identity(n);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_LE(totalCost(cost, a), totalCost(cost, identity) + 1e-9);
  // no improving swap of two rows (a necessary condition of optimality)
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto ai = static_cast<std::size_t>(a[i]);
      const auto aj = static_cast<std::size_t>(a[j]);
      EXPECT_LE(cost[i][ai] + cost[j][aj], cost[i][aj] + cost[j][ai] + 1e-9);
    }
}

TEST(Hungarian, EmptyAndInvalidInput) {
  EXPECT_TRUE(hungarianAssignment({}).empty());
  EXPECT_THROW((void)hungarianAssignment({{1.0, 2.0}, {3.0}}), InputError);
  EXPECT_THROW((void)hungarianAssignment({{1.0, 2.0}}), InputError);
  EXPECT_THROW((void)hungarianAssignment({{std::nan("")}}), InputError);
}

}  // namespace
}  // namespace swarmplan
