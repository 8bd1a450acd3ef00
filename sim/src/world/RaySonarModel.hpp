#pragma once
// RaySonarModel: the three front sonars as Gazebo's ray sensors (SonarParams::rays > 0). Each
// sonar sits `mountOffset` ahead of the rover centre and `sideOffset` to its side (the centre
// one on the axis), aimed at +sideAngle, 0, -sideAngle; it casts `rays` rays spread evenly over
// +-raySpread around its aim, and reads the nearest wall, rock or other rover's disc on any of
// them, plus N(0, noiseSigma), clamped to [minRange, maxRange]; nothing on any ray reads
// maxRange. Cubes are never seen (they are below the rays). Order: left, centre, right.
// Field frame, metres, radians. Not thread-safe.

#include <array>
#include <vector>

#include "../PointBins.hpp"
#include "../StaticEdgeGrid.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan::detail {

class RaySonarModel {
 public:
  RaySonarModel() = default;
  RaySonarModel(const SonarParams& params, double roverRadius);

  /// As SonarModel::read: the readings of rover `self` at (position, unit heading), among the
  /// rovers binned in `rovers`, noise from `rng` (one draw per sonar that sees something).
  void read(int self, const Vec2& position, const Vec2& heading, StaticEdgeGrid& edges,
            const PointBins& rovers, Rng& rng, SimTime stamp, SonarReadings& out) const;

 private:
  SonarParams params_;
  double roverRadius_ = 0.0;
  /// Per sonar, each ray's direction relative to the heading.
  std::array<std::vector<Vec2>, 3> rays_;
};

}  // namespace swarmplan::detail
