#pragma once
// ClockWatchdog: notices ROS time standing still while the wall clock runs on (under
// /use_sim_time, a /clock that stops arriving: a dropped connection, a hung simulator), so that
// the driver can stop every rover instead of waiting for the next tick for ever
// (docs/ROVER_DRIVER.md, "Safety"). Fed pairs of times, it reads no clock itself:
// - ROS time "advances" when it exceeds the latest ROS time observed (a clock that jumps back
//   advances again only once it passes where it was: the driver's next tick is there too);
// - the clock is stalled once it has not advanced for `timeout` s of wall time; while it is,
//   stopDue() says when to send the rovers their next zero command: at the stall, then every
//   `stopPeriod` s of wall time;
// - the first observation only sets the origin.
// Wall times in seconds from any fixed origin (a steady clock), ROS times in seconds. Not
// thread-safe.

#include <optional>

namespace swarmplan::ros1 {

class ClockWatchdog {
 public:
  enum class Change { None, Stalled, Resumed };

  /// `timeout` and `stopPeriod` in seconds of wall time, both > 0.
  ClockWatchdog(double timeout, double stopPeriod);

  /// ROS time was `ros` at wall time `wall` (wall times non-decreasing); what changed.
  Change observe(double wall, double ros);
  [[nodiscard]] bool stalled() const { return stalled_; }
  /// Wall seconds at `wall` since ROS time last advanced.
  [[nodiscard]] double sinceAdvance(double wall) const;
  /// Wall time by which ROS time must advance again not to count as stalled.
  [[nodiscard]] double deadline() const { return lastAdvanceWall_ + timeout_; }
  /// While stalled: whether the rovers are due a zero command at `wall`; counts it as sent.
  bool stopDue(double wall);

 private:
  double timeout_;
  double stopPeriod_;
  std::optional<double> latestRos_;
  double lastAdvanceWall_ = 0.0;
  bool stalled_ = false;
  std::optional<double> lastStopWall_;
};

}  // namespace swarmplan::ros1
