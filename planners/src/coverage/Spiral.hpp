#pragma once
// Internal to planners/src/coverage. Spiral coverage: rings at depth max(inset, swath/2) +
// k*swath (straight-skeleton offsets of the part: the first ring's swath reaches the wall when
// the inset allows), visited outermost first and joined ring to ring. When a ring splits, each
// resulting component is spiralled on its own (depth-first, nearest component first); a
// component whose next ring vanishes gets one last ring half a swath deeper if there is room;
// an inset piece too thin for any ring is traversed along its own boundary. Holes' rings are
// traversed at every depth. Closing passes reach what mitred rings leave: into sharp ring
// corners (to the mitre half a swath out or in), out to the inset region's sharp corners from
// the outermost rings, and along the ring half a swath deeper where the next ring pinches off
// (necks). Every pass stays inside the inset region. Metres, field frame. Pure.

#include <optional>
#include <vector>

#include "InsetSkeleton.hpp"

namespace swarmplan::coverage {

/// Inward spiral (outward = its reverse). `skeleton` is the part's; `inset` its offset by
/// `insetDistance`; links leave `inset` only through `transit` when they must.
[[nodiscard]] std::vector<Vec2> planSpiral(const InsetSkeleton& skeleton, double insetDistance,
                                           const std::vector<PolygonWithHoles>& inset,
                                           const std::vector<PolygonWithHoles>& transit,
                                           double swathWidth, std::optional<Vec2> start,
                                           double tolerance, bool outward);

}  // namespace swarmplan::coverage
