#include "swarmplan/planners/strategies/SmssStrategy.hpp"

#include <algorithm>
#include <cmath>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

void SmssParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "inner_radius", &innerRadius, "m",
        "zone 1 (switch to outward) is closer to home than this", 0, 1e3);
  t.add(p + "outer_radius", &outerRadius, "m",
        "zone 3 (switch to inward) is farther from home than this", 0, 1e3);
  t.add(p + "max_step", &maxStep, "m", "waypoint distance is uniform in [0, max_step)", 1e-3, 1e3);
  t.add(p + "wall_margin", &wallMargin, "m", "waypoints stay this far inside the walls", 0, 1e3);
  t.add(p + "site_fidelity", &siteFidelity, "return to the last pickup site after a drop-off");
}

SmssStrategy::SmssStrategy(const StrategySetup& setup, const SmssParams& params)
    : params_(params),
      field_(setup.field),
      rng_(setup.seed, RngCategory::Strategy, static_cast<std::uint64_t>(setup.id.value)) {
  if (!(params_.innerRadius >= 0.0 && params_.innerRadius < params_.outerRadius))
    throw InputError("smss: inner_radius must be in [0, outer_radius), got inner_radius " +
                     std::to_string(params_.innerRadius) + ", outer_radius " +
                     std::to_string(params_.outerRadius));
  if (!(params_.maxStep > 0.0))
    throw InputError("smss: max_step must be positive, got " + std::to_string(params_.maxStep));
}

SmssStrategy::Mode SmssStrategy::modeAt(double r, Mode held) const {
  if (r < params_.innerRadius) return Mode::Outward;
  if (r > params_.outerRadius) return Mode::Inward;
  return held;
}

bool SmssStrategy::valid(const Vec2& p) const {
  return field_ == nullptr || (field_->contains(p) && field_->clearance(p) >= params_.wallMargin);
}

SearchProposal SmssStrategy::nextWaypoint(const SearchContext& ctx) {
  const Vec2 from = ctx.pose.position;
  const Vec2 fromHome = from - ctx.home;
  const double r = fromHome.norm();
  mode_ = modeAt(r, mode_);
  // At home itself "away" has no direction; the rover's heading stands in for it.
  const double awayAngle = r > 1e-9 ? std::atan2(fromHome.y(), fromHome.x()) : ctx.pose.yaw;
  const double centre = mode_ == Mode::Outward ? awayAngle : awayAngle + kPi;
  for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
    const double heading = centre + rng_.uniform(-0.5 * kPi, 0.5 * kPi);
    const double dist = rng_.uniform(0.0, params_.maxStep);
    const Vec2 to = from + dist * Vec2(std::cos(heading), std::sin(heading));
    if (valid(to)) return {to, false};
  }
  // Boxed in by walls or rocks: head back towards home.
  if (r < 1e-9) return {from, false};
  return {from - std::min(r, params_.maxStep) * fromHome / r, false};
}

void SmssStrategy::onPickup(const SearchContext& ctx, const Vec2& where) {
  lastPickup_ = where;
  pickupMode_ = modeAt((where - ctx.home).norm(), mode_);
}

std::optional<Vec2> SmssStrategy::resumeTarget(const SearchContext& /*ctx*/) {
  if (!params_.siteFidelity || !lastPickup_) return std::nullopt;
  mode_ = pickupMode_;
  return lastPickup_;
}

}  // namespace swarmplan
