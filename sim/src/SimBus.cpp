#include "swarmplan/sim/SimBus.hpp"

#include <algorithm>
#include <string>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

SimBus::SimBus(const BusParams& params, std::uint64_t seed, int roverCount)
    : params_(params), seed_(seed) {
  if (!(params.latency >= 0.0))
    throw InputError("bus.latency: must be >= 0, got " + std::to_string(params.latency));
  if (!(params.lossProbability >= 0.0 && params.lossProbability <= 1.0))
    throw InputError("bus.loss_probability: must be in [0, 1], got " +
                     std::to_string(params.lossProbability));
  if (roverCount < 0) throw InputError("SimBus: negative rover count");
  cursor_.assign(static_cast<std::size_t>(roverCount), 0);
  lossRng_.reserve(static_cast<std::size_t>(roverCount));
  for (int i = 0; i < roverCount; ++i)
    lossRng_.emplace_back(seed, RngCategory::Bus, static_cast<std::uint64_t>(i));
}

RoverId SimBus::addListener() {
  prepareRead();  // it hears what is published from now on: what is waiting is before it
  const RoverId id{static_cast<int>(cursor_.size())};
  cursor_.push_back(base_ + envelopes_.size());
  lossRng_.emplace_back(seed_, RngCategory::Bus, static_cast<std::uint64_t>(id.value));
  return id;
}

void SimBus::publish(RoverId from, SimTime now, const Message& message) {
  incoming_.push_back(
      Record{Meta{now.seconds + params_.latency, sequence_++, from}, Envelope{from, now, message}});
}

void SimBus::insert(const Record& record) {
  // With a constant latency records arrive already in order; the search keeps the order
  // (delivery time, sender, sequence) even if a caller publishes out of time order.
  auto before = [](const Meta& a, const Meta& b) {
    if (a.deliverAt != b.deliverAt) return a.deliverAt < b.deliverAt;
    if (a.from != b.from) return a.from < b.from;
    return a.sequence < b.sequence;
  };
  if (meta_.size() == head_ || !before(record.meta, meta_.back())) {
    meta_.push_back(record.meta);
    envelopes_.push_back(record.envelope);
    return;
  }
  sequenceOrdered_ = false;
  const auto at = std::upper_bound(meta_.begin() + static_cast<std::ptrdiff_t>(head_), meta_.end(),
                                   record.meta, before);
  const std::ptrdiff_t k = at - meta_.begin();
  meta_.insert(at, record.meta);
  envelopes_.insert(envelopes_.begin() + k, record.envelope);
}

void SimBus::prepareRead() {
  // Scanning every cursor costs O(rovers): once per round of reads. (The compaction the last
  // read made due, done now: nothing has touched the log since, so it drops what it would
  // have dropped then, and the views that read handed out stay valid until this read.)
  if (collectsSinceCompact_ >= cursor_.size()) {
    collectsSinceCompact_ = 0;
    compact();
  }
  for (const Record& r : incoming_) insert(r);
  incoming_.clear();
}

void SimBus::collect(RoverId to, SimTime now, std::vector<Envelope>& out) {
  collect(to, now, out, UINT64_MAX);
}

void SimBus::discard(RoverId to, SimTime now) {
  discard(to, now, UINT64_MAX);
}

void SimBus::collect(RoverId to, SimTime now, std::vector<Envelope>& out,
                     std::uint64_t sequenceLimit) {
  if (to.index() >= cursor_.size()) return;
  prepareRead();
  std::uint64_t& cursor = cursor_[to.index()];
  std::size_t i = static_cast<std::size_t>(cursor - base_);
  Rng& rng = lossRng_[to.index()];
  const double loss = params_.lossProbability;
  // A small tolerance so that "sent + latency" computed in floating point arrives on its tick.
  const double horizon = now.seconds + 1e-9;
  for (; i < meta_.size() && meta_[i].deliverAt <= horizon && meta_[i].sequence < sequenceLimit;
       ++i) {
    if (meta_[i].from == to) continue;
    if (loss > 0.0 && rng.bernoulli(loss)) continue;
    out.push_back(envelopes_[i]);
  }
  cursor = base_ + i;
  ++collectsSinceCompact_;
}

bool SimBus::collectRuns(RoverId to, SimTime now, std::vector<std::span<const Envelope>>& runs,
                         std::uint64_t sequenceLimit) {
  runs.clear();
  if (params_.lossProbability > 0.0) return false;
  if (to.index() >= cursor_.size()) return true;
  prepareRead();
  std::uint64_t& cursor = cursor_[to.index()];
  std::size_t i = static_cast<std::size_t>(cursor - base_);
  // The same walk as collect(): runs of other rovers' messages between the recipient's own.
  const double horizon = now.seconds + 1e-9;
  std::size_t start = i;
  for (; i < meta_.size() && meta_[i].deliverAt <= horizon && meta_[i].sequence < sequenceLimit;
       ++i) {
    if (meta_[i].from != to) continue;
    if (i > start) runs.emplace_back(envelopes_.data() + start, i - start);
    start = i + 1;
  }
  if (i > start) runs.emplace_back(envelopes_.data() + start, i - start);
  cursor = base_ + i;
  ++collectsSinceCompact_;
  return true;
}

void SimBus::discard(RoverId to, SimTime now, std::uint64_t sequenceLimit) {
  if (to.index() >= cursor_.size()) return;
  prepareRead();
  std::uint64_t& cursor = cursor_[to.index()];
  const double horizon = now.seconds + 1e-9;
  const auto first = meta_.begin() + static_cast<std::ptrdiff_t>(cursor - base_);
  auto end = std::upper_bound(first, meta_.end(), horizon,
                              [](double h, const Meta& m) { return h < m.deliverAt; });
  // With a constant latency this tick's messages sort last; leave them for the next tick.
  // While every record was appended at the back the log is in sequence order too, so those
  // messages are exactly the suffix found by a binary search (the same place as the walk back,
  // which costs O(messages of the tick) per rover, O(N^2) per tick when every rover broadcasts).
  if (sequenceOrdered_) {
    end =
        std::partition_point(first, end, [&](const Meta& m) { return m.sequence < sequenceLimit; });
  } else {
    while (end != first && (end - 1)->sequence >= sequenceLimit) --end;
  }
  cursor = base_ + static_cast<std::uint64_t>(end - meta_.begin());
  ++collectsSinceCompact_;
}

void SimBus::compact() {
  std::uint64_t lowest = base_ + meta_.size();
  for (std::uint64_t c : cursor_) lowest = std::min(lowest, c);
  head_ = static_cast<std::size_t>(lowest - base_);
  // Drop the fully read prefix once it is at least half the log: amortised O(1) per message.
  if (head_ > 0 && head_ * 2 >= meta_.size()) {
    meta_.erase(meta_.begin(), meta_.begin() + static_cast<std::ptrdiff_t>(head_));
    envelopes_.erase(envelopes_.begin(), envelopes_.begin() + static_cast<std::ptrdiff_t>(head_));
    base_ += head_;
    head_ = 0;
  }
}

}  // namespace swarmplan
