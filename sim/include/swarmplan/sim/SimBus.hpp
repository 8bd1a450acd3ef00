#pragma once
// SimBus: the simulator's Bus. Every message published by one rover is offered to every other
// rover once its delivery time (sent + BusParams::latency) has come; each (message, recipient)
// pair is lost with BusParams::lossProbability, drawn from the recipient's stream
// Rng(seed, RngCategory::Bus, recipient). Messages live once in a shared log and each rover
// keeps a read cursor, so a broadcast is never copied N times: without loss, collectRuns()
// hands a rover views of the log itself (its delivered messages, split where its own lie),
// and the cost is a scan of the messages in flight (broadcast to all is O(N) per recipient)
// but no copy. Delivery order is (delivery time, sender id, send order). Listeners that are
// not rovers (the shared map's writer) join with addListener(): they hear every rover, with
// the same latency and loss, and must collect or discard every tick or the log cannot shrink.
// A published message waits outside the log until the next collect or discard, so that views
// stay valid until then. Not thread-safe.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/swarm/Bus.hpp"

namespace swarmplan {

class SimBus final : public Bus {
 public:
  /// Throws InputError for a negative latency or a loss probability outside [0, 1].
  SimBus(const BusParams& params, std::uint64_t seed, int roverCount);

  /// Adds a recipient that is not a rover and returns its id (roverCount, roverCount + 1, ...);
  /// its loss stream is Rng(seed, RngCategory::Bus, id). It hears what was published from now on.
  RoverId addListener();

  void publish(RoverId from, SimTime now, const Message& message) override;
  void collect(RoverId to, SimTime now, std::vector<Envelope>& out) override;
  /// Advances `to`'s cursor past the messages delivered by `now` without copying them
  /// (O(log n)); loss is not drawn for messages nobody reads.
  void discard(RoverId to, SimTime now) override;
  /// As collect() and discard(), but only for messages published before the
  /// `sequenceLimit`-th: a lazy reader in tick t must not hear what was sent in tick t.
  void collect(RoverId to, SimTime now, std::vector<Envelope>& out, std::uint64_t sequenceLimit);
  void discard(RoverId to, SimTime now, std::uint64_t sequenceLimit);
  /// collect(to, now, out, sequenceLimit) without copying, when nothing can be lost
  /// (lossProbability 0): sets `runs` to views of the log whose envelopes, in order, are what
  /// collect() would append, and returns true; valid until the next collect or discard by
  /// anyone. With loss it does nothing and returns false (collect() draws the losses).
  bool collectRuns(RoverId to, SimTime now, std::vector<std::span<const Envelope>>& runs,
                   std::uint64_t sequenceLimit);

  /// Messages still held because some rover has not collected them yet.
  [[nodiscard]] std::size_t pending() const { return envelopes_.size() - head_ + incoming_.size(); }
  /// Messages published so far.
  [[nodiscard]] std::uint64_t published() const { return sequence_; }

 private:
  /// What delivery looks at of a logged message, apart from the message.
  struct Meta {
    double deliverAt = 0.0;
    std::uint64_t sequence = 0;
    RoverId from;
  };
  struct Record {
    Meta meta;
    Envelope envelope;
  };
  /// Before a read: the compaction the previous reads made due, then the messages published
  /// since, into the log in order (as if each had gone in when it was published).
  void prepareRead();
  void insert(const Record& record);
  void compact();

  BusParams params_;
  std::uint64_t seed_ = 0;
  /// The log, ordered by (deliverAt, sender, sequence): per message its Meta and its envelope
  std::vector<Meta> meta_;
  std::vector<Envelope> envelopes_;
  std::vector<Record> incoming_;       ///< published since the last read, in publish order
  std::size_t head_ = 0;               ///< the log's [0, head_) has been read by every rover
  std::uint64_t base_ = 0;             ///< absolute index of the log's first message
  std::vector<std::uint64_t> cursor_;  ///< per rover: absolute index of the next unread record
  std::vector<Rng> lossRng_;
  std::uint64_t sequence_ = 0;
  std::size_t collectsSinceCompact_ = 0;
  bool sequenceOrdered_ = true;  ///< no record was ever inserted before the back of the log
};

}  // namespace swarmplan
