#pragma once
// ContactSolver: after a tick's integration, separates rovers that overlap each other (each
// takes half the push; a stopped rover is immovable) and pushes them out of walls and rocks,
// in up to a few iterations; walls and rocks have the last word (a rover that cannot be
// cleared goes back to its position at the tick's start, which was clear). Counts each contact
// by kind (rover-tick pairs with a wall or a rock, rover-rover pairs per tick). Rovers are
// discs of `contactRadius`; field frame, metres. Candidate pairs come from a grid of current
// positions, in the order of a scan of the tick's rover bins. Not thread-safe.

#include <utility>
#include <vector>

#include "../PointBins.hpp"
#include "../UniformGrid.hpp"
#include "StaticObstacles.hpp"
#include "swarmplan/sim/WorldState.hpp"

namespace swarmplan::detail {

class ContactSolver {
 public:
  ContactSolver() = default;
  /// For `rovers` rovers inside `box` (the field's box, padded).
  /// Up to `testEveryPairUpTo` rovers, each rover's contact candidates come from testing every
  /// later rover; beyond, from a grid's lists (the same candidates, cheaper in a crowd).
  ContactSolver(const Box2& box, double contactRadius, int rovers, int testEveryPairUpTo = 32);

  [[nodiscard]] double contactRadius() const { return radius_; }
  [[nodiscard]] const ContactCounts& counts() const { return counts_; }

  /// Resolves the contacts of the rovers' current poses in `truth`; `previous` holds their
  /// poses at the tick's start, and `bins` the rovers binned at the tick's start.
  void resolve(std::vector<RoverTruth>& truth, const std::vector<Pose2>& previous,
               const PointBins& bins, StaticObstacles& statics);

 private:
  /// The candidates of each rover i (the rovers j > i nearer than sqrt(near2)) from the grid's
  /// 3 x 3 cells around it, handed to keep(i, position) in found_.
  template <class Keep>
  void findPairsInGrid(const std::vector<RoverTruth>& truth, const PointBins& bins, double near2,
                       Keep& keep);
  /// Pushes the pairs apart, then walls and rocks, and counts the contacts.
  void resolvePairs(std::vector<RoverTruth>& truth, const std::vector<Pose2>& previous,
                    StaticObstacles& statics);

  double radius_ = 0.0;
  int testEveryPairUpTo_ = 32;
  ContactCounts counts_;
  // Contact candidates: rovers by current position in cells of at least the candidate distance,
  // as per-cell lists (head per cell, next per rover), emptied again after each use.
  UniformGrid grid_;
  std::vector<int> head_, next_, cell_, column_, row_;
  std::vector<std::pair<int, int>> found_;  ///< (bin cell, j) for one rover
  std::vector<std::pair<int, int>> pairs_;
  std::vector<std::uint8_t> touchedWall_, touchedRock_;
};

}  // namespace swarmplan::detail
