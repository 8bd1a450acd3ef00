// writeFixed against snprintf's "%.*f" (glibc: exact, ties to even): random values of every
// magnitude, exact ties at each precision, values a hair either side of a tie, zeros of both
// signs, subnormals, and the values the fast path hands to std::to_chars.
#include "swarmplan/maps/FixedFormat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "swarmplan/maps/Random.hpp"

namespace swarmplan {
namespace {

std::string viaPrintf(double v, int precision) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  return buf;
}

std::string viaWriteFixed(double v, int precision) {
  char buf[512];
  return std::string(buf, writeFixed(buf, buf + sizeof buf, v, precision));
}

TEST(FixedFormat, PrintsAsPrintfAtEveryMagnitudeAndPrecision) {
  Rng rng(41);
  int checked = 0;
  for (int k = 0; k < 200000; ++k) {
    // Magnitudes from 1e-12 to 1e15 (the fast path ends at 2^33), both signs.
    const double v = (rng.bernoulli(0.5) ? -1.0 : 1.0) * std::pow(10.0, rng.uniform(-12.0, 15.0));
    const int precision = static_cast<int>(rng.uniform(0.0, 10.0));
    ASSERT_EQ(viaWriteFixed(v, precision), viaPrintf(v, precision)) << v << " %." << precision;
    ++checked;
  }
  // The trace's own values: positions, headings and times on a 0.1 s grid.
  for (int k = 0; k < 100000; ++k) {
    const double x = rng.uniform(-60.0, 60.0), t = 0.1 * k;
    ASSERT_EQ(viaWriteFixed(x, 4), viaPrintf(x, 4)) << x;
    ASSERT_EQ(viaWriteFixed(t, 3), viaPrintf(t, 3)) << t;
  }
  EXPECT_EQ(checked, 200000);
}

TEST(FixedFormat, RoundsExactTiesToEvenAndNeighboursAway) {
  // j / 2^b is exact; with b <= p + something it sits on or near the p-digit grid's midpoints.
  for (int precision = 0; precision <= 9; ++precision)
    for (int b = 1; b <= 12; ++b)
      for (int j = -3000; j <= 3000; j += 7) {
        const double tie = std::ldexp(static_cast<double>(j), -b);
        for (const double v : {tie, std::nextafter(tie, 1e300), std::nextafter(tie, -1e300)})
          ASSERT_EQ(viaWriteFixed(v, precision), viaPrintf(v, precision))
              << v << " %." << precision;
      }
  // Halves at precision 0: 0.5 -> 0, 1.5 -> 2, 2.5 -> 2, -0.5 -> -0.
  EXPECT_EQ(viaWriteFixed(0.5, 0), "0");
  EXPECT_EQ(viaWriteFixed(1.5, 0), "2");
  EXPECT_EQ(viaWriteFixed(2.5, 0), "2");
  EXPECT_EQ(viaWriteFixed(-0.5, 0), "-0");
  EXPECT_EQ(viaWriteFixed(0.03125, 4), "0.0312");
  EXPECT_EQ(viaWriteFixed(0.09375, 4), "0.0938");
}

TEST(FixedFormat, ZerosSubnormalsAndTheLibrarysRange) {
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double big = std::ldexp(1.0, 33);
  for (const double v : {0.0, -0.0, tiny, -tiny, 1e-300, -1e-300, 4.9e-10, 5e-10, 5.1e-10,
                         std::nextafter(big, 0.0), big, -big, 1e20, -1e300, 123456789.987654321})
    for (int precision = 0; precision <= 9; ++precision)
      EXPECT_EQ(viaWriteFixed(v, precision), viaPrintf(v, precision)) << v << " %." << precision;
  EXPECT_EQ(viaWriteFixed(-0.0, 4), "-0.0000");
  EXPECT_EQ(viaWriteFixed(1.0, 12), viaPrintf(1.0, 12));  // precision past the fast path
  // Not finite: std::to_chars's spelling (printf's too in glibc).
  EXPECT_EQ(viaWriteFixed(std::numeric_limits<double>::infinity(), 4), "inf");
  EXPECT_EQ(viaWriteFixed(-std::numeric_limits<double>::infinity(), 4), "-inf");
}

TEST(FixedFormat, AShortBufferIsLeftToTheLibrary) {
  char buf[8];
  // 12345.6789 needs 10 characters: std::to_chars fails and reports the buffer's end.
  EXPECT_EQ(writeFixed(buf, buf + sizeof buf, 12345.6789, 4), buf + sizeof buf);
  EXPECT_EQ(std::string(buf, writeFixed(buf, buf + sizeof buf, 1.25, 2)), "1.25");
}

}  // namespace
}  // namespace swarmplan
