// Rng's distributions: the ziggurat's tables against the recurrence that defines them, and
// the normal's draws against the normal distribution (moments, a fine-binned chi-square that
// sees the layers' edges, and the tail beyond the ziggurat's base); streams are reproducible.
#include "swarmplan/maps/Random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/ZigguratTables.hpp"

namespace swarmplan {
namespace {

double density(double x) {
  return std::exp(-0.5 * x * x);
}
/// P(Z > x) for a standard normal Z.
double upperTail(double x) {
  return 0.5 * std::erfc(x / std::sqrt(2.0));
}

TEST(ZigguratTables, EveryLayerHasTheSameAreaAndTheyCloseAtTheTop) {
  using namespace detail;
  const double r = kZigTailStart, v = kZigLayerArea;
  // The base strip: the rectangle [0, r] x [0, f(r)] plus the tail, as wide as v / f(r).
  EXPECT_NEAR(r * density(r) + std::sqrt(2.0 * kPi) * upperTail(r), v, 1e-15);
  EXPECT_NEAR(kZigX[0] * density(r), v, 1e-15);
  EXPECT_EQ(kZigX[1], r);
  // Layer i: [0, X[i]) between f(X[i]) and f(X[i+1]), of area v.
  for (int i = 1; i < 127; ++i) {
    EXPECT_GT(kZigX[i], kZigX[i + 1]) << i;
    EXPECT_NEAR(kZigX[i] * (density(kZigX[i + 1]) - density(kZigX[i])), v, 1e-13) << i;
  }
  EXPECT_NEAR(kZigX[127] * (1.0 - density(kZigX[127])), v, 1e-13);  // the top reaches f(0)
  EXPECT_EQ(kZigX[128], 0.0);
  for (int i = 0; i < 128; ++i) EXPECT_EQ(kZigRatio[i], kZigX[i + 1] / kZigX[i]) << i;
}

TEST(RngNormal, MatchesTheNormalDistribution) {
  Rng rng(2024);
  constexpr int kDraws = 4000000;
  constexpr double kLo = -4.0, kHi = 4.0;
  constexpr int kBins = 400;  // 0.02 wide: narrower than the upper layers' wedges
  std::vector<long> bins(kBins, 0);
  long below = 0, above = 0, pastBase = 0;
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0, excess = 0.0, excess2 = 0.0;
  for (int k = 0; k < kDraws; ++k) {
    const double z = rng.normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    if (std::abs(z) > detail::kZigTailStart) {
      ++pastBase;
      const double e = std::abs(z) - detail::kZigTailStart;
      excess += e;
      excess2 += e * e;
    }
    if (z < kLo) {
      ++below;
    } else if (z >= kHi) {
      ++above;
    } else {
      ++bins[static_cast<std::size_t>((z - kLo) / (kHi - kLo) * kBins)];
    }
  }
  const double n = kDraws;
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  // Chi-square over the bins and both tails: 401 degrees of freedom, whose 99.9 % quantile is
  // about 401 + 3.09 sqrt(802) = 489.
  double chi2 = 0.0;
  auto add = [&](long observed, double p) {
    const double expected = n * p;
    chi2 += (observed - expected) * (observed - expected) / expected;
  };
  for (int b = 0; b < kBins; ++b) {
    const double x0 = kLo + (kHi - kLo) * b / kBins, x1 = kLo + (kHi - kLo) * (b + 1) / kBins;
    add(bins[static_cast<std::size_t>(b)], upperTail(x0) - upperTail(x1));
  }
  add(below, upperTail(-kLo));
  add(above, upperTail(kHi));
  EXPECT_LT(chi2, 489.0);
  // The tail beyond the base strip (drawn by its own method): 2 P(Z > r) = 5.8e-4, about 2,300
  // draws; five standard deviations either way.
  const double pTail = 2.0 * upperTail(detail::kZigTailStart);
  EXPECT_NEAR(pastBase / n, pTail, 5.0 * std::sqrt(pTail / n));
  // Its shape: the mean excess over r is phi(r) / P(Z > r) - r = 0.252 (an exponential of rate
  // r without the rejection would give 1 / r = 0.290).
  const double r = detail::kZigTailStart;
  const double meanExcess = density(r) / std::sqrt(2.0 * kPi) / upperTail(r) - r;
  const double m = excess / pastBase, sd = std::sqrt(excess2 / pastBase - m * m);
  EXPECT_NEAR(m, meanExcess, 5.0 * sd / std::sqrt(static_cast<double>(pastBase)));
}

TEST(RngNormal, ScalesAndIsReproducible) {
  Rng a(9), b(9), c(10);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    const double x = a.normal(2.0, 0.5);
    Rng copy = b;
    EXPECT_EQ(x, 2.0 + 0.5 * b.normal());
    EXPECT_EQ(copy.normal(2.0, 0.5), x);
    differs = differs || c.normal(2.0, 0.5) != x;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace swarmplan
