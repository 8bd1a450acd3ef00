#include "swarmplan/experiment/RunPool.hpp"

#include <algorithm>
#include <cmath>

#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan::experiment {

RunRecord executeRun(const SweepPlan& plan, const RunKey& key, const StrategyRegistry& registry) {
  const Scenario scenario = plan.scenarioFor(key);
  RunOptions options;
  options.recordTrace = false;
  options.recordTracks = false;
  options.scoreInterval = 10.0;
  // The clock is read only here, for wall_seconds, never for an outcome.
  const auto started = std::chrono::steady_clock::now();
  const RunResult run = runSimulation(scenario, registry, options);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  RunRecord r;
  r.key = key;
  r.simSeconds = run.simSeconds;
  r.cubesTotal = run.cubesTotal;
  r.collected = run.collected;
  r.coverage = run.coverage;
  for (const RoverStats& s : run.roverStats) {
    r.pickups += s.pickups;
    r.failedGrabs += s.failedGrabs;
    r.dropoffs += s.dropoffs;
    r.distance += s.distance;
  }
  r.contactsWall = run.contacts.wall;
  r.contactsRover = run.contacts.rover;
  r.contactsRock = run.contacts.rock;
  // The count at the end of each whole minute: the last sample at or before 60 m seconds.
  const int minutes = static_cast<int>(std::floor(run.simSeconds / 60.0 + 1e-9));
  std::size_t i = 0;
  int count = 0;
  for (int m = 1; m <= minutes; ++m) {
    const double t = 60.0 * m + 1e-6;
    while (i < run.collectedOverTime.size() && run.collectedOverTime[i].first <= t)
      count = run.collectedOverTime[i++].second;
    r.collectedByMinute.push_back(count);
  }
  r.wallSeconds = wall;
  return r;
}

RunPool::RunPool(const SweepPlan& plan, std::vector<RunKey> runs, int jobs)
    : plan_(plan), runs_(std::move(runs)) {
  const std::size_t workers =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), runs_.size());
  workers_.reserve(workers);
  for (std::size_t w = 0; w < workers; ++w) workers_.emplace_back([this] { work(); });
}

RunPool::~RunPool() {
  stop_ = true;
  for (std::thread& t : workers_) t.join();
}

void RunPool::work() {
  try {
    const StrategyRegistry& registry = plan_.strategies();  // shared: immutable
    while (!stop_) {
      const std::size_t index = next_++;
      if (index >= runs_.size()) break;
      RunRecord record = executeRun(plan_, runs_[index], registry);
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        finished_.push_back(std::move(record));
      }
      ready_.notify_one();
    }
  } catch (...) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    stop_ = true;
    ready_.notify_one();
  }
}

std::optional<RunRecord> RunPool::poll(std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait_for(lock, wait, [this] {
    return !finished_.empty() || error_ != nullptr || delivered_ == runs_.size();
  });
  if (error_) std::rethrow_exception(error_);
  if (finished_.empty()) return std::nullopt;
  RunRecord r = std::move(finished_.front());
  finished_.pop_front();
  ++delivered_;
  return r;
}

bool RunPool::done() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return delivered_ == runs_.size();
}

}  // namespace swarmplan::experiment
