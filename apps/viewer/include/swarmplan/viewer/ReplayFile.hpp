#pragma once
// replay.bin: what `swarmplan sim --replay` keeps of a ReplayLog beside trace.csv, so that
// `swarmplan view --run DIR` can make the page again (docs/VIEWER.md). Times are kept in
// milliseconds and positions in centimetres (the page's precision); the file is the viewer's
// column container, zlib-compressed.

#include <string>

#include "swarmplan/sim/ReplayRecorder.hpp"

namespace swarmplan::viewer {

[[nodiscard]] std::string encodeReplay(const ReplayLog& log);
/// InputError naming `source` for a file that is not a whole replay.bin.
[[nodiscard]] ReplayLog decodeReplay(const std::string& bytes, const std::string& source);

}  // namespace swarmplan::viewer
