#pragma once
// Numbers as text for captions and console summaries: fixed decimals, or two significant
// digits for small errors. Locale-independent (snprintf in the "C" locale of the CLI).

#include <cstdio>
#include <string>

namespace swarmplan {

/// `v` with `decimals` digits after the point, e.g. fixedText(0.4712, 3) == "0.471".
[[nodiscard]] inline std::string fixedText(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// `v` with two significant digits, e.g. shortText(3.2e-21) == "3.2e-21".
[[nodiscard]] inline std::string shortText(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

}  // namespace swarmplan
