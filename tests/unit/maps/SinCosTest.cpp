// sinCos against the long double sine and cosine: within 2.5 ulp of the double nearest the true
// value over the angles a simulator meets (and near every multiple of pi/4, where the range
// reduction changes quadrant), the Pythagorean identity, and libm's values where it hands over.
#include "swarmplan/maps/SinCos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "swarmplan/maps/Random.hpp"

namespace swarmplan {
namespace {

/// |got - want| in units of the last place of `want` rounded to a double.
double ulpError(double got, long double want) {
  const double nearest = static_cast<double>(want);
  const double ulp = std::nextafter(std::abs(nearest), std::numeric_limits<double>::infinity()) -
                     std::abs(nearest);
  return static_cast<double>(std::abs(static_cast<long double>(got) - want) / ulp);
}

void expectClose(double x) {
  const SinCos v = sinCos(x);
  const long double lx = x;
  ASSERT_LE(ulpError(v.sin, std::sin(lx)), 2.5) << "sin " << x;
  ASSERT_LE(ulpError(v.cos, std::cos(lx)), 2.5) << "cos " << x;
}

TEST(SinCos, WithinTwoAndAHalfUlpOfTheTrueValue) {
  Rng rng(5);
  for (int k = 0; k < 300000; ++k) expectClose(rng.uniform(-4.0 * kPi, 4.0 * kPi));
  for (int k = 0; k < 100000; ++k) expectClose(rng.uniform(-1e5, 1e5));
  // Around the quadrant boundaries and the zeros: the reduction's k changes there and the
  // result is small, so an error in the reduction shows in many ulp.
  for (int m = -400; m <= 400; ++m) {
    const double centre = m * (kPi / 4.0);
    double x = centre;
    for (int step = 0; step < 40; ++step) x = std::nextafter(x, -1e6);
    for (int step = 0; step < 80; ++step, x = std::nextafter(x, 1e6)) expectClose(x);
    for (double d = 1e-9; d < 1.0; d *= 3.0) {
      expectClose(centre + d);
      expectClose(centre - d);
    }
  }
}

TEST(SinCos, IsAUnitVectorAndKeepsTheSymmetries) {
  Rng rng(6);
  for (int k = 0; k < 100000; ++k) {
    const double x = rng.uniform(-100.0, 100.0);
    const SinCos v = sinCos(x);
    EXPECT_NEAR(v.sin * v.sin + v.cos * v.cos, 1.0, 4.5e-16) << x;
    const SinCos m = sinCos(-x);
    EXPECT_EQ(m.sin, -v.sin) << x;  // the reduction and both kernels are odd/even in x
    EXPECT_EQ(m.cos, v.cos) << x;
  }
  EXPECT_EQ(sinCos(0.0).sin, 0.0);
  EXPECT_EQ(sinCos(0.0).cos, 1.0);
  const Vec2 h = headingVector(kPi / 2.0);
  EXPECT_NEAR(h.x(), 0.0, 1e-16);
  EXPECT_EQ(h.y(), 1.0);
}

TEST(SinCos, HandsHugeAndNonFiniteAnglesToLibm) {
  for (const double x : {1e5, -1e5, 3.7e9, -1e300}) {
    EXPECT_EQ(sinCos(x).sin, std::sin(x)) << x;
    EXPECT_EQ(sinCos(x).cos, std::cos(x)) << x;
  }
  EXPECT_TRUE(std::isnan(sinCos(std::numeric_limits<double>::quiet_NaN()).sin));
  EXPECT_TRUE(std::isnan(sinCos(std::numeric_limits<double>::infinity()).cos));
}

}  // namespace
}  // namespace swarmplan
