#pragma once
// RoverIndex: where each rover's entry sits in a list kept per rover (the peers heard, their
// claims), found in O(1). A swarm of n rovers hears n poses a period, so finding the sender
// must not cost n as well. Ids in [0, kDirectIds) are looked up directly; any other id (a
// driver's own numbering) by a search of the few such ids seen. Not thread-safe for writing.

#include <algorithm>
#include <utility>
#include <vector>

#include "swarmplan/maps/RoverId.hpp"

namespace swarmplan {

class RoverIndex {
 public:
  static constexpr int kDirectIds = 1 << 16;

  /// The position recorded for `id`, or -1.
  [[nodiscard]] int find(RoverId id) const {
    if (id.value >= 0 && id.value < kDirectIds)
      return id.index() < direct_.size() ? direct_[id.index()] - 1 : -1;
    const auto it = std::find_if(other_.begin(), other_.end(),
                                 [&](const std::pair<RoverId, int>& e) { return e.first == id; });
    return it == other_.end() ? -1 : it->second;
  }
  /// Records `position` (>= 0) for `id`.
  void set(RoverId id, int position) {
    if (id.value >= 0 && id.value < kDirectIds) {
      if (direct_.size() <= id.index()) direct_.resize(id.index() + 1, 0);
      direct_[id.index()] = position + 1;
      return;
    }
    for (auto& e : other_)
      if (e.first == id) {
        e.second = position;
        return;
      }
    other_.emplace_back(id, position);
  }

 private:
  std::vector<int> direct_;  ///< position + 1 by id; 0: none
  std::vector<std::pair<RoverId, int>> other_;
};

}  // namespace swarmplan
