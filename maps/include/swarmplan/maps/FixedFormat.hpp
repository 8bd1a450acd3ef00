#pragma once
// writeFixed: a double as printf's "%.*f" prints it in the C locale (correctly rounded, ties to
// even, a '-' for any negative value, -0 included), for the trace's millions of numbers. The
// digits come from the exact value: a finite double is m * 2^-s with integers m < 2^53 and s,
// so v * 10^p is m * 10^p / 2^s, whose quotient and remainder a 128-bit integer holds exactly;
// the remainder against half of 2^s decides the rounding, as printf's exact arithmetic does.
// The fast path takes p <= 9 and |v| < 2^33 (the quotient fits 64 bits); values under 2^-75
// round to zero at any such p. Anything else (larger, not finite, p > 9, a short buffer) goes
// to std::to_chars, which prints the same. Header-only; no state.

#include <bit>
#include <charconv>
#include <cstdint>

namespace swarmplan {

__extension__ using FixedFormatU128 = unsigned __int128;  // GCC and Clang; exact products

/// Writes v with `precision` digits after the point from `at` and returns the end. Up to 31
/// characters on the fast path; std::to_chars's needs otherwise (when they do not fit it fails,
/// and this returns `end`, as std::to_chars does).
inline char* writeFixed(char* at, char* end, double v, int precision) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  // v = m * 2^-shift; subnormals have no implicit bit and the smallest exponent.
  const std::uint64_t m = biased == 0 ? fraction : (fraction | (std::uint64_t{1} << 52));
  const int shift = 1075 - (biased == 0 ? 1 : biased);
  if (precision < 0 || precision > 9 || biased == 0x7ff || shift < 20 || end - at < 32)
    return std::to_chars(at, end, v, std::chars_format::fixed, precision).ptr;
  constexpr std::uint32_t kPow10[10] = {1,      10,      100,      1000,      10000,
                                        100000, 1000000, 10000000, 100000000, 1000000000};
  const std::uint64_t unit = kPow10[precision];
  std::uint64_t digits = 0;  // round(|v| * 10^p), ties to even
  if (m != 0 && shift < 128) {
    const FixedFormatU128 scaled = static_cast<FixedFormatU128>(m) * unit;  // < 2^83
    const FixedFormatU128 one = 1;
    const FixedFormatU128 rest = scaled & ((one << shift) - 1);
    const FixedFormatU128 half = one << (shift - 1);
    digits = static_cast<std::uint64_t>(scaled >> shift);  // < 2^63: shift >= 20
    if (rest > half || (rest == half && (digits & 1) != 0)) ++digits;
  }
  if ((bits >> 63) != 0) *at++ = '-';
  at = std::to_chars(at, end, digits / unit).ptr;
  if (precision > 0) {
    *at++ = '.';
    std::uint64_t f = digits % unit;
    for (int k = precision - 1; k >= 0; --k) {
      at[k] = static_cast<char>('0' + f % 10);
      f /= 10;
    }
    at += precision;
  }
  return at;
}

}  // namespace swarmplan
