#pragma once
// The run page of a run folder's contents, shared by `swarmplan sim --replay` and
// `swarmplan view --run`: the title and the world's numbers come from summary.json.

#include <string>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/sim/ReplayRecorder.hpp"

namespace swarmplan::cli {

/// InputError for a summary.json that is not a run's, a trace.csv that does not parse or is
/// truncated (it ends before the run's sim_seconds by more than a trace interval).
[[nodiscard]] std::string runReplayPage(const std::string& summaryJson, const std::string& traceCsv,
                                        const std::string& traceSource, const Field& field,
                                        const ReplayLog* replay);

}  // namespace swarmplan::cli
