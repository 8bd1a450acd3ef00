#pragma once
// TraceRecorder: a WorldObserver that writes trace.csv (docs/SIMULATOR.md): the header
// `t,rover,x,y,yaw,state,carrying,collected`, then one row per rover every `interval` seconds
// of simulated time (0: every tick), true poses in the field frame (m, rad). Numbers have
// fixed decimals (t: 3, x, y, yaw: 4), so the same run gives a byte-identical trace. Call
// record() once before the first tick for the t = 0 rows. Not thread-safe.

#include <string>

#include "swarmplan/sim/World.hpp"

namespace swarmplan {

class TraceRecorder final : public WorldObserver {
 public:
  explicit TraceRecorder(double interval);

  void afterTick(const World& world) override;
  /// Appends the rows for the world's current time, whether or not a sample is due.
  void record(const World& world);

  [[nodiscard]] const std::string& csv() const { return csv_; }
  /// Moves the text out (the recorder is empty afterwards).
  [[nodiscard]] std::string take();

 private:
  double interval_;
  long samples_ = 0;  ///< rows are due at samples_ * interval_
  std::string csv_;
};

}  // namespace swarmplan
