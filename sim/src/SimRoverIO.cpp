#include "swarmplan/sim/SimRoverIO.hpp"

namespace swarmplan {

SimRoverIO::SimRoverIO(RoverId id, int swarmSize, Bus* bus)
    : id_(id), swarmSize_(swarmSize), bus_(bus) {}

void SimRoverIO::broadcast(const Message& message) {
  if (bus_ != nullptr) bus_->publish(id_, now_, message);
}

std::optional<GripperCommand> SimRoverIO::takeGripCommand() {
  std::optional<GripperCommand> c = gripCommand_;
  gripCommand_.reset();
  return c;
}

}  // namespace swarmplan
