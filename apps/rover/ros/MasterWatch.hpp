#pragma once
// MasterWatch: notices the ROS master going away and coming back, and then registers the
// node's topics with it again. roscpp itself does neither: the topic connections between
// nodes are peer to peer and outlive the master, but a restarted master knows no node until
// it registers, so that without this no node started afterwards would find the driver's
// publishers or subscriptions (docs/ROVER_DRIVER.md, "Safety").
// - A thread asks the master for its pid every `period` seconds of wall time, on a socket of
//   its own that waits at most `timeout` seconds (roscpp's master calls wait for ever on a
//   master that holds the connection without answering: a stopped process, a dropped link);
//   no answer in time is "lost", an answer after that or a new pid (a restart between two
//   checks) is "back", and the node's publishers and subscriptions are registered again (with
//   roscpp's calls, made only once the master answers again).
// - Re-registering a subscription keeps its live connections: roscpp drops every publisher a
//   publisherUpdate omits, so the node is told the restarted master's publishers together with
//   those it is connected to already.
// - What the loop sees: takeEvents(), from its own thread. Part of the ROS layer (C++17).
// Thread safety: takeEvents() may be called from any one thread; the rest is internal.

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace swarmplan::ros1 {

struct MasterEvent {
  enum class Kind { Lost, Back, ReregisterFailed };
  Kind kind = Kind::Lost;
  std::string detail;  ///< one line: what was re-registered, or why that failed
};

class MasterWatch {
 public:
  /// Starts watching the master of the running node (RosNode) every `period` s of wall time;
  /// a check the master has not answered within `timeout` s is "lost".
  MasterWatch(double period, double timeout);
  ~MasterWatch();
  MasterWatch(const MasterWatch&) = delete;
  MasterWatch& operator=(const MasterWatch&) = delete;

  /// The events since the last call, oldest first.
  [[nodiscard]] std::vector<MasterEvent> takeEvents();

 private:
  void run();
  void push(MasterEvent e);

  double period_;
  double timeout_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::vector<MasterEvent> events_;
  std::thread thread_;
};

}  // namespace swarmplan::ros1
