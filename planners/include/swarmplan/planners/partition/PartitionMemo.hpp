#pragma once
// PartitionMemo: repartition(), relayLayout() and splitBand() remembered for the strategies of
// one run. Every rover of a partitioned swarm splits the same field among the same rovers at the
// start (and, after a failure, again from the same reports if it heard the same ones), and every
// rover of a relay team lays out the same band and parts (and splits the band again when a
// rover joins it): one computation serves them all instead of one per rover (at 240 partitioned
// rovers the start took 47 s, 1,000 relay rovers took 10 minutes for half a minute;
// docs/PERFORMANCE.md). A result is reused only for bitwise the same inputs, so the plans are
// exactly those computed afresh. Not thread-safe: one run's strategies step one at a time
// (docs/SIMULATOR.md).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {

class PartitionMemo {
 public:
  /// Remembers up to `capacity` (>= 1) results; the oldest goes first.
  explicit PartitionMemo(std::size_t capacity = 8);

  /// repartition(field, swept, freeRovers, options), computed once per distinct input. Fields
  /// are told apart by address: the memo serves the rovers of one run, whose field is one.
  /// A call that throws remembers nothing.
  [[nodiscard]] PartitionPlan repartition(const Field& field, const SweptArea& swept,
                                          const std::vector<Pose2>& freeRovers,
                                          const PartitionOptions& options);

  /// relayLayout(field, n, options), computed once per distinct input (fields by address).
  [[nodiscard]] RelayLayout relayLayout(const Field& field, int n, const RelayOptions& options);
  /// splitBand(field, band, dropoffRovers), computed once per distinct input.
  [[nodiscard]] std::vector<Part> splitBand(const Field& field, const PolygonWithHoles& band,
                                            int dropoffRovers);

  /// Calls that computed and calls that did not, over all three functions.
  [[nodiscard]] std::size_t computed() const { return computed_; }
  [[nodiscard]] std::size_t reused() const { return reused_; }

 private:
  template <class Result>
  struct Entry {
    std::vector<std::uint64_t> key;
    Result result;
  };
  /// The remembered result for `key`, else compute() remembered (the oldest dropped at
  /// capacity).
  template <class Result, class Compute>
  Result lookup(std::vector<Entry<Result>>& entries, std::vector<std::uint64_t> key,
                Compute&& compute);

  std::size_t capacity_;
  std::vector<Entry<PartitionPlan>> plans_;  ///< oldest first
  std::vector<Entry<RelayLayout>> layouts_;
  std::vector<Entry<std::vector<Part>>> bands_;
  std::size_t computed_ = 0, reused_ = 0;
};

}  // namespace swarmplan
