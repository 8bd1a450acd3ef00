#pragma once
// The simulator's sine and cosine: both from one range reduction, in plain double arithmetic
// (no table, no library call, inlined): 7.5 ns for both against 10.5 ns for glibc's sin and
// cos (bench_maps BM_SinCos, BM_LibmSinCos), and a rover's heading no longer depends on which
// libm (or which of its CPU variants) the binary meets. Within
// 2.5 ulp of the true value for |x| < 1e5; beyond that, and for a NaN or an infinity,
// std::sin and std::cos.
//
// The reduction: k = x * 2/pi rounded to the nearest integer (adding and subtracting 1.5 * 2^52
// rounds it in the default rounding mode), r = x - k pi/2 with pi/2 in three parts, the first
// two of 33 bits so that k times them is exact for |k| < 2^20. The kernels: the Taylor series
// of sin and cos on [-pi/4, pi/4] up to r^17 and r^18, whose first omitted terms are below
// 1e-17 there. Should a compiler fuse x * 2/pi + 1.5 * 2^52, k may round the other way at a
// half-integer: r then lies just past pi/4, where the kernels still hold.

#include <cmath>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

struct SinCos {
  double sin;
  double cos;
};

[[nodiscard]] inline SinCos sinCos(double x) {
  if (!(std::abs(x) < 1e5)) return {std::sin(x), std::cos(x)};
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kPio2Hi = 1.5707963267341256;      // pi/2's first 33 bits
  constexpr double kPio2Mid = 6.077100506303966e-11;  // its next 33 bits
  constexpr double kPio2Lo = 2.0222662487959506e-21;  // the rest, rounded
  constexpr double kRound = 6755399441055744.0;       // 1.5 * 2^52
  const double k = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const double z = r * r;
  const double s =
      r + r * z *
              (-1.0 / 6.0 +
               z * (1.0 / 120.0 +
                    z * (-1.0 / 5040.0 +
                         z * (1.0 / 362880.0 + z * (-1.0 / 39916800.0 +
                                                    z * (1.0 / 6227020800.0 +
                                                         z * (-1.0 / 1307674368000.0 +
                                                              z * (1.0 / 355687428096000.0))))))));
  const double c =
      1.0 - 0.5 * z +
      z * z *
          (1.0 / 24.0 +
           z * (-1.0 / 720.0 +
                z * (1.0 / 40320.0 +
                     z * (-1.0 / 3628800.0 +
                          z * (1.0 / 479001600.0 + z * (-1.0 / 87178291200.0 +
                                                        z * (1.0 / 20922789888000.0 +
                                                             z * (-1.0 / 6402373705728000.0))))))));
  switch (static_cast<long long>(k) & 3) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

/// (cos yaw, sin yaw): the unit vector of a heading.
[[nodiscard]] inline Vec2 headingVector(double yaw) {
  const SinCos v = sinCos(yaw);
  return Vec2(v.cos, v.sin);
}

}  // namespace swarmplan
