#include "swarmplan/planners/strategies/CpfaStrategy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/strategies/ZoneDetour.hpp"

namespace swarmplan {

void CpfaParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "switch_probability", &switchProbability, "",
        "p_s: after each travel leg, probability of starting to search (published: 0.504)", 0, 1);
  t.add(p + "give_up_probability", &giveUpProbability, "",
        "p_r: before each search step, probability of giving up and returning home "
        "(published: 0.001)",
        0, 1);
  t.add(p + "uninformed_sigma", &uninformedSigma, "rad",
        "omega: std. deviation of the turn per uninformed search step (published: 7 deg)", 0,
        4 * kPi);
  t.add(p + "informed_decay", &informedDecay, "1/step",
        "lambda_id: informed search turns by N(0, omega + (4 pi - omega) exp(-lambda_id t)) at "
        "step t (published: 0.28)",
        0, 1e3);
  t.add(p + "site_fidelity_rate", &siteFidelityRate, "",
        "lambda_sf: return to the pickup site with probability PoissonCDF(c; lambda_sf) "
        "(published: 4.27)",
        0, 1e3);
  t.add(p + "pheromone_rate", &pheromoneRate, "",
        "lambda_lp: lay a pheromone with probability PoissonCDF(c; lambda_lp) (published: 3.75)", 0,
        1e3);
  t.add(p + "pheromone_decay", &pheromoneDecay, "1/s",
        "lambda_pd: pheromone weight exp(-lambda_pd age) (published: 0.03)", 0, 1e3);
  t.add(p + "pheromone_threshold", &pheromoneThreshold, "",
        "a pheromone whose weight is at or below this is forgotten (ARGoS: 0.001)", 0, 1);
  t.add(p + "travel_step", &travelStep, "m", "length of one travel leg", 1e-3, 1e3);
  t.add(p + "search_step", &searchStep, "m", "length of one search step", 1e-3, 1e3);
  t.add(p + "density_radius", &densityRadius, "m",
        "cubes seen this close to the pickup point count in c (ARGoS: 4 food radii)", 0, 1e2);
  t.add(p + "nest_radius", &nestRadius, "m", "a rover that gave up is home this close to it", 0,
        1e3);
  t.add(p + "wall_margin", &wallMargin, "m", "waypoints stay this far inside the walls", 0, 1e3);
  t.add(p + "zone_margin", &zoneMargin, "m",
        "travel goes round the collection zone rather than pass closer than this", 0, 10);
  t.add(p + "ignore_cubes_while_travelling", &ignoreCubesWhileTravelling,
        "rovers travelling to a search site (or home, having given up) do not stop for cubes");
}

double poissonCdf(int k, double lambda) {
  if (k < 0) return 0.0;
  double term = std::exp(-lambda);
  double sum = term;
  for (int i = 1; i <= k; ++i) {
    term *= lambda / i;
    sum += term;
  }
  return std::min(sum, 1.0);
}

CpfaStrategy::CpfaStrategy(const StrategySetup& setup, const CpfaParams& params)
    : params_(params),
      field_(setup.field),
      zoneSide_(setup.field != nullptr ? setup.field->zone().side : CollectionZone{}.side),
      rng_(setup.seed, RngCategory::Strategy, static_cast<std::uint64_t>(setup.id.value)) {
  auto probability = [](double v, const char* name) {
    if (!(v >= 0.0 && v <= 1.0))
      throw InputError(std::string("cpfa: ") + name + " must be in [0, 1], got " +
                       std::to_string(v));
  };
  probability(params_.switchProbability, "switch_probability");
  probability(params_.giveUpProbability, "give_up_probability");
  if (!(params_.travelStep > 0.0) || !(params_.searchStep > 0.0))
    throw InputError("cpfa: travel_step and search_step must be positive");
}

double CpfaStrategy::weight(const Pheromone& p, double now) const {
  return std::exp(-params_.pheromoneDecay * std::max(0.0, now - p.laid));
}

void CpfaStrategy::forgetFaded(double now) {
  std::erase_if(pheromones_,
                [&](const Pheromone& p) { return weight(p, now) <= params_.pheromoneThreshold; });
}

std::vector<std::pair<CpfaStrategy::Pheromone, double>> CpfaStrategy::pheromones(double now) const {
  std::vector<std::pair<Pheromone, double>> out;
  for (const Pheromone& p : pheromones_) {
    const double w = weight(p, now);
    if (w > params_.pheromoneThreshold) out.emplace_back(p, w);
  }
  return out;
}

bool CpfaStrategy::allowed(const Vec2& p) const {
  return field_ == nullptr || (field_->contains(p) && field_->clearance(p) >= params_.wallMargin);
}

void CpfaStrategy::startSearch(Phase phase) {
  phase_ = phase;
  searchSteps_ = 0;
  site_.reset();
}

void CpfaStrategy::startUninformedTravel(const SearchContext& ctx) {
  phase_ = Phase::TravelUninformed;
  site_.reset();
  // A wall point at a uniformly random bearing from home: ARGoS travels to a random point on
  // the walls, the swarmie port along a uniformly random heading.
  const double bearing = rng_.uniform(-kPi, kPi);
  const Vec2 dir(std::cos(bearing), std::sin(bearing));
  double reach = 1e3;
  if (field_ != nullptr) {
    const Box2& b = field_->bounds();
    const double m = params_.wallMargin;
    reach = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 2; ++a) {
      if (std::abs(dir[a]) < 1e-12) continue;
      const double wall = dir[a] > 0.0 ? b.max[a] - m : b.min[a] + m;
      reach = std::min(reach, (wall - ctx.home[a]) / dir[a]);
    }
    reach = std::max(reach, 0.0);
  }
  travelTarget_ = ctx.home + reach * dir;
  travelLegs_ = 0;
}

void CpfaStrategy::chooseDeparture(const SearchContext& ctx, bool afterPickup) {
  const double now = ctx.now.seconds;
  forgetFaded(now);
  if (afterPickup && pickupSite_) {
    const int c = std::max(density_, 1);
    if (rng_.uniform() < poissonCdf(c, params_.pheromoneRate)) {
      pheromones_.push_back(Pheromone{*pickupSite_, now, c});
      outbox_.push_back(
          TeamEvent{TeamEvent::Kind::CubeSighting, ctx.id, ctx.now, *pickupSite_, 0.0, c});
    }
    if (rng_.uniform() < poissonCdf(c, params_.siteFidelityRate)) {
      phase_ = Phase::TravelInformed;
      site_ = pickupSite_;
      pickupSite_.reset();
      return;
    }
  }
  pickupSite_.reset();
  double total = 0.0;
  for (const Pheromone& p : pheromones_) total += weight(p, now);
  if (total > 0.0) {
    double pick = rng_.uniform(0.0, total);
    for (const Pheromone& p : pheromones_) {
      const double w = weight(p, now);
      if (pick < w) {
        phase_ = Phase::TravelInformed;
        site_ = p.point;
        return;
      }
      pick -= w;
    }
  }
  startUninformedTravel(ctx);
}

SearchProposal CpfaStrategy::searchStep(const SearchContext& ctx, bool mayGiveUp) {
  if (mayGiveUp && rng_.uniform() < params_.giveUpProbability) {
    phase_ = Phase::GiveUp;
    return nextWaypoint(ctx);
  }
  double sigma = params_.uninformedSigma;
  if (phase_ == Phase::SearchInformed) {
    sigma += (4.0 * kPi - params_.uninformedSigma) *
             std::exp(-params_.informedDecay * static_cast<double>(searchSteps_));
    ++searchSteps_;
  }
  const Vec2 from = ctx.pose.position;
  auto step = [&](double heading) {
    return Vec2(from + params_.searchStep * Vec2(std::cos(heading), std::sin(heading)));
  };
  for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
    const double turn = wrapAngle(rng_.normal(0.0, sigma));
    const Vec2 to = step(ctx.pose.yaw + turn);
    if (allowed(to)) return {to, false};
  }
  // Facing a wall with a tight turn distribution: any heading that stays inside.
  for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
    const Vec2 to = step(rng_.uniform(-kPi, kPi));
    if (allowed(to)) return {to, false};
  }
  const Vec2 toHome = ctx.home - from;
  const double r = toHome.norm();
  if (r < 1e-9) return {from, false};
  return {from + std::min(r, params_.searchStep) * toHome / r, false};
}

SearchProposal CpfaStrategy::travelLeg(const SearchContext& ctx, bool mayGiveUp) {
  const Vec2 from = ctx.pose.position;
  const Vec2 around = zoneDetour(from, travelTarget_, ctx.home, zoneSide_, params_.zoneMargin);
  if (around != travelTarget_) return {around, false};
  if (travelLegs_ > 0 && rng_.uniform() < params_.switchProbability) {
    startSearch(Phase::SearchUninformed);
    return searchStep(ctx, mayGiveUp);
  }
  const Vec2 ahead = travelTarget_ - from;
  const double left = ahead.norm();
  const Vec2 to =
      left > 1e-9 ? Vec2(from + std::min(left, params_.travelStep) * ahead / left) : from;
  if (left <= 0.5 * params_.travelStep || !allowed(to)) {  // at the wall: search from here
    startSearch(Phase::SearchUninformed);
    return searchStep(ctx, mayGiveUp);
  }
  ++travelLegs_;
  return {to, false};
}

SearchProposal CpfaStrategy::nextWaypoint(const SearchContext& ctx) {
  sightings_.clear();
  if (!started_) {
    started_ = true;
    startUninformedTravel(ctx);
  }
  const Vec2 from = ctx.pose.position;
  switch (phase_) {
    case Phase::TravelUninformed:
      return travelLeg(ctx, true);
    case Phase::TravelInformed:
      if (!site_ || (*site_ - from).norm() <= params_.searchStep) {
        startSearch(Phase::SearchInformed);
        return searchStep(ctx, true);
      }
      return {zoneDetour(from, *site_, ctx.home, zoneSide_, params_.zoneMargin), false};
    case Phase::SearchUninformed:
    case Phase::SearchInformed:
      return searchStep(ctx, true);
    case Phase::GiveUp: {
      const Vec2 out = from - ctx.home;
      const double r = out.norm();
      if (r <= params_.nestRadius + params_.searchStep) {
        chooseDeparture(ctx, false);
        return depart(ctx);
      }
      return {ctx.home + params_.nestRadius * out / r, false};
    }
  }
  return {from, false};
}

SearchProposal CpfaStrategy::depart(const SearchContext& ctx) {
  if (phase_ == Phase::TravelUninformed) return travelLeg(ctx, false);
  if (site_ && (*site_ - ctx.pose.position).norm() > params_.searchStep)
    return {zoneDetour(ctx.pose.position, *site_, ctx.home, zoneSide_, params_.zoneMargin), false};
  startSearch(Phase::SearchInformed);
  return searchStep(ctx, false);
}

void CpfaStrategy::onCubeSeen(const SearchContext& ctx, const Vec2& where) {
  // Bounded: the list is cleared whenever the search resumes.
  if (sightings_.size() >= 4096) sightings_.erase(sightings_.begin(), sightings_.begin() + 2048);
  sightings_.push_back(Sighting{ctx.now.seconds, where});
}

void CpfaStrategy::onPickup(const SearchContext& /*ctx*/, const Vec2& where) {
  // c: the most cubes one frame showed around the pickup point (the cube itself included).
  const double r2 = params_.densityRadius * params_.densityRadius;
  int best = 1;
  std::size_t i = 0;
  while (i < sightings_.size()) {
    const double frame = sightings_[i].frame;
    int n = 0;
    for (; i < sightings_.size() && sightings_[i].frame == frame; ++i)
      if ((sightings_[i].where - where).squaredNorm() <= r2) ++n;
    best = std::max(best, n);
  }
  density_ = best;
  pickupSite_ = where;
}

void CpfaStrategy::onDropoff(const SearchContext& ctx) {
  chooseDeparture(ctx, true);
}

std::optional<Vec2> CpfaStrategy::resumeTarget(const SearchContext& ctx) {
  sightings_.clear();
  if (phase_ != Phase::TravelInformed || !site_) return std::nullopt;
  // The first leg towards the site; nextWaypoint goes on from there.
  return zoneDetour(ctx.pose.position, *site_, ctx.home, zoneSide_, params_.zoneMargin);
}

bool CpfaStrategy::wantsCube(const SearchContext& /*ctx*/, const Vec2& /*where*/) {
  if (!params_.ignoreCubesWhileTravelling) return true;
  return phase_ == Phase::SearchUninformed || phase_ == Phase::SearchInformed;
}

void CpfaStrategy::onTeamEvent(const SearchContext& ctx, const TeamEvent& event) {
  if (event.kind != TeamEvent::Kind::CubeSighting) return;
  forgetFaded(ctx.now.seconds);
  pheromones_.push_back(Pheromone{event.point, event.sent.seconds, std::max(event.value, 1)});
}

void CpfaStrategy::takeAnnouncements(std::vector<TeamEvent>& out) {
  for (TeamEvent& e : outbox_) out.push_back(e);
  outbox_.clear();
}

}  // namespace swarmplan
