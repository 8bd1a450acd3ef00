#pragma once
// The viewer's pages (docs/VIEWER.md): one self-contained HTML file each, with the viewer's
// script and style (apps/viewer/web/, embedded at build time) and the data inline, so that it
// opens from file:// with no network access at all (its Content-Security-Policy forbids any).
// Pure functions of their inputs.

#include <string>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/planners/plan/Plan.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/sim/ReplayRecorder.hpp"

namespace swarmplan::viewer {

struct RunPageInput {
  std::string title;
  std::string summaryJson;                ///< summary.json's text
  std::string traceCsv;                   ///< trace.csv's text
  std::string traceSource = "trace.csv";  ///< for error messages
  const Field* field = nullptr;
  /// The world's numbers the page draws with (body, camera, sonar, cube size).
  WorldParams world;
  const ReplayLog* replay = nullptr;  ///< null: rovers and score only
};

/// InputError for a trace that does not parse or is truncated, or a summary that is not JSON.
[[nodiscard]] std::string runPage(const RunPageInput& input);
[[nodiscard]] std::string planPage(const Plan& plan, const std::string& title);
/// `summaryJson`: a sweep's summary.json; InputError naming `source` when it is not one.
[[nodiscard]] std::string sweepPage(const std::string& summaryJson, const std::string& title,
                                    const std::string& source);

}  // namespace swarmplan::viewer
