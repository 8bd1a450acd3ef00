#pragma once
// The Swarmathon arena: a walled square with the collection zone at its centre, optional rocks
// placed by seed, and the rules' start poses. Every number is a parameter with the rules' value
// as its default (../shared/spec/SWARMATHON.md); presets name whole scenarios.

#include <cstdint>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan {

struct StartPoseParams {
  double axisRadius = 1.308;      ///< m, N/E/S/W rovers' distance from the centre
  double diagonalOffset = 1.072;  ///< m, |x| = |y| of the diagonal rovers
  double ringSpacing = 0.8;  ///< m, extra rings for more than 8 rovers, and the spacing on them

  void describe(ParameterTable& table, const std::string& prefix);
};

struct ArenaParams {
  double side = 15.0;               ///< m, wall-to-wall length of the square
  double zoneSide = 1.0;            ///< m, collection zone side
  int rocks = 0;                    ///< number of rocks placed by seed
  double rockMinDiameter = 0.3;     ///< m
  double rockMaxDiameter = 0.5;     ///< m
  int rockSides = 12;               ///< vertices of the polygon approximating a rock
  double rockWallClearance = 0.5;   ///< m, free gap between a rock and a wall
  double rockZoneClearance = 0.5;   ///< m, free gap between a rock and the zone
  double rockStartClearance = 0.6;  ///< m, free gap between a rock and a start pose
  double rockRockClearance = 0.5;   ///< m, free gap between two rocks
  int startPoseCount = 8;           ///< start poses kept clear of rocks (the rover count)
  StartPoseParams start;

  void describe(ParameterTable& table, const std::string& prefix);
};

/// A named scenario preset: an arena, a swarm size and a round length.
struct ArenaPreset {
  std::string name;
  std::string description;
  ArenaParams arena;
  int rovers = 3;
  double minutes = 30.0;
};

/// The presets: swarmathon-prelim, swarmathon-final, swarmathon-prelim-rocks.
[[nodiscard]] const std::vector<ArenaPreset>& arenaPresets();
/// Throws UnknownNameError listing the valid names.
[[nodiscard]] const ArenaPreset& arenaPreset(const std::string& name);

/// Start poses of the rules for n rovers, facing the centre: W, E, N, S (1.308 m), then the
/// diagonals (+-1.072, +-1.072), then further rings ringSpacing apart.
[[nodiscard]] std::vector<Pose2> swarmathonStartPoses(int n, const StartPoseParams& params = {});

/// Builds the arena field; rocks (holes) are placed from `seed` and keep the clearances.
/// Throws InputError when the parameters are impossible (e.g. rocks that cannot be placed).
[[nodiscard]] Field buildArena(const ArenaParams& params, std::uint64_t seed,
                               const std::string& name = "arena");

}  // namespace swarmplan
