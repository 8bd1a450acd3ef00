#pragma once
// SimTime: seconds since the start of a run. Time always comes in as a parameter; nothing in the
// libraries reads the wall clock.

#include <compare>

namespace swarmplan {

struct SimTime {
  double seconds = 0.0;
  auto operator<=>(const SimTime&) const = default;
};

}  // namespace swarmplan
