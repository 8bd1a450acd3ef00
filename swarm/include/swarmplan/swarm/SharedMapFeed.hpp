#pragma once
// SharedMapFeed: keeps a SharedMap in step with what the swarm says on a Bus. The map listens
// as one more recipient (`listener`, an id no rover uses); update() collects the visited points
// and obstacles that have arrived by `now` and applies them in rover-id order, once per tick.
// The simulator and the rover driver both feed their map this way. Keeps references to the bus
// and the map, which must outlive it. Not thread-safe.

#include <vector>

#include "swarmplan/maps/SharedMap.hpp"
#include "swarmplan/swarm/Bus.hpp"

namespace swarmplan {

class SharedMapFeed {
 public:
  SharedMapFeed(Bus& bus, RoverId listener, SharedMap& map)
      : bus_(bus), listener_(listener), map_(map) {}

  /// Applies what arrived by `now`; returns the number of updates applied.
  std::size_t update(SimTime now) {
    inbox_.clear();
    bus_.collect(listener_, now, inbox_);
    for (const Envelope& e : inbox_) {
      if (const auto* v = std::get_if<VisitedMessage>(&e.message)) map_.queueVisited(e.from, v->point);
      else if (const auto* o = std::get_if<ObstacleMessage>(&e.message))
        map_.queueObstacle(e.from, o->point);
    }
    return map_.apply();
  }
  [[nodiscard]] const SharedMap& map() const { return map_; }

 private:
  Bus& bus_;
  RoverId listener_;
  SharedMap& map_;
  std::vector<Envelope> inbox_;
};

}  // namespace swarmplan
