#pragma once
// Inbox: the messages delivered to a rover in a tick (RoverIO::inbox()), in delivery order, as
// one or more runs of envelopes read one after the other. A driver with its own list of
// envelopes gives one run (an Inbox converts from a span); the simulator's bus gives views
// of its shared log, split where the rover's own messages lie, so that a broadcast heard by N
// rovers is not copied N times. A value type of a few words that refers to storage it does not
// own: valid until the end of the control step that read it (RoverIO::inbox()).

#include <cstddef>
#include <iterator>
#include <span>

#include "swarmplan/swarm/Messages.hpp"

namespace swarmplan {

class Inbox {
 public:
  using Run = std::span<const Envelope>;

  class iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Envelope;
    using difference_type = std::ptrdiff_t;
    using pointer = const Envelope*;
    using reference = const Envelope&;

    iterator() = default;
    iterator(const Run* run, const Run* runsEnd) : run_(run), runsEnd_(runsEnd) { settle(); }
    reference operator*() const { return *at_; }
    pointer operator->() const { return at_; }
    iterator& operator++() {
      if (++at_ == runEnd_) {
        ++run_;
        settle();
      }
      return *this;
    }
    iterator operator++(int) {
      iterator before = *this;
      ++*this;
      return before;
    }
    friend bool operator==(const iterator& a, const iterator& b) { return a.at_ == b.at_; }

   private:
    /// Points at the first envelope of the first non-empty run from run_ on, or at nothing.
    void settle() {
      for (; run_ != runsEnd_; ++run_)
        if (!run_->empty()) {
          at_ = run_->data();
          runEnd_ = at_ + run_->size();
          return;
        }
      at_ = runEnd_ = nullptr;
    }
    const Run* run_ = nullptr;
    const Run* runsEnd_ = nullptr;
    const Envelope* at_ = nullptr;
    const Envelope* runEnd_ = nullptr;
  };

  Inbox() = default;
  /// One run (a driver's own list of envelopes).
  Inbox(Run all) : single_(all), runs_(&single_, 1) {}  // NOLINT: implicit, as a span
  /// Several runs, read in order; `runs` must outlive the Inbox (a copy points at the caller's
  /// single run otherwise, so copies of a one-run Inbox refer to their own).
  explicit Inbox(std::span<const Run> runs) : runs_(runs) {}
  Inbox(const Inbox& other) { *this = other; }
  Inbox& operator=(const Inbox& other) {
    if (other.runs_.data() == &other.single_) {
      single_ = other.single_;
      runs_ = std::span<const Run>(&single_, 1);
    } else {
      single_ = Run();
      runs_ = other.runs_;
    }
    return *this;
  }

  [[nodiscard]] iterator begin() const { return {runs_.data(), runs_.data() + runs_.size()}; }
  [[nodiscard]] iterator end() const { return {}; }
  [[nodiscard]] std::size_t size() const {
    std::size_t n = 0;
    for (const Run& r : runs_) n += r.size();
    return n;
  }
  [[nodiscard]] bool empty() const { return size() == 0; }

 private:
  Run single_;
  std::span<const Run> runs_;
};

}  // namespace swarmplan
