#pragma once
// TraceTable: trace.csv (docs/SIMULATOR.md) as the run page's columns: per frame its time,
// per rover and frame (rover-major) position in cm, yaw in mrad, state index and carrying.

#include <cstdint>
#include <string>
#include <vector>

namespace swarmplan::viewer {

struct TraceTable {
  int rovers = 0;
  std::vector<double> times;
  std::vector<std::int32_t> x, y, yaw, state, carrying;  ///< [rover * frames + frame]
  std::vector<std::int32_t> collected;                   ///< per frame
  std::vector<std::string> states;
  [[nodiscard]] int frames() const { return static_cast<int>(times.size()); }
};

/// InputError naming `source` and the line for a wrong header, a malformed or missing field,
/// rovers out of order, a last line without its newline or a last frame missing rovers.
[[nodiscard]] TraceTable parseTrace(const std::string& csv, const std::string& source);

}  // namespace swarmplan::viewer
