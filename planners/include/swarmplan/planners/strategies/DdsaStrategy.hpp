#pragma once
// DdsaStrategy ("ddsa"): distributed deterministic spiral search (Fricke et al., IROS 2016).
// Each of the N rovers walks its own square spiral out from home; the N spirals are
// interleaved so that together they sweep every ring of one square spiral at `gap` spacing.
//
// Geometry (field frame, metres, relative to the spiral centre c = home estimate latched at
// the first nextWaypoint call): leg j of rover k lies on the line at (Chebyshev) distance
//   d(j) = r0 + (k + floor((j + 3) / 4) * N) * gap,   r0 = zone half side + zoneClearance,
// on the side given by j mod 4 (0 bottom heading +x, 1 right heading +y, 2 top heading -x,
// 3 left heading -y), and runs between its intersections with lines j-1 and j+1: a square
// spiral that steps out by N * gap once per turn, at the bottom-right corner, and starts at
// (-d, -d), d = r0 + k * gap. All sides' legs of all rovers lie on one grid of lines gap apart
// (a rover's own consecutive rings N * gap apart), and legs of different rovers never cross:
// any two of them are at least `gap` apart, corners and the first leg included. Together they
// pass within gap/2 of every point more than r0 + N * gap from the centre in Chebyshev
// distance, and in Euclidean distance too except in the pockets just outside each ring's
// convex corners, where it is up to (2 - sqrt 2) * gap = 0.59 gap (a square ring cannot
// reach round its own corner). Corners are the waypoints; legs longer than `maxLeg` are split
// into equal steps no longer than `maxLeg`.
//
// With a field, each leg is clipped to the part at least `wallMargin` inside the walls (and
// outside any hole the field carries; found by sampling every min(5 cm, gap/4) and bisecting,
// so narrower features are missed); legs with no such part are skipped. A spiral corner
// that was cut away is replaced by its projection onto the field's bounding box shrunk by
// `wallMargin` (when that point is allowed), so between clipped pieces the rover follows the
// walls' inside; joins are also split into `maxLeg` steps. For an axis-aligned rectangular
// field every step stays inside and axis-aligned; for other convex fields a join may be a
// straight chord (still inside); for non-convex fields or fields with holes a join can cross
// forbidden ground and the behaviour controller's obstacle avoidance has to handle it. Joins
// of different rovers along a wall may coincide; the non-overlap property is about legs.
// The strategy reports `finished` once four consecutive legs (one per side, so the whole rest
// of the spiral) lie beyond the field's bounding box shrunk by `wallMargin`. Without a field
// the spiral never finishes.
//
// After a drop-off, resumeTarget() is the last waypoint the rover was heading for, and
// nextWaypoint() then continues the spiral from there. Deterministic: no randomness.
// Not thread-safe (one instance per rover).

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "swarmplan/planners/strategies/SearchStrategy.hpp"

namespace swarmplan {

struct DdsaParams {
  double gap = 0.41;            ///< m, spacing between neighbouring rings of the joint spiral
  double zoneClearance = 0.25;  ///< m, from the collection zone's edge to the first ring
  double maxLeg = 2.0;          ///< m, legs are split into steps no longer than this
  double wallMargin = 0.5;      ///< m, spiral legs are clipped to stay this far inside the walls

  void describe(ParameterTable& table, const std::string& prefix);
};

class DdsaStrategy final : public SearchStrategy {
 public:
  DdsaStrategy(const StrategySetup& setup, const DdsaParams& params);
  [[nodiscard]] std::string_view name() const override { return "ddsa"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override;
  std::optional<Vec2> resumeTarget(const SearchContext& ctx) override;

  /// Leg j of this rover's unclipped spiral, relative to the spiral centre (for tests).
  struct Leg {
    Vec2 from;
    Vec2 to;
  };
  [[nodiscard]] Leg leg(std::int64_t j) const;

 private:
  [[nodiscard]] double lineDistance(std::int64_t j) const;
  [[nodiscard]] bool allowed(const Vec2& p) const;
  [[nodiscard]] bool legBeyondField(std::int64_t j) const;
  [[nodiscard]] Vec2 clampInside(const Vec2& p) const;
  void queueLeg(std::int64_t j);
  void push(const Vec2& p);

  DdsaParams params_;
  const Field* field_;
  int index_;      ///< k in 0..N-1
  int swarmSize_;  ///< N
  double firstRing_;
  std::optional<Vec2> centre_;
  std::int64_t nextLeg_ = 0;
  std::deque<Vec2> pending_;
  std::vector<Vec2> detour_;  ///< clamped corners cut away since the last queued point
  std::optional<Vec2> target_;
  bool finished_ = false;
};

}  // namespace swarmplan
