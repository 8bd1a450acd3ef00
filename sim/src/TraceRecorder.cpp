#include "swarmplan/sim/TraceRecorder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "swarmplan/maps/FixedFormat.hpp"

namespace swarmplan {

namespace {
constexpr const char* kHeader = "t,rover,x,y,yaw,state,carrying,collected\n";
}

TraceRecorder::TraceRecorder(double interval) : interval_(interval < 0.0 ? 0.0 : interval) {
  csv_ = kHeader;
}

void TraceRecorder::afterTick(const World& world) {
  const double t = world.now().seconds;
  if (interval_ > 0.0 && t + 1e-9 < static_cast<double>(samples_) * interval_) return;
  record(world);
}

void TraceRecorder::record(const World& world) {
  const double t = world.now().seconds;
  const int collected = world.collected();
  const auto& rovers = world.rovers();
  // "%.4f" of -0.00001 prints "-0.0000": values that round to zero print as zero.
  auto clean = [](double v) { return (v > -5e-5 && v < 5e-5) ? 0.0 : v; };
  // writeFixed prints as printf's "%.*f" does in the C locale (the same digits, correctly
  // rounded), without the format parsing and locale of snprintf, and without the general
  // algorithm std::to_chars runs for a precision.
  // The room for a separator after the number stays out of its bound.
  auto fixed = [](char* at, char* end, double v, int precision) {
    return writeFixed(at, end - 1, v, precision);
  };
  // Finite values under 1e12 fit the buffers; anything else (never in a field) goes through
  // snprintf as before, truncation included.
  auto plain = [](double v) { return std::abs(v) < 1e12; };
  char numbers[160];
  char line[192];
  char* const end = line + sizeof line;
  char time[48];
  char* const timeEnd = plain(t) ? fixed(time, time + sizeof time, t, 3) : time;
  char tail[32];
  tail[0] = ',';
  char* const tailEnd = std::to_chars(tail + 1, tail + sizeof tail - 1, collected).ptr;
  *tailEnd = '\n';
  const std::size_t tailLength = static_cast<std::size_t>(tailEnd + 1 - tail);
  for (int i = 0; i < static_cast<int>(rovers.size()); ++i) {
    const RoverTruth& r = rovers[static_cast<std::size_t>(i)];
    const double x = clean(r.pose.position.x()), y = clean(r.pose.position.y());
    const double yaw = clean(r.pose.yaw);
    if (!(plain(t) && plain(x) && plain(y) && plain(yaw))) {
      std::snprintf(numbers, sizeof numbers, "%.3f,%d,%.4f,%.4f,%.4f,", t, i, x, y, yaw);
      csv_ += numbers;
    } else {
      char* at = std::copy(time, timeEnd, line);
      *at++ = ',';
      at = std::to_chars(at, end - 1, i).ptr;
      *at++ = ',';
      at = fixed(at, end, x, 4);
      *at++ = ',';
      at = fixed(at, end, y, 4);
      *at++ = ',';
      at = fixed(at, end, yaw, 4);
      *at++ = ',';
      csv_.append(line, static_cast<std::size_t>(at - line));
    }
    if (r.stopped) {
      csv_ += "stopped";
    } else {
      csv_ += world.controller(RoverId{i}).stateName();
    }
    csv_ += r.carriedCube >= 0 ? ",1" : ",0";
    csv_.append(tail, tailLength);
  }
  // The next sample on the interval's grid (k * interval), so rows never drift.
  if (interval_ > 0.0)
    while (static_cast<double>(samples_) * interval_ <= t + 1e-9) ++samples_;
}

std::string TraceRecorder::take() {
  std::string out = std::move(csv_);
  csv_.clear();
  return out;
}

}  // namespace swarmplan
