#include "DriverLoop.hpp"

#include <algorithm>
#include <iostream>

namespace swarmplan::ros1 {

ControlTicker::ControlTicker(RosNode& node, const DriverParams& params)
    : node_(node),
      period_(1.0 / params.rate),
      master_(std::make_unique<MasterWatch>(params.masterCheckPeriod)) {}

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
  return next_;
}

bool ControlTicker::next(double& now) {
  next_ += period_;
  if (!node_.waitUntil(next_)) return false;
  now = node_.now();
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
