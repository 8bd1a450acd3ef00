#pragma once
// The driver loop's shared steps: a fixed control tick on ROS time, and the stop sent to every
// rover when a mode ends (driver.stop_repeats zero commands, driver.stop_spacing apart, with
// callbacks handled in between so that they leave before the node shuts down). The ticker also
// reports the ROS master's comings and goings (MasterWatch): the loop drives on over the live
// connections while the master is away; if re-registering with a master that came back fails,
// next() returns false and failed() says why, and the mode stops every rover and exits 1.

#include <memory>
#include <string>
#include <vector>

#include "DriverParams.hpp"
#include "MasterWatch.hpp"
#include "RosNode.hpp"
#include "RosRoverIO.hpp"

namespace swarmplan::ros1 {

/// Ticks at driver.rate on ROS time; next() waits for the next tick and gives its time.
class ControlTicker {
 public:
  ControlTicker(RosNode& node, const DriverParams& params);
  /// Waits for the first clock and returns its time; false in `ok` if stopped first.
  double start(bool& ok);
  /// Waits for the next tick; false if a stop was requested first, or the master came back
  /// and the node could not register with it again (failed()).
  bool next(double& now);
  /// Why next() ended the loop, when it was not a stop request; empty otherwise.
  [[nodiscard]] const std::string& failed() const { return failed_; }

 private:
  /// Prints the master's events; false when the loop must end.
  bool reportMaster(double now);

  RosNode& node_;
  double period_;
  double next_ = 0.0;
  std::unique_ptr<MasterWatch> master_;
  std::string failed_;
};

void stopAll(RosNode& node, const std::vector<RosRoverIO*>& rovers, const DriverParams& params);

}  // namespace swarmplan::ros1
