#pragma once
// parseSeedOption: the text of a --seed option as an unsigned 64-bit seed, for every
// executable (swarmplan, swarmplan-rover, swarmplan-sim-ros). CLI11 would wrap "-1" around to
// 2^64 - 1; here it is an error, as is anything but a plain decimal integer.

#include <charconv>
#include <cstdint>
#include <string>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

inline std::uint64_t parseSeedOption(const std::string& text) {
  std::uint64_t value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || text.front() == '-' || text.front() == '+' || ec != std::errc() ||
      ptr != last)
    throw InputError("--seed '" + text + "': the seed must be an integer in [0, 2^64)");
  return value;
}

}  // namespace swarmplan
