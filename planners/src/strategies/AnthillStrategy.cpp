#include "swarmplan/planners/strategies/AnthillStrategy.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

void AnthillParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "step", &step, "m", "distance of each new waypoint (report: 0.6096 m)", 1e-3, 1e3);
  t.add(p + "jitter", &jitter, "rad",
        "heading offsets u1, u2 ~ U(-jitter, jitter) (report: 15 deg)", 0, kPi);
  t.add(p + "radius", &radius, "m",
        "visited and obstacle points within this distance shape the waypoint (report: 1.5 m)", 1e-3,
        1e3);
  t.add(p + "heading_weight", &headingWeight, "", "weight of the jittered heading vector v1", 0,
        1e3);
  t.add(p + "descent_weight", &descentWeight, "", "weight of the potential's descent direction v2",
        0, 1e3);
  t.add(p + "outward_weight", &outwardWeight, "",
        "weight of the outward push v3 = sqrt(n) / distance from the centre", 0, 1e3);
  t.add(p + "obstacles_repel", &obstaclesRepel,
        "obstacle points join the potential, so that rovers tend away from them");
  t.add(p + "obstacle_clearance", &obstacleClearance, "m",
        "no waypoint leg passes closer than this to an obstacle point", 0, 1e2);
  t.add(p + "wall_margin", &wallMargin, "m", "waypoints stay this far inside the walls", 0, 1e3);
}

AnthillStep anthillWaypoint(const Vec2& position, double heading, const Vec2& centre,
                            std::span<const Vec2> visited, std::span<const Vec2> obstacles,
                            double u1, double u2, const AnthillParams& params) {
  AnthillStep s;
  s.heading = Vec2(std::cos(heading + u1), std::sin(heading + u2));

  // -grad U, U(q) = sum 1 / (|q - s_i|^2 + 1) (the peak factor drops out when normalised):
  // d/dq [1 / (r^2 + 1)] = -2 (q - s_i) / (r^2 + 1)^2.
  const double r2max = params.radius * params.radius;
  Vec2 descent(0.0, 0.0);
  auto repel = [&](const Vec2& point) {
    const Vec2 d = position - point;
    const double r2 = d.squaredNorm();
    if (r2 > r2max) return false;
    const double q = r2 + 1.0;
    descent += 2.0 * d / (q * q);
    return true;
  };
  for (const Vec2& v : visited)
    if (repel(v)) ++s.visitedNearby;
  if (params.obstaclesRepel)
    for (const Vec2& o : obstacles) (void)repel(o);
  const double g = descent.norm();
  if (g > 1e-12) s.descent = descent / g;

  const Vec2 p = position - centre;
  const double dist = p.norm();
  if (dist > 1e-9) s.outward = p / dist * std::sqrt(static_cast<double>(s.visitedNearby)) / dist;

  const Vec2 sum = params.headingWeight * s.heading + params.descentWeight * s.descent +
                   params.outwardWeight * s.outward;
  const double n = sum.norm();
  Vec2 dir(1.0, 0.0);
  if (n > 1e-12) {
    dir = sum / n;
  } else if (s.heading.norm() > 1e-12) {
    dir = s.heading.normalized();
  }
  s.waypoint = position + params.step * dir;
  return s;
}

AnthillStrategy::AnthillStrategy(const StrategySetup& setup, const AnthillParams& params)
    : params_(params),
      field_(setup.field),
      rng_(setup.seed, RngCategory::Strategy, static_cast<std::uint64_t>(setup.id.value)) {
  if (!(params_.step > 0.0))
    throw InputError("anthill: step must be positive, got " + std::to_string(params_.step));
  if (!(params_.radius > 0.0))
    throw InputError("anthill: radius must be positive, got " + std::to_string(params_.radius));
  if (!(params_.headingWeight + params_.descentWeight + params_.outwardWeight > 0.0))
    throw InputError("anthill: heading_weight, descent_weight and outward_weight are all zero");
}

bool AnthillStrategy::allowed(const Vec2& from, const Vec2& to, const SharedMapView* map,
                              std::span<const Vec2> obstacles) const {
  if (field_ != nullptr && !(field_->contains(to) && field_->clearance(to) >= params_.wallMargin))
    return false;
  if (params_.obstacleClearance <= 0.0) return true;
  if (map != nullptr) return !map->obstacleAlong(from, to, params_.obstacleClearance);
  for (const Vec2& o : obstacles)
    if (distanceToSegment(o, from, to) < params_.obstacleClearance) return false;
  return true;
}

SearchProposal AnthillStrategy::nextWaypoint(const SearchContext& ctx) {
  const Vec2 from = ctx.pose.position;
  const SharedMapView* map = ctx.map;

  // The point just reached is searched: tell the swarm (and, without a map, remember it).
  outbox_.push_back(TeamEvent{TeamEvent::Kind::Visited, ctx.id, ctx.now, from, 0.0, 0});

  visited_.clear();
  obstacles_.clear();
  if (map != nullptr) {
    map->visitedWithin(from, params_.radius, visited_);
    map->obstacles(obstacles_);
  } else {
    visited_ = ownVisited_;
    obstacles_ = ownObstacles_;
    ownVisited_.push_back(from);
  }

  auto tryHeading = [&](double heading) -> std::optional<Vec2> {
    const double u1 = rng_.uniform(-params_.jitter, params_.jitter);
    const double u2 = rng_.uniform(-params_.jitter, params_.jitter);
    const AnthillStep s =
        anthillWaypoint(from, heading, ctx.home, visited_, obstacles_, u1, u2, params_);
    if (allowed(from, s.waypoint, map, obstacles_)) return s.waypoint;
    return std::nullopt;
  };
  for (int attempt = 0; attempt < kMaxRedraws; ++attempt)
    if (const auto w = tryHeading(ctx.pose.yaw)) return {*w, false};

  // Facing a wall or an obstacle: the same rule with the heading turned towards home.
  const Vec2 toHome = ctx.home - from;
  const double r = toHome.norm();
  if (r < 1e-9) return {from, false};
  const double homeward = std::atan2(toHome.y(), toHome.x());
  for (int attempt = 0; attempt < kMaxRedraws; ++attempt)
    if (const auto w = tryHeading(homeward)) return {*w, false};
  return {from + std::min(r, params_.step) * toHome / r, false};
}

void AnthillStrategy::onObstacle(const SearchContext& ctx, const Vec2& where) {
  // The behaviour broadcasts obstacles itself (they reach the shared map over the Bus).
  if (ctx.map == nullptr) ownObstacles_.push_back(where);
}

void AnthillStrategy::takeAnnouncements(std::vector<TeamEvent>& out) {
  for (TeamEvent& e : outbox_) out.push_back(e);
  outbox_.clear();
}

}  // namespace swarmplan
