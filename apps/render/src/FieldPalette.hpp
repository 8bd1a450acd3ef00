#pragma once
// The colours of a field drawn from above, shared by the run and layout pictures so that both
// read alike: background, sand, walls, rocks, the collection zone and cubes left in the field.
// Internal to swarmplan::render.

#include "swarmplan/render/Canvas.hpp"

namespace swarmplan::palette {

inline const Colour kBackground{1.0, 1.0, 1.0, 1};
inline const Colour kGround{0.95, 0.92, 0.84, 1};
inline const Colour kWall{0.25, 0.25, 0.25, 1};
inline const Colour kRock{0.45, 0.42, 0.40, 1};
inline const Colour kZone{0.70, 0.85, 0.95, 1};
// Darker than rover 0's blue, so that the zone's edge is not taken for a track.
inline const Colour kZoneEdge{0.05, 0.15, 0.35, 1};
inline const Colour kCubeLeft{0.55, 0.30, 0.05, 1};

}  // namespace swarmplan::palette
