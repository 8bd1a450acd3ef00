#pragma once
// PartitionMemo: repartition() remembered for the strategies of one run. Every rover of a
// partitioned swarm splits the same field among the same rovers at the start (and, after a
// failure, again from the same reports if it heard the same ones): one computation serves them
// all instead of one per rover (at 240 rovers the start took 47 s; docs/PERFORMANCE.md). A
// result is reused only for bitwise the same inputs, so the plans are exactly those computed
// afresh. Not thread-safe: one run's strategies step one at a time (docs/SIMULATOR.md).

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

  [[nodiscard]] std::size_t computed() const { return computed_; }  ///< calls that computed
  [[nodiscard]] std::size_t reused() const { return reused_; }      ///< calls that did not

 private:
  struct Entry {
    std::vector<std::uint64_t> key;
    PartitionPlan plan;
  };
  std::size_t capacity_;
  std::vector<Entry> entries_;  ///< oldest first
  std::size_t computed_ = 0, reused_ = 0;
};

}  // namespace swarmplan
