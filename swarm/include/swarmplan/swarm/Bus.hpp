#pragma once
// Bus: one-to-many broadcast of typed messages between rovers. The simulator's SimBus adds
// latency and loss; the rover driver's bus runs over a shared topic. A sender never receives
// its own messages. Delivery order is by (delivery time, sender id, send order), so runs are
// reproducible.

#include <vector>

#include "swarmplan/swarm/Messages.hpp"

namespace swarmplan {

class Bus {
 public:
  virtual ~Bus() = default;
  /// Queues `message` from `from`, sent at `now`.
  virtual void publish(RoverId from, SimTime now, const Message& message) = 0;
  /// Appends to `out` the messages for `to` that have arrived by `now`, and forgets them.
  virtual void collect(RoverId to, SimTime now, std::vector<Envelope>& out) = 0;
  /// Forgets, unread, the messages for `to` that have arrived by `now` (a rover that did not
  /// look at its inbox this tick). The default collects and drops them.
  virtual void discard(RoverId to, SimTime now) {
    std::vector<Envelope> dropped;
    collect(to, now, dropped);
  }
};

}  // namespace swarmplan
