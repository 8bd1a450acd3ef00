#pragma once
// RunPool: runs a list of RunKeys of a SweepPlan on worker threads and hands the finished
// RunRecords to the thread that polls it. The workers share the plan and its strategy registry,
// both immutable (a run hands its strategy parameters to the factory as values). The only lock
// guards the result queue.
// executeRun is the pure part: the outcome of one run, all columns but wall_seconds a function
// of the key alone.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "swarmplan/experiment/RunsCsv.hpp"
#include "swarmplan/experiment/SweepGrid.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"

namespace swarmplan::experiment {

/// Runs `key` (without trace or tracks) with `registry` (immutable: any thread may share it);
/// measures wall_seconds.
[[nodiscard]] RunRecord executeRun(const SweepPlan& plan, const RunKey& key,
                                   const StrategyRegistry& registry);

class RunPool {
 public:
  /// Starts min(jobs, runs) workers (jobs >= 1) that take runs in the order given.
  RunPool(const SweepPlan& plan, std::vector<RunKey> runs, int jobs);
  /// Stops the workers after their current run and joins them.
  ~RunPool();
  RunPool(const RunPool&) = delete;
  RunPool& operator=(const RunPool&) = delete;

  /// A finished run, waiting up to `wait` for one; nothing when none came in time or all are
  /// delivered. Rethrows the first exception a worker met.
  [[nodiscard]] std::optional<RunRecord> poll(std::chrono::milliseconds wait);
  /// True once every run has been handed out by poll().
  [[nodiscard]] bool done() const;
  [[nodiscard]] std::size_t size() const { return runs_.size(); }

 private:
  void work();

  const SweepPlan& plan_;
  std::vector<RunKey> runs_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<RunRecord> finished_;
  std::exception_ptr error_;
  std::size_t delivered_ = 0;
  std::vector<std::thread> workers_;
};

}  // namespace swarmplan::experiment
