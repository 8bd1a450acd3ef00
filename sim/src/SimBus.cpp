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
  const RoverId id{static_cast<int>(cursor_.size())};
  cursor_.push_back(base_ + log_.size());
  lossRng_.emplace_back(seed_, RngCategory::Bus, static_cast<std::uint64_t>(id.value));
  return id;
}

void SimBus::publish(RoverId from, SimTime now, const Message& message) {
  Record record{now.seconds + params_.latency, sequence_++, Envelope{from, now, message}};
  // With a constant latency records arrive already in order; the search keeps the order
  // (delivery time, sender, sequence) even if a caller publishes out of time order.
  auto before = [](const Record& a, const Record& b) {
    if (a.deliverAt != b.deliverAt) return a.deliverAt < b.deliverAt;
    if (a.envelope.from != b.envelope.from) return a.envelope.from < b.envelope.from;
    return a.sequence < b.sequence;
  };
  if (log_.size() == head_ || !before(record, log_.back())) {
    log_.push_back(std::move(record));
    return;
  }
  sequenceOrdered_ = false;
  const auto at = std::upper_bound(log_.begin() + static_cast<std::ptrdiff_t>(head_), log_.end(),
                                   record, before);
  log_.insert(at, std::move(record));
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
  std::uint64_t& cursor = cursor_[to.index()];
  std::size_t i = static_cast<std::size_t>(cursor - base_);
  Rng& rng = lossRng_[to.index()];
  const double loss = params_.lossProbability;
  // A small tolerance so that "sent + latency" computed in floating point arrives on its tick.
  const double horizon = now.seconds + 1e-9;
  for (; i < log_.size() && log_[i].deliverAt <= horizon && log_[i].sequence < sequenceLimit; ++i) {
    const Record& r = log_[i];
    if (r.envelope.from == to) continue;
    if (loss > 0.0 && rng.bernoulli(loss)) continue;
    out.push_back(r.envelope);
  }
  cursor = base_ + i;
  // Scanning every cursor costs O(rovers): do it once per round of collects.
  if (++collectsSinceCompact_ >= cursor_.size()) {
    collectsSinceCompact_ = 0;
    compact();
  }
}

void SimBus::discard(RoverId to, SimTime now, std::uint64_t sequenceLimit) {
  if (to.index() >= cursor_.size()) return;
  std::uint64_t& cursor = cursor_[to.index()];
  const double horizon = now.seconds + 1e-9;
  const auto first = log_.begin() + static_cast<std::ptrdiff_t>(cursor - base_);
  auto end = std::upper_bound(first, log_.end(), horizon,
                              [](double h, const Record& r) { return h < r.deliverAt; });
  // With a constant latency this tick's messages sort last; leave them for the next tick.
  // While every record was appended at the back the log is in sequence order too, so those
  // messages are exactly the suffix found by a binary search (the same place as the walk back,
  // which costs O(messages of the tick) per rover, O(N^2) per tick when every rover broadcasts).
  if (sequenceOrdered_) {
    end = std::partition_point(first, end,
                               [&](const Record& r) { return r.sequence < sequenceLimit; });
  } else {
    while (end != first && (end - 1)->sequence >= sequenceLimit) --end;
  }
  cursor = base_ + static_cast<std::uint64_t>(end - log_.begin());
  if (++collectsSinceCompact_ >= cursor_.size()) {
    collectsSinceCompact_ = 0;
    compact();
  }
}

void SimBus::compact() {
  std::uint64_t lowest = base_ + log_.size();
  for (std::uint64_t c : cursor_) lowest = std::min(lowest, c);
  head_ = static_cast<std::size_t>(lowest - base_);
  // Drop the fully read prefix once it is at least half the log: amortised O(1) per message.
  if (head_ > 0 && head_ * 2 >= log_.size()) {
    log_.erase(log_.begin(), log_.begin() + static_cast<std::ptrdiff_t>(head_));
    base_ += head_;
    head_ = 0;
  }
}

}  // namespace swarmplan
