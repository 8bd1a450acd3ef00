#pragma once
// SensorSchedule: when a sensor that fires at `rate` Hz from t = 0 is due; rate 0 never fires
// (WorldParams refuses rate 0; the guard keeps a default-constructed schedule silent).
// Value type.

#include <limits>

#include "Tolerances.hpp"

namespace swarmplan::detail {

struct SensorSchedule {
  double period = 0.0;  ///< s
  double next = 0.0;    ///< s, time of the next reading
  explicit SensorSchedule(double rate = 0.0)
      : period(rate > 0.0 ? 1.0 / rate : 0.0),
        next(rate > 0.0 ? 0.0 : std::numeric_limits<double>::infinity()) {}
  /// True once per period, at the first call at or after the reading's time.
  bool due(double now) {
    if (now + kTimeEps < next) return false;
    next += period;
    if (next <= now + kTimeEps) next = now + period;  // never fall behind by more than a period
    return true;
  }
};

}  // namespace swarmplan::detail
