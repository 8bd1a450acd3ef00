#pragma once
// RoverId: a rover's identity within a swarm (0 .. N-1), a strong type so that it is never
// mixed up with an index into some other list.

#include <compare>
#include <cstddef>

namespace swarmplan {

struct RoverId {
  int value = 0;
  auto operator<=>(const RoverId&) const = default;
  [[nodiscard]] std::size_t index() const { return static_cast<std::size_t>(value); }
};

}  // namespace swarmplan
