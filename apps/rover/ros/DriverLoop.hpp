#pragma once
// The driver loop's shared steps: a fixed control tick on ROS time, and the stop sent to every
// rover when a mode ends (driver.stop_repeats zero commands, driver.stop_spacing apart, with
// callbacks handled in between so that they leave before the node shuts down). The ticker also
// reports the ROS master's comings and goings (MasterWatch): the loop drives on over the live
// connections while the master is away; if re-registering with a master that came back fails,
// next() returns false and failed() says why, and the mode stops every rover and exits 1.
// On simulated time the ticker also bounds its wait in wall time (ClockWatchdog): when ROS time
// has not advanced for driver.clock_timeout s of wall time (/clock stopped), it says so once on
// stderr and sends every rover a zero command every 1 / driver.rate s of wall time until time
// moves again, then ticks on. On wall time it waits as before.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ClockWatchdog.hpp"
#include "DriverParams.hpp"
#include "MasterWatch.hpp"
#include "RosNode.hpp"
#include "RosRoverIO.hpp"

namespace swarmplan::ros1 {

/// Ticks at driver.rate on ROS time; next() waits for the next tick and gives its time.
class ControlTicker {
 public:
  /// `rovers` are the ones stopped while the clock stands still; they must outlive the ticker.
  ControlTicker(RosNode& node, const DriverParams& params, std::vector<RosRoverIO*> rovers);
  /// Waits for the first clock and returns its time; false in `ok` if stopped first.
  double start(bool& ok);
  /// Waits for the next tick; false if a stop was requested first, or the master came back
  /// and the node could not register with it again (failed()). While simulated time stands
  /// still it keeps the rovers stopped and does not return.
  bool next(double& now);
  /// Why next() ended the loop, when it was not a stop request; empty otherwise.
  [[nodiscard]] const std::string& failed() const { return failed_; }

 private:
  /// Prints the master's events; false when the loop must end.
  bool reportMaster(double now);
  /// Watches the clock at ROS time `now`: reports a stall or its end, stops the rovers while
  /// stalled; whether the clock is stalled.
  bool watchClock(double now);

  RosNode& node_;
  double period_;
  double next_ = 0.0;
  std::vector<RosRoverIO*> rovers_;
  std::optional<ClockWatchdog> clock_;  ///< simulated time only
  std::unique_ptr<MasterWatch> master_;
  std::string failed_;
};

void stopAll(RosNode& node, const std::vector<RosRoverIO*>& rovers, const DriverParams& params);

}  // namespace swarmplan::ros1
