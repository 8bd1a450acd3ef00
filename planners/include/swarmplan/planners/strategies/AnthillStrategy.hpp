#pragma once
// AnthillStrategy ("anthill"): the stochastic anthill search of the seed report (§III-C). Each
// waypoint is
//   next = position + step * normalise(wh * v1 + wd * v2 + wo * v3)
// with, for the rover at `position` (estimate) with heading theta, home estimate c, p = position -
// c:
//   v1 = (cos(theta + u1), sin(theta + u2)),  u1, u2 ~ U(-jitter, jitter) drawn independently;
//   v2 = the normalised descent direction -grad U / |grad U| of the potential
//        U(q) = sum_i peak / ((q - s_i).x^2 + (q - s_i).y^2 + 1) over the search points s_i
//        within `radius` of the rover (v2 = 0 when there are none or the gradient vanishes);
//   v3 = (p / |p|) * sqrt(n) / |p|, n = the number of visited points within `radius`
//        (v3 = 0 at the centre itself).
// The report's numbers are the defaults: step 0.6096 m, jitter 15 deg, radius 1.5 m, weights 1.
// The potential's peak (0.6096 m in the report) scales U but not its normalised gradient, so it
// has no effect on a waypoint and is not a parameter.
//
// The search points are the swarm's visited points and, when `obstacles_repel` is set, its
// obstacle points: the report has a rover that meets an obstacle broadcast that point "as a
// parameter to the search so that the other rovers exclude it"; here it joins the potential (the
// rovers tend away from it) and no waypoint is chosen whose leg passes within
// `obstacle_clearance` of an obstacle point. They come from SearchContext::map (the shared map,
// fed over the Bus); a run without a shared map falls back on the rover's own visited and
// obstacle points. Each waypoint request announces the rover's position as a Visited point.
// hearsTeam() is true, so that the behaviour hears the other rovers' poses and does not report
// them as obstacles (the report's "a rover tells rovers from other obstacles by the broadcast
// positions").
//
// Walls (the report says nothing): a waypoint that is not `wall_margin` inside the known field, or
// whose leg passes an obstacle point, is redrawn with a new jitter up to kMaxRedraws times; then
// the formula is tried with theta pointing home (the rover turns back); then the rover steps
// towards home. Never finished. Units: m, rad, field frame. Not thread-safe (one instance per
// rover, owns its random stream).

#include <span>
#include <vector>

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/SearchStrategy.hpp"

namespace swarmplan {

struct AnthillParams {
  double step = 0.6096;                ///< m, distance of each new waypoint
  double jitter = 15.0 * kPi / 180.0;  ///< rad, u1, u2 ~ U(-jitter, jitter)
  double radius = 1.5;                 ///< m, search points within this count
  double headingWeight = 1.0;          ///< wh, weight of v1
  double descentWeight = 1.0;          ///< wd, weight of v2
  double outwardWeight = 1.0;          ///< wo, weight of v3
  bool obstaclesRepel = true;          ///< obstacle points join the potential
  double obstacleClearance = 0.3;      ///< m, legs keep this far from obstacle points
  double wallMargin = 0.5;             ///< m, waypoints stay this far inside the walls

  void describe(ParameterTable& table, const std::string& prefix);
};

/// The three vectors of one anthill waypoint and their result (for tests and pictures).
struct AnthillStep {
  Vec2 heading{0.0, 0.0};  ///< v1
  Vec2 descent{0.0, 0.0};  ///< v2 (unit or zero)
  Vec2 outward{0.0, 0.0};  ///< v3
  int visitedNearby = 0;   ///< n
  Vec2 waypoint{0.0, 0.0};
};

/// The report's formula, a pure function. `visited` and `obstacles` may hold points beyond
/// `radius` (they are ignored); obstacles join the potential only when params.obstaclesRepel.
/// When the weighted sum vanishes the waypoint is `step` along v1 (or along +x if v1 is zero too).
[[nodiscard]] AnthillStep anthillWaypoint(const Vec2& position, double heading, const Vec2& centre,
                                          std::span<const Vec2> visited,
                                          std::span<const Vec2> obstacles, double u1, double u2,
                                          const AnthillParams& params);

class AnthillStrategy final : public SearchStrategy {
 public:
  /// Draws of the jitter before turning back towards home.
  static constexpr int kMaxRedraws = 16;

  /// Throws InputError unless step > 0, radius > 0 and the weights are not all zero.
  AnthillStrategy(const StrategySetup& setup, const AnthillParams& params);
  [[nodiscard]] std::string_view name() const override { return "anthill"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override;
  void onObstacle(const SearchContext& ctx, const Vec2& where) override;
  [[nodiscard]] bool hearsTeam() const override { return true; }
  void takeAnnouncements(std::vector<TeamEvent>& out) override;

 private:
  [[nodiscard]] bool allowed(const Vec2& from, const Vec2& to, const SharedMapView* map,
                             std::span<const Vec2> obstacles) const;

  AnthillParams params_;
  const Field* field_;
  Rng rng_;
  std::vector<TeamEvent> outbox_;
  // The rover's own points, used only when the run has no shared map.
  std::vector<Vec2> ownVisited_;
  std::vector<Vec2> ownObstacles_;
  // Scratch buffers reused between calls.
  std::vector<Vec2> visited_;
  std::vector<Vec2> obstacles_;
};

}  // namespace swarmplan
