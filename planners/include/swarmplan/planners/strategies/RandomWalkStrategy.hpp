#pragma once
// RandomWalkStrategy ("random-walk"): the reference base code's correlated random walk. Each
// new waypoint is `stepLength` ahead along a heading drawn from N(current heading, headingSigma),
// clipped to stay `wallMargin` inside the field. Units: m, rad.

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/SearchStrategy.hpp"

namespace swarmplan {

struct RandomWalkParams {
  double stepLength = 0.5;      ///< m
  double headingSigma = 0.785;  ///< rad
  double wallMargin = 0.5;      ///< m, waypoints are kept this far inside the walls
  bool siteFidelity = true;     ///< after a drop-off, return to the last pickup site

  void describe(ParameterTable& table, const std::string& prefix);
};

class RandomWalkStrategy final : public SearchStrategy {
 public:
  RandomWalkStrategy(const StrategySetup& setup, const RandomWalkParams& params);
  [[nodiscard]] std::string_view name() const override { return "random-walk"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override;
  void onPickup(const SearchContext& ctx, const Vec2& where) override;
  std::optional<Vec2> resumeTarget(const SearchContext& ctx) override;

 private:
  RandomWalkParams params_;
  const Field* field_;
  Rng rng_;
  std::optional<Vec2> lastPickup_;
};

}  // namespace swarmplan
