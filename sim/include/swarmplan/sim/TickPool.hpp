#pragma once
// TickPool: the threads that share one run's tick (RunOptions::threads, `swarmplan sim
// --threads`). run(part) calls part(k) for k = 0 .. threads() - 1, part 0 on the calling thread
// and each other part on a worker of its own, and returns when every part has returned. The
// callers split their work by k into fixed pieces (a range of rovers, a band of grid rows) that
// touch disjoint state, so what a run computes does not depend on the thread count: the same
// trace for 1, 2 or 16 threads. The workers live as long as the pool and wait between calls
// (polling, then polling while yielding their core, then asleep on an atomic), so a call costs
// a microsecond or two, not a thread.

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

namespace swarmplan {

class TickPool {
 public:
  /// `threads` in 1..256 (1: no workers, run() calls part(0) and returns); else InputError.
  explicit TickPool(int threads);
  /// The constructor's check alone: InputError unless `threads` is in 1..256.
  static void checkThreads(int threads);
  ~TickPool();
  TickPool(const TickPool&) = delete;
  TickPool& operator=(const TickPool&) = delete;

  [[nodiscard]] int threads() const { return threads_; }
  /// Calls of run() so far (the tests' evidence that a phase was shared).
  [[nodiscard]] std::uint64_t runs() const { return runs_; }

  /// Calls part(k) for every k in [0, threads()), concurrently, and waits for all of them.
  /// If parts throw, the exception of the lowest such k is rethrown after all have returned.
  /// Not reentrant: a part must not call run() on the same pool.
  void run(const std::function<void(int)>& part);

  /// The CPUs this process may run on (its affinity mask; at least 1). More threads than
  /// these only take turns on them, and each turn costs more than it shares.
  [[nodiscard]] static int availableCpus();

  /// The k-th of `parts` contiguous, nearly equal pieces of [0, n): [begin, end).
  [[nodiscard]] static std::pair<int, int> piece(int n, int parts, int k) {
    const auto at = [&](int j) {
      return static_cast<int>(static_cast<std::int64_t>(n) * j / parts);
    };
    return {at(k), at(k + 1)};
  }

 private:
  void work(int k);
  void stopWorkers();

  int threads_;
  std::uint64_t runs_ = 0;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* job_ = nullptr;
  std::vector<std::exception_ptr> errors_;
  std::atomic<std::uint64_t> generation_{0};  ///< one more per run(); the workers wait on it
  std::atomic<int> pending_{0};               ///< workers still in this run's part
  std::atomic<bool> stop_{false};
};

}  // namespace swarmplan
