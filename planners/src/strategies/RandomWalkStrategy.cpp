#include "swarmplan/planners/strategies/RandomWalkStrategy.hpp"

#include <cmath>

namespace swarmplan {

void RandomWalkParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "step_length", &stepLength, "m", "length of one walk step", 1e-3, 1e3);
  t.add(p + "heading_sigma", &headingSigma, "rad", "std. deviation of the heading change", 0, 10);
  t.add(p + "wall_margin", &wallMargin, "m", "waypoints stay this far inside the walls", 0, 1e3);
  t.add(p + "site_fidelity", &siteFidelity, "return to the last pickup site after a drop-off");
}

RandomWalkStrategy::RandomWalkStrategy(const StrategySetup& setup, const RandomWalkParams& params)
    : params_(params),
      field_(setup.field),
      rng_(setup.seed, RngCategory::Strategy, static_cast<std::uint64_t>(setup.id.value)) {}

SearchProposal RandomWalkStrategy::nextWaypoint(const SearchContext& ctx) {
  const Vec2 from = ctx.pose.position;
  for (int attempt = 0; attempt < 32; ++attempt) {
    const double heading = rng_.normal(ctx.pose.yaw, params_.headingSigma);
    const Vec2 to = from + params_.stepLength * Vec2(std::cos(heading), std::sin(heading));
    if (field_ == nullptr || (field_->contains(to) && field_->clearance(to) >= params_.wallMargin))
      return {to, false};
  }
  // Boxed in near a wall: head back towards home.
  const Vec2 towardHome = ctx.home - from;
  const double n = towardHome.norm();
  if (n < 1e-9) return {from, false};
  return {from + std::min(n, params_.stepLength) * towardHome / n, false};
}

void RandomWalkStrategy::onPickup(const SearchContext& /*ctx*/, const Vec2& where) {
  lastPickup_ = where;
}

std::optional<Vec2> RandomWalkStrategy::resumeTarget(const SearchContext& /*ctx*/) {
  if (!params_.siteFidelity) return std::nullopt;
  return lastPickup_;
}

}  // namespace swarmplan
