#include "DriverLoop.hpp"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

namespace swarmplan::ros1 {

namespace {

constexpr double kPoll = 0.002;  // s of wall time per wait for callbacks

/// Seconds of a steady wall clock (the clock watchdog's; never in any result).
double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ControlTicker::ControlTicker(RosNode& node, const DriverParams& params,
                             std::vector<RosRoverIO*> rovers)
    : node_(node),
      period_(1.0 / params.rate),
      rovers_(std::move(rovers)),
      master_(std::make_unique<MasterWatch>(params.masterCheckPeriod, params.masterTimeout)) {
  // On wall time ROS time is the wall clock: it cannot stand still, and a step of the system
  // clock keeps its old handling (the tick waits for it).
  if (node_.simulatedTime()) clock_.emplace(params.clockTimeout, period_);
}

bool ControlTicker::watchClock(double now) {
  const double wall = wallNow();
  switch (clock_->observe(wall, now)) {
    case ClockWatchdog::Change::Stalled: {
      std::ostringstream line;
      line << "clock: simulated time has not advanced for " << std::fixed << std::setprecision(1)
           << clock_->sinceAdvance(wall) << " s: rovers stopped";
      std::cerr << line.str() << std::endl;
      break;
    }
    case ClockWatchdog::Change::Resumed:
      std::cerr << "clock: time is moving again" << std::endl;
      break;
    case ClockWatchdog::Change::None:
      break;
  }
  if (clock_->stopDue(wall))
    for (RosRoverIO* io : rovers_) io->stop();
  return clock_->stalled();
}

bool ControlTicker::reportMaster(double now) {
  for (const MasterEvent& e : master_->takeEvents()) {
    switch (e.kind) {
      case MasterEvent::Kind::Lost:
        std::cout << "master: the ROS master at " << node_.masterUri() << " is gone"
                  << (e.detail.empty() ? "" : " (" + e.detail + ")") << " at t = " << now
                  << " s: driving on over the live connections, the watchdog still stops rovers "
                     "with stale odometry"
                  << std::endl;
        break;
      case MasterEvent::Kind::Back:
        std::cout << "master: the ROS master at " << node_.masterUri() << " is back at t = " << now
                  << " s: " << e.detail << std::endl;
        break;
      case MasterEvent::Kind::ReregisterFailed:
        failed_ = "the ROS master at " + node_.masterUri() +
                  " came back but this node could not register with it again (" + e.detail +
                  "): stopping every rover";
        std::cerr << "swarmplan-rover: " << failed_ << std::endl;
        return false;
    }
  }
  return true;
}

double ControlTicker::start(bool& ok) {
  ok = node_.waitForClock();
  next_ = node_.now();
  if (clock_) clock_->observe(wallNow(), next_);
  return next_;
}

bool ControlTicker::next(double& now) {
  next_ += period_;
  if (!clock_) {
    if (!node_.waitUntil(next_)) return false;
    now = node_.now();
  } else {
    // Polls as RosNode::waitUntil does, watching the clock at every poll so that a stall is
    // seen within a poll of the timeout; the master is reported meanwhile too.
    while (true) {
      if (RosNode::stopRequested()) return false;
      now = node_.now();
      const bool stalled = watchClock(now);
      if (stalled && !reportMaster(now)) return false;
      if (!stalled && now >= next_) break;
      node_.spinWall(kPoll);
    }
  }
  if (!reportMaster(now)) return false;
  // Behind by more than a tick (a slow machine, a clock jump): drop the missed ticks.
  next_ = std::max(next_, now - period_);
  return true;
}

void stopAll(RosNode& node, const std::vector<RosRoverIO*>& rovers, const DriverParams& params) {
  for (int k = 0; k < params.stopRepeats; ++k) {
    for (RosRoverIO* io : rovers) io->stop();
    node.spinWall(params.stopSpacing);
  }
  node.spinWall(0.1);
}

}  // namespace swarmplan::ros1
