#pragma once
// Controller: one rover's brain, stepped on a fixed tick (10 Hz in the swarmathon profile).
// It sees only its RoverIO; no wall clock, no globals. The same controller drives a simulated
// rover and a real one.

#include <string_view>

#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Reads sensors and messages from `io`, sends commands through it.
  virtual void step(SimTime now, RoverIO& io) = 0;
  /// A short name of the current behaviour state, for traces ("search", "pickup", ...).
  [[nodiscard]] virtual std::string_view stateName() const = 0;
};

}  // namespace swarmplan
