#include "swarmplan/planners/strategies/OracleStrategy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/strategies/ZoneDetour.hpp"

namespace swarmplan {

void OracleParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "standoff", &standoff, "m",
        "the last leg stops this far short of the cube, where the camera sees it", 0, 10);
  t.add(p + "max_leg", &maxLeg, "m", "drives to a cube are split into legs no longer than this",
        1e-2, 1e3);
  t.add(p + "claim_radius", &claimRadius, "m", "a claim names the cube this close to its point",
        1e-4, 1);
  t.add(p + "claim_max_age", &claimMaxAge, "s", "claims older than this are ignored", 0, 1e6);
  t.add(p + "max_attempts", &maxAttempts, "",
        "arrivals at a cube without seeing it before the cube is skipped", 1, 100);
  t.add(p + "skip_time", &skipTime, "s", "how long a skipped cube is left alone", 0, 1e6);
  t.add(p + "nearest_rover_first", &nearestRoverFirst,
        "prefer the cubes no other rover (by its broadcast pose) is nearer to");
  t.add(p + "peer_max_age", &peerMaxAge, "s", "a peer's broadcast pose is trusted this long", 0,
        1e6);
  t.add(p + "zone_margin", &zoneMargin, "m",
        "drives go round the collection zone rather than pass closer than this", 0, 10);
}

OracleStrategy::OracleStrategy(const StrategySetup& setup, const OracleParams& params,
                               const CubeOracle& groundTruth)
    : params_(params),
      id_(setup.id),
      oracle_(&groundTruth),
      zoneSide_(setup.field != nullptr ? setup.field->zone().side : CollectionZone{}.side) {
  if (!(params_.maxLeg > 0.0) || !(params_.claimRadius > 0.0))
    throw InputError("oracle: max_leg and claim_radius must be positive");
}

namespace {
/// The cell of `p` on a grid of cells `side` wide, or nothing for a point that is not finite or
/// too far out for the cell's integer (such points are tested against every cube).
std::optional<std::pair<std::int64_t, std::int64_t>> claimCellOf(const Vec2& p, double side) {
  const double x = std::floor(p.x() / side), y = std::floor(p.y() / side);
  if (!(std::abs(x) < 1e15 && std::abs(y) < 1e15)) return std::nullopt;
  return std::pair{static_cast<std::int64_t>(x), static_cast<std::int64_t>(y)};
}
/// The order of OracleStrategy's claimCells_: by column, then by row.
constexpr auto kByCell = [](const auto& a, const auto& b) {
  return a.cx != b.cx ? a.cx < b.cx : a.cy < b.cy;
};
}  // namespace

void OracleStrategy::indexClaims(double now) {
  // A hair wider than the radius: a claim within it differs from the cube by less than a cell
  // in each axis, rounding of the divisions included, so it is at most one cell away.
  claimCell_ = params_.claimRadius * (1.0 + 1e-9) + 1e-12;
  claimCells_.clear();
  claimsAnywhere_.clear();
  for (std::size_t k = 0; k < claims_.size(); ++k) {
    const Claim& c = claims_[k];
    if (now - c.at > params_.claimMaxAge) continue;
    const auto cell = claimCellOf(c.point, claimCell_);
    if (!cell) {
      // A NaN point passes the distance test below (a comparison with NaN is false), so such
      // a claim is tested against every cube, as the plain rule would.
      claimsAnywhere_.push_back(static_cast<int>(k));
      continue;
    }
    claimCells_.push_back(CellClaim{cell->first, cell->second, static_cast<int>(k)});
  }
  std::sort(claimCells_.begin(), claimCells_.end(), kByCell);
}

bool OracleStrategy::claimedByOther(const Vec2& cube) const {
  const double r2 = params_.claimRadius * params_.claimRadius;
  const bool mine = target_ && (*target_ - cube).squaredNorm() <= r2;
  // Whether some fresh claim near the cube holds (indexClaims() kept only the fresh ones): the
  // same test for every claim, and a claim holds or not whatever the others do, so only the
  // claims that can be near are looked at.
  auto holds = [&](const Claim& c) {
    if ((c.point - cube).squaredNorm() > r2) return false;
    if (!mine) return true;
    // Both claimed it: the earlier claim holds, then the lower id.
    return c.at < claimedAt_ || (c.at == claimedAt_ && c.by.value < id_.value);
  };
  for (const int k : claimsAnywhere_)
    if (holds(claims_[static_cast<std::size_t>(k)])) return true;
  const auto cell = claimCellOf(cube, claimCell_);
  if (!cell) {
    for (const CellClaim& e : claimCells_)
      if (holds(claims_[static_cast<std::size_t>(e.claim)])) return true;
    return false;
  }
  const auto [cx, cy] = *cell;
  for (std::int64_t dx = -1; dx <= 1; ++dx) {
    // The cells (cx + dx, cy - 1 .. cy + 1) are consecutive in the sort.
    const auto first = std::lower_bound(claimCells_.begin(), claimCells_.end(),
                                        CellClaim{cx + dx, cy - 1, 0}, kByCell);
    for (auto it = first; it != claimCells_.end() && it->cx == cx + dx && it->cy <= cy + 1; ++it)
      if (holds(claims_[static_cast<std::size_t>(it->claim)])) return true;
  }
  return false;
}

bool OracleStrategy::skipped(const Vec2& cube, double now) const {
  const double r2 = params_.claimRadius * params_.claimRadius;
  return std::any_of(skips_.begin(), skips_.end(), [&](const Skip& s) {
    return now < s.until && (s.point - cube).squaredNorm() <= r2;
  });
}

SearchProposal OracleStrategy::nextWaypoint(const SearchContext& ctx) {
  const double now = ctx.now.seconds;
  const Vec2 from = ctx.pose.position;
  std::erase_if(skips_, [&](const Skip& s) { return now >= s.until; });

  // Is the rover standing where it should have seen its cube?
  if (target_ && (*target_ - from).norm() <= params_.standoff + 0.2 &&
      ++attempts_ >= params_.maxAttempts) {
    skips_.push_back(Skip{*target_, now + params_.skipTime});
    target_.reset();
  }

  cubes_.clear();
  oracle_->cubesOutsideZone(cubes_);
  indexClaims(now);
  // The nearest cube among those no other rover is nearer to, else the nearest one.
  std::optional<Vec2> best, bestShared;
  double bestD2 = std::numeric_limits<double>::infinity(), bestSharedD2 = bestD2;
  for (const Vec2& c : cubes_) {
    const double d2 = (c - from).squaredNorm();
    if (d2 >= bestSharedD2 && d2 >= bestD2) continue;
    if (skipped(c, now) || claimedByOther(c)) continue;
    // A searching rover turns away from the zone in view, so it cannot fetch these.
    if (distanceToSquare(c, c, ctx.home, zoneSide_) < params_.zoneMargin) continue;
    bool mine = true;
    if (params_.nearestRoverFirst)
      for (const Peer& p : peers_)
        if (now - p.heard <= params_.peerMaxAge && (c - p.position).squaredNorm() < d2) {
          mine = false;
          break;
        }
    if (mine && d2 < bestD2) {
      best = c;
      bestD2 = d2;
    }
    if (d2 < bestSharedD2) {
      bestShared = c;
      bestSharedD2 = d2;
    }
  }
  if (!best) best = bestShared;
  if (!best) {
    target_.reset();
    return {from, true};
  }
  const double r2 = params_.claimRadius * params_.claimRadius;
  if (!target_ || (*target_ - *best).squaredNorm() > r2) {
    target_ = best;
    claimedAt_ = now;
    attempts_ = 0;
    outbox_.push_back(TeamEvent{TeamEvent::Kind::Claim, id_, ctx.now, *best, 0.0, 0});
  }

  const Vec2 to = *target_ - from;
  const double d = to.norm();
  if (d <= params_.standoff + 0.2) return {*target_, false};  // not seen from the standoff
  const Vec2 goal = *target_ - params_.standoff * to / d;
  const Vec2 around = zoneDetour(from, goal, ctx.home, zoneSide_, params_.zoneMargin);
  if (around != goal) return {around, false};
  const double leg = std::min(params_.maxLeg, d - params_.standoff);
  return {from + leg * to / d, false};
}

void OracleStrategy::onPickup(const SearchContext& /*ctx*/, const Vec2& /*where*/) {
  target_.reset();  // whichever cube it was, choose afresh after the drop-off
  attempts_ = 0;
}

void OracleStrategy::onTeamEvent(const SearchContext& /*ctx*/, const TeamEvent& event) {
  if (event.from == id_) return;
  if (event.kind == TeamEvent::Kind::PeerPose) {
    const Peer peer{event.from, event.point, event.sent.seconds};
    if (const int at = peerIndex_.find(event.from); at >= 0) {
      peers_[static_cast<std::size_t>(at)] = peer;
    } else {
      peerIndex_.set(event.from, static_cast<int>(peers_.size()));
      peers_.push_back(peer);
    }
    return;
  }
  if (event.kind != TeamEvent::Kind::Claim) return;
  const Claim claim{event.from, event.point, event.sent.seconds};
  if (const int at = claimIndex_.find(event.from); at >= 0) {
    claims_[static_cast<std::size_t>(at)] = claim;
  } else {
    claimIndex_.set(event.from, static_cast<int>(claims_.size()));
    claims_.push_back(claim);
  }
}

void OracleStrategy::takeAnnouncements(std::vector<TeamEvent>& out) {
  for (TeamEvent& e : outbox_) out.push_back(e);
  outbox_.clear();
}

}  // namespace swarmplan
