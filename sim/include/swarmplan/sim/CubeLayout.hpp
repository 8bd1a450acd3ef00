#pragma once
// Cube placement generators of the competition: uniform, clustered, power-law. Positions are
// cube centres in the field frame (m). Deterministic for a given seed.

#include <cstdint>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/scenario/CubeDistribution.hpp"
#include "swarmplan/scenario/WorldParams.hpp"

namespace swarmplan {

struct CubePile {
  Vec2 centre;
  int rows = 1;
  int cols = 1;
  /// Cubes in the pile: rows * cols, or fewer when the last row is only partly filled (a count
  /// that no near-square grid divides); 0 means rows * cols.
  int count = 0;
};

struct CubeLayout {
  std::vector<Vec2> cubes;      ///< cube centres
  std::vector<CubePile> piles;  ///< the piles they were laid in (singles are 1x1 piles)
};

/// Places cubes as SWARMATHON.md describes: uniform draws redrawn on overlap (clearance radii
/// cube, rover start poses, zone), clustered square grids, power-law 1x64 + 4x16 + 16x4 + 64x1;
/// none in the zone, within `wallExclusion` of a wall, or inside/near a rock. Throws InputError
/// when the layout cannot be placed.
[[nodiscard]] CubeLayout placeCubes(const Field& field, CubeDistribution distribution,
                                    const CubeLayoutParams& params,
                                    const std::vector<Pose2>& startPoses, std::uint64_t seed);

}  // namespace swarmplan
