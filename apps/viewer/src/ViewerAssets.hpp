#pragma once
// The viewer's web files (apps/viewer/web/), embedded at build time by cmake/EmbedViewer.cmake.

#include <string_view>

namespace swarmplan::viewer {

/// The text of web file `name` (e.g. "run.js"); std::logic_error for an unknown name.
[[nodiscard]] std::string_view viewerAsset(std::string_view name);

}  // namespace swarmplan::viewer
