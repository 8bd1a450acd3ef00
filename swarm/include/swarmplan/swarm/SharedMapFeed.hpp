#pragma once
// SharedMapFeed: keeps a SharedMap in step with what the swarm says on a Bus. The map listens
// as one more recipient (`listener`, an id no rover uses); update() collects what has arrived
// by `now` and hands it to the map's one writer (MapWriter: echoes of other rovers and of the
// known walls left out, the discs rovers stand on cleared), which applies it in rover-id order,
// once per tick. The simulator and the rover driver both feed their map this way. Keeps
// references to the bus, the map and the known field, which must outlive it. Not thread-safe.

#include <vector>

#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/swarm/Bus.hpp"
#include "swarmplan/swarm/MapWriter.hpp"

namespace swarmplan {

class SharedMapFeed {
 public:
  /// `knownField` may be null (no wall test). InputError for writer parameters out of range.
  SharedMapFeed(Bus& bus, RoverId listener, SharedMap& map, const MapWriterParams& params,
                const Field* knownField)
      : bus_(bus), listener_(listener), map_(map), writer_(map, params, knownField) {}

  /// Applies what arrived by `now`; returns the number of updates applied.
  std::size_t update(SimTime now) {
    inbox_.clear();
    bus_.collect(listener_, now, inbox_);
    writer_.hear(inbox_);
    return writer_.update(now);
  }
  [[nodiscard]] const SharedMap& map() const { return map_; }
  [[nodiscard]] const MapWriterCounts& counts() const { return writer_.counts(); }

 private:
  Bus& bus_;
  RoverId listener_;
  SharedMap& map_;
  MapWriter writer_;
  std::vector<Envelope> inbox_;
};

}  // namespace swarmplan
