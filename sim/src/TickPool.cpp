#include "swarmplan/sim/TickPool.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#if defined(__linux__)
#include <sched.h>
#endif

#include "swarmplan/maps/Errors.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace swarmplan {

namespace {

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

/// How a thread waits for the next part, or for the other parts to end: it polls, then polls
/// giving its core to any other thread that wants it (more threads than cores: the thread it
/// waits for may be that one), then sleeps on the atomic. A tick's parts come microseconds
/// apart; a futex wake-up costs tens of microseconds.
constexpr int kSpins = 256;
constexpr int kYields = 1 << 12;

template <class Changed>
void awaitChange(Changed changed) {
  for (int k = 0; k < kSpins; ++k) {
    if (changed()) return;
    cpuRelax();
  }
  for (int k = 0; k < kYields; ++k) {
    if (changed()) return;
    std::this_thread::yield();
  }
}

}  // namespace

int TickPool::availableCpus() {
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void TickPool::checkThreads(int threads) {
  if (threads < 1 || threads > 256)
    throw InputError("threads: " + std::to_string(threads) + " is not in 1..256");
}

TickPool::TickPool(int threads) : threads_(threads) {
  checkThreads(threads);
  errors_.resize(static_cast<std::size_t>(threads));
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  try {
    for (int k = 1; k < threads; ++k) workers_.emplace_back([this, k] { work(k); });
  } catch (...) {  // no thread to be had: stop the ones started, then report
    stopWorkers();
    throw;
  }
}

void TickPool::stopWorkers() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& w : workers_) w.join();
  workers_.clear();
}

TickPool::~TickPool() {
  stopWorkers();
}

void TickPool::run(const std::function<void(int)>& part) {
  ++runs_;
  if (threads_ == 1) {
    part(0);
    return;
  }
  job_ = &part;
  pending_.store(threads_ - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);  // publishes job_ and pending_
  generation_.notify_all();
  try {
    part(0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  awaitChange([&] { return pending_.load(std::memory_order_acquire) == 0; });
  int left = pending_.load(std::memory_order_acquire);
  while (left != 0) {
    pending_.wait(left, std::memory_order_acquire);
    left = pending_.load(std::memory_order_acquire);
  }
  job_ = nullptr;
  for (std::exception_ptr& e : errors_) {
    if (!e) continue;
    std::exception_ptr first = e;
    for (std::exception_ptr& other : errors_) other = nullptr;
    std::rethrow_exception(first);
  }
}

void TickPool::work(int k) {
  std::uint64_t seen = 0;
  for (;;) {
    awaitChange([&] { return generation_.load(std::memory_order_acquire) != seen; });
    std::uint64_t g = generation_.load(std::memory_order_acquire);
    while (g == seen) {
      generation_.wait(seen, std::memory_order_acquire);
      g = generation_.load(std::memory_order_acquire);
    }
    seen = g;
    if (stop_.load(std::memory_order_relaxed)) return;
    try {
      (*job_)(k);
    } catch (...) {
      errors_[static_cast<std::size_t>(k)] = std::current_exception();
    }
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace swarmplan
