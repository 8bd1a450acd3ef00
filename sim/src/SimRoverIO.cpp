#include "swarmplan/sim/SimRoverIO.hpp"

namespace swarmplan {

SimRoverIO::SimRoverIO(RoverId id, int swarmSize, SimBus* bus)
    : id_(id), swarmSize_(swarmSize), bus_(bus) {}

Inbox SimRoverIO::inbox() const {
  if (inboxPending_) {
    inboxPending_ = false;
    inbox_.clear();
    runs_.clear();
    if (bus_ != nullptr) {
      flushDiscard();
      // Without loss, views of the bus's log; with loss, a copy of what survived.
      if (!bus_->collectRuns(id_, inboxTime_, runs_, inboxSequenceLimit_)) {
        bus_->collect(id_, inboxTime_, inbox_, inboxSequenceLimit_);
        runs_.emplace_back(inbox_);
      }
    }
  }
  return Inbox(std::span<const Inbox::Run>(runs_));
}

void SimRoverIO::flushDiscard() const {
  if (discardOwed_ == 0) return;
  discardOwed_ = 0;
  bus_->discard(id_, owedTime_, owedSequenceLimit_);
}

void SimRoverIO::beginInbox(SimTime now) {
  if (inboxPending_ && bus_ != nullptr) {
    // Unread: owed to the bus, and paid with the next read or after kDiscardEvery ticks. With
    // time and sequence limits that never decrease, discarding up to the last unread tick puts
    // the cursor where discarding every tick in turn would (SimBus: the log is in delivery and
    // sequence order), so only the bus's memory notices the difference.
    owedTime_ = inboxTime_;
    owedSequenceLimit_ = inboxSequenceLimit_;
    if (++discardOwed_ >= kDiscardEvery) flushDiscard();
  }
  inbox_.clear();
  runs_.clear();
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
