#pragma once
// The columns of a ReplayLog's events (docs/FORMATS.md, "Replay data"), shared by replay.bin
// (times in ms) and the run page (times as trace frame indices).

#include <cstdint>
#include <functional>

#include "PageColumns.hpp"
#include "swarmplan/sim/ReplayRecorder.hpp"

namespace swarmplan::viewer {

/// Adds cube0x/y and the cube (c*), counter (k*), map cell (m*) and coverage (v*) columns;
/// each event's time goes through `when`.
void addEventColumns(PageColumns& p, const ReplayLog& log,
                     const std::function<std::int32_t(double)>& when);

}  // namespace swarmplan::viewer
