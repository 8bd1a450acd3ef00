#pragma once
// SonarModel: the rover's three ultrasonic range finders (left, centre, right; aims at
// +sideAngle, 0, -sideAngle from the heading, each a cone of +-halfCone from an apex
// mountOffset ahead of the centre). A reading is, per cone, the distance from the apex to the
// nearest wall or rock edge or other rover's contact disc inside the cone, plus Gaussian noise,
// clamped to [minRange, maxRange]; maxRange when nothing is in range. Field frame, metres,
// radians. The cone geometry relative to the heading is computed once; a reading costs one
// query of the edges near the cones and, among more than 32 rovers, a nearest-first scan of the
// rover bins that stops as soon as no farther rover can change a reading, over the cells that
// hold a rover (among fewer, a look at every rover: the same minima). Not thread-safe (scratch
// buffers).

#include <array>
#include <vector>

#include "../PointBins.hpp"
#include "../StaticEdgeGrid.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan::detail {

class SonarModel {
 public:
  SonarModel() = default;
  /// `roverRadius`: the contact disc other rovers are seen as (m).
  SonarModel(const SonarParams& params, double roverRadius);

  [[nodiscard]] const SonarParams& params() const { return params_; }
  /// How far from a rover's centre a reading's edge query reaches (m): what the edge grid must
  /// be prepared for (StaticEdgeGrid::prepareReach).
  [[nodiscard]] double queryReach() const;

  /// The readings of rover `self` at (position, unit heading), among the rovers binned in
  /// `rovers` (current positions), stamped `stamp`; noise drawn from `rng` (one draw per cone
  /// that sees something, in cone order).
  void read(int self, const Vec2& position, const Vec2& heading, StaticEdgeGrid& edges,
            const PointBins& rovers, Rng& rng, SimTime stamp, SonarReadings& out);

 private:
  /// Up to this many rovers in all, a reading looks at every one instead of scanning the bins'
  /// cells nearest first: fewer instructions than the cells' set-up, the same minima.
  static constexpr std::size_t kScanEveryRover = 32;

  /// Noise and clamping of the per-cone minima `best` into `out`.
  void writeReadings(const double (&best)[3], Rng& rng, SimTime stamp, SonarReadings& out) const;

  SonarParams params_;
  double roverRadius_ = 0.0;
  // Sonar geometry relative to the heading (cos, sin pairs), fixed for a run.
  double dirs_[3][4] = {};  ///< per cone: left ray (cos, sin), right ray (cos, sin)
  std::array<std::array<double, 2>, 9> arc_{};  ///< samples along the outer arc
  double arcPad_ = 0.0;                         ///< sagitta between arc samples
  double aims_[3][2] = {};                      ///< per cone: aim (cos, sin)
  /// cos(sideAngle + halfCone), of the wedge's half-angle
  double wedgeCos_ = 1.0;

  // Scratch reused by every reading (grown once, then no allocation).
  struct Cell {
    double dist;  ///< from the sonar apex to the cell
    int cx, cy;
  };
  std::vector<Cell> cells_;
  /// Per column (x) or row (y) of a query: the terms of its cells' tests.
  struct Axis {
    double centre;  ///< cell centre minus the apex along this axis
    double square;  ///< max(|centre| - halfCell, 0)^2
    double right;   ///< this axis's product in cross(wedgeRight, centre)
    double left;    ///< this axis's product in cross(centre, wedgeLeft)
    bool border;    ///< a border column or row of the grid
  };
  std::vector<Axis> columns_, rows_;
};

}  // namespace swarmplan::detail
