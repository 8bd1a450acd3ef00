#include "swarmplan/sim/SimRoverIO.hpp"

namespace swarmplan {

SimRoverIO::SimRoverIO(RoverId id, int swarmSize, SimBus* bus)
    : id_(id), swarmSize_(swarmSize), bus_(bus) {}

std::span<const Envelope> SimRoverIO::inbox() const {
  if (inboxPending_) {
    inboxPending_ = false;
    inbox_.clear();
    if (bus_ != nullptr) bus_->collect(id_, inboxTime_, inbox_, inboxSequenceLimit_);
  }
  return inbox_;
}

void SimRoverIO::beginInbox(SimTime now) {
  if (inboxPending_ && bus_ != nullptr) bus_->discard(id_, inboxTime_, inboxSequenceLimit_);
  inbox_.clear();
  inboxSequenceLimit_ = bus_ != nullptr ? bus_->published() : 0;
  inboxPending_ = true;
  inboxTime_ = now;
}

void SimRoverIO::broadcast(const Message& message) {
  if (bus_ != nullptr) bus_->publish(id_, now_, message);
}

std::optional<GripperCommand> SimRoverIO::takeGripCommand() {
  std::optional<GripperCommand> c = gripCommand_;
  gripCommand_.reset();
  return c;
}

}  // namespace swarmplan
