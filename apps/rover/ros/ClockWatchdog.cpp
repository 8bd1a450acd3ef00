#include "ClockWatchdog.hpp"

namespace swarmplan::ros1 {

ClockWatchdog::ClockWatchdog(double timeout, double stopPeriod)
    : timeout_(timeout), stopPeriod_(stopPeriod) {}

ClockWatchdog::Change ClockWatchdog::observe(double wall, double ros) {
  if (!latestRos_ || ros > *latestRos_) {
    const bool first = !latestRos_;
    latestRos_ = ros;
    lastAdvanceWall_ = wall;
    if (first || !stalled_) return Change::None;
    stalled_ = false;
    lastStopWall_.reset();
    return Change::Resumed;
  }
  if (stalled_ || wall - lastAdvanceWall_ < timeout_) return Change::None;
  stalled_ = true;
  return Change::Stalled;
}

double ClockWatchdog::sinceAdvance(double wall) const {
  return wall - lastAdvanceWall_;
}

bool ClockWatchdog::stopDue(double wall) {
  if (!stalled_ || (lastStopWall_ && wall - *lastStopWall_ < stopPeriod_)) return false;
  lastStopWall_ = wall;
  return true;
}

}  // namespace swarmplan::ros1
