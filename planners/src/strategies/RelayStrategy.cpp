#include "swarmplan/planners/strategies/RelayStrategy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "PartitionedSweep.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/partition/Partition.hpp"
#include "swarmplan/planners/partition/PartitionMemo.hpp"

namespace swarmplan {

namespace {

constexpr int kClaimTaken = 1;    ///< Claim value: the sender goes for the queued cube
constexpr int kClaimMissing = 2;  ///< Claim value: the sender found nothing there
constexpr int kRoleDropoff = 1;   ///< RoleChange value
constexpr int kRandomDraws = 64;
constexpr int kLookAround = 5;         ///< the task's point and four round it
constexpr double kLookRadius = 0.6;    ///< m, within the camera's reach of the point
constexpr double kLeaveSpacing = 0.4;  ///< m between cubes left along the band's edge

bool inAny(const std::vector<PolygonWithHoles>& pieces, const Vec2& p) {
  return std::any_of(pieces.begin(), pieces.end(),
                     [&](const PolygonWithHoles& q) { return contains(q, p); });
}

const Field& requireField(const StrategySetup& setup) {
  if (setup.field == nullptr) throw InputError("relay: the strategy needs the known field");
  return *setup.field;
}

}  // namespace

void RelayParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "band_fraction", &bandFraction, "", "share of the field's width taken by the band",
        0.01, 0.99);
  t.add(p + "dropoff_rovers", &dropoffRovers, "", "drop-off rovers at the start (0: N/3 rounded)",
        0, 100000);
  legs.describe(t, p);
  t.add(p + "zone_clearance", &zoneClearance, "m",
        "random waypoints in the band stay this clear of the collection zone", 0, 100);
  t.add(p + "edge_offset", &edgeOffset, "m", "cubes are left this far inside the band's edge", 0,
        100);
  t.add(p + "pickup_radius", &pickupRadius, "m",
        "a drop-off rover's pickup this close to a queued cube takes it off the queue", 0.01, 100);
  t.add(p + "claim_timeout", &claimTimeout, "s", "a claim not followed by a pickup lapses", 1, 1e6);
}

struct RelayStrategy::Impl {
  RelayParams params;
  Field field;
  // The run's field (`field` is a copy of it) and the run's memo: every rover lays out the same
  // band and parts, computed once (docs/STRATEGIES.md).
  const Field* fieldSource = nullptr;
  std::shared_ptr<PartitionMemo> memo;
  int self = 0;
  int n = 1;
  Rng rng;
  RelayLayout layout;
  Box2 bandBox;
  int initialSearchRovers = 0;
  Role role = Role::Search;
  std::vector<PolygonWithHoles> part;
  std::vector<int> roster;  ///< drop-off rovers, ascending id

  sweep::SweepCursor cursor;
  std::optional<Vec2> lastPickup;

  struct Entry {
    Vec2 point{0.0, 0.0};
    int claimant = -1;
    double claimedAt = 0.0;
  };
  std::vector<Entry> queue;
  std::optional<Vec2> task;
  int lookAround = 0;  ///< points round the task already tried without seeing the cube
  std::vector<Vec2> left, picked, missing;
  std::vector<TeamEvent> outbox;

  Impl(const StrategySetup& setup, const RelayParams& p)
      : params(p),
        field(requireField(setup)),
        fieldSource(setup.field),
        memo(setup.partitionMemo),
        rng(setup.seed, RngCategory::Strategy, static_cast<std::uint64_t>(setup.id.value)) {
    if (!(p.legs.swath > 0.0) || !(p.legs.maxLeg > 0.0) || p.legs.inset < 0.0 || p.edgeOffset < 0.0)
      throw InputError("relay: swath and max_leg must be > 0, inset and edge_offset >= 0");
    n = std::max(1, setup.swarmSize);
    self = std::clamp(setup.id.value, 0, n - 1);
    RelayOptions options;
    options.bandFraction = p.bandFraction;
    options.dropoffRovers = p.dropoffRovers;
    options.starts = swarmathonStartPoses(n);
    layout = memo ? memo->relayLayout(*fieldSource, n, options) : relayLayout(field, n, options);
    bandBox = bounds(layout.band.outer);
    initialSearchRovers = static_cast<int>(layout.searchParts.size());
    cursor = sweep::SweepCursor(p.legs.reachTolerance, p.legs.maxRetries);
    for (const Part& b : layout.bandParts) roster.push_back(b.rover);
    std::sort(roster.begin(), roster.end());
    for (const Part& b : layout.bandParts)
      if (b.rover == self) {
        role = Role::Dropoff;
        part = b.pieces;
      }
    if (role == Role::Search) planSearch(options.starts[static_cast<std::size_t>(self)].position);
  }

  void planSearch(const Vec2& start) {
    // The sweep region: this rover's part minus the walls' band and the zone, cut out of the
    // field exactly (the other parts and the band are "swept"), so that the swaths of
    // neighbouring parts meet across their shared cut.
    SweptArea others;
    others.polygons = sweep::keepOut(field, params.legs.inset, params.zoneClearance);
    const Part* mine = nullptr;
    for (const Part& s : layout.searchParts) {
      if (s.rover == self) {
        mine = &s;
        continue;
      }
      others.polygons.insert(others.polygons.end(), s.pieces.begin(), s.pieces.end());
    }
    if (mine == nullptr) return;
    if (!layout.bandParts.empty()) others.polygons.push_back(layout.band);
    PartitionOptions options;
    options.method = PartitionMethod::Strips;
    options.heading = 0.0;
    options.swathWidth = params.legs.swath;
    try {
      const PartitionPlan region = repartition(field, others, {Pose2{start, 0.0}}, options);
      if (region.parts.empty()) return;
      part = region.parts.front().pieces;
      cursor.reset(sweep::sweepPath(part, params.legs.swath, params.legs.maxLeg, start));
    } catch (const InputError&) {
      part = mine->pieces;  // nothing sweepable is left of this part: join the drop-off team
    }
  }

  void splitBand() {
    const auto at = std::find(roster.begin(), roster.end(), self);
    if (at == roster.end()) return;
    const int rovers = static_cast<int>(roster.size());
    const std::vector<Part> parts = memo ? memo->splitBand(*fieldSource, layout.band, rovers)
                                         : swarmplan::splitBand(field, layout.band, rovers);
    const auto k = static_cast<std::size_t>(at - roster.begin());
    part = k < parts.size() ? parts[k].pieces : std::vector<PolygonWithHoles>{layout.band};
  }

  void join(int rover) {
    if (std::find(roster.begin(), roster.end(), rover) != roster.end()) return;
    roster.insert(std::upper_bound(roster.begin(), roster.end(), rover), rover);
    if (role == Role::Dropoff) splitBand();
  }

  [[nodiscard]] bool inBand(const Vec2& p) const { return contains(layout.band, p); }

  [[nodiscard]] bool nearQueuedWithin(const Vec2& p, double r) const {
    for (const Entry& e : queue)
      if ((e.point - p).norm() <= r) return true;
    return false;
  }
  [[nodiscard]] bool nearQueued(const Vec2& p) const {
    return nearQueuedWithin(p, params.pickupRadius);
  }

  Entry* find(const Vec2& p) {
    for (Entry& e : queue)
      if ((e.point - p).norm() <= 1e-9) return &e;
    return nullptr;
  }

  void erase(const Vec2& p) {
    queue.erase(std::remove_if(queue.begin(), queue.end(),
                               [&](const Entry& e) { return (e.point - p).norm() <= 1e-9; }),
                queue.end());
    if (task && (*task - p).norm() <= 1e-9) task.reset();
  }

  /// A drop-off rover picked a cube up at `where`: the nearest queued entry that close goes.
  void takeOff(const Vec2& where) {
    const Entry* best = nullptr;
    for (const Entry& e : queue)
      if ((e.point - where).norm() <= params.pickupRadius &&
          (best == nullptr || (e.point - where).norm() < (best->point - where).norm()))
        best = &e;
    if (best == nullptr) return;
    const Vec2 p = best->point;
    picked.push_back(p);
    erase(p);
  }

  void claim(int rover, const Vec2& p, double sent) {
    Entry* e = find(p);
    if (e == nullptr) return;
    const bool lapsed = sent - e->claimedAt > params.claimTimeout;
    if (e->claimant < 0 || e->claimant == rover || lapsed || rover < e->claimant) {
      if (e->claimant == self && rover != self && task && (*task - p).norm() <= 1e-9) task.reset();
      e->claimant = rover;
      e->claimedAt = sent;
    }
  }

  void announce(TeamEvent::Kind kind, const Vec2& p, int value) {
    TeamEvent e;
    e.kind = kind;
    e.point = p;
    e.value = value;
    outbox.push_back(e);
  }

  [[nodiscard]] Vec2 randomBandPoint(const Vec2& at) {
    Box2 box = bandBox;
    if (!part.empty()) {
      box = bounds(part.front().outer);
      for (const PolygonWithHoles& q : part) {
        const Box2 b = bounds(q.outer);
        box.min = box.min.cwiseMin(b.min);
        box.max = box.max.cwiseMax(b.max);
      }
    }
    const CollectionZone& zone = field.zone();
    const double keep = 0.5 * zone.side + params.zoneClearance;
    for (int i = 0; i < kRandomDraws; ++i) {
      const Vec2 p(rng.uniform(box.min.x(), box.max.x()), rng.uniform(box.min.y(), box.max.y()));
      if (!part.empty() && !inAny(part, p)) continue;
      if (!field.contains(p) || field.clearance(p) < params.legs.inset) continue;
      if ((p - zone.centre).lpNorm<Eigen::Infinity>() < keep) continue;
      return p;
    }
    return at;  // no room: stay
  }

  /// The task's point, then points round it, `lookRadius` away, for a cube not seen there.
  [[nodiscard]] Vec2 lookTarget() const {
    static const Vec2 offsets[kLookAround] = {
        {0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}};
    const Vec2 p = *task + kLookRadius * offsets[std::min(lookAround, kLookAround - 1)];
    return field.contains(p) && field.clearance(p) >= params.legs.inset ? p : *task;
  }

  SearchProposal dropoffWaypoint(const SearchContext& ctx) {
    const Vec2 at = ctx.pose.position;
    const double now = ctx.now.seconds;
    if (task) {
      Entry* e = find(*task);
      if (e == nullptr || e->claimant != self) {
        task.reset();
      } else if (lookAround < kLookAround &&
                 (at - lookTarget()).norm() <= params.legs.reachTolerance) {
        // Arrived and no cube was seen on the way in: look round it (pose estimates are off
        // by tens of centimetres), then give it up.
        ++lookAround;
        if (lookAround < kLookAround) return {lookTarget(), false};
        const Vec2 p = *task;
        missing.push_back(p);
        erase(p);
        announce(TeamEvent::Kind::Claim, p, kClaimMissing);
      } else {
        return {lookTarget(), false};
      }
    }
    Entry* best = nullptr;
    for (Entry& e : queue) {
      const bool free =
          e.claimant < 0 || e.claimant == self || now - e.claimedAt > params.claimTimeout;
      if (!free) continue;
      if (best == nullptr || (e.point - at).norm() < (best->point - at).norm()) best = &e;
    }
    if (best != nullptr) {
      best->claimant = self;
      best->claimedAt = now;
      task = best->point;
      lookAround = 0;
      announce(TeamEvent::Kind::Claim, best->point, kClaimTaken);
      return {*task, false};
    }
    return {randomBandPoint(at), false};
  }
};

RelayStrategy::RelayStrategy(const StrategySetup& setup, const RelayParams& params)
    : impl_(std::make_unique<Impl>(setup, params)) {}
RelayStrategy::~RelayStrategy() = default;
RelayStrategy::RelayStrategy(RelayStrategy&&) noexcept = default;
RelayStrategy& RelayStrategy::operator=(RelayStrategy&&) noexcept = default;

SearchProposal RelayStrategy::nextWaypoint(const SearchContext& ctx) {
  Impl& m = *impl_;
  if (m.role == Role::Search) {
    if (const std::optional<Vec2> target = m.cursor.propose(ctx.pose.position))
      return {*target, false};
    if (m.roster.empty()) {
      // A lone rover: no one to hand over to; sweep again (noise leaves gaps).
      if (m.cursor.path().empty()) return {ctx.pose.position, true};
      m.cursor.reset(std::vector<Vec2>(m.cursor.path()));
      return {m.cursor.propose(ctx.pose.position).value_or(ctx.pose.position), false};
    }
    m.role = Role::Dropoff;
    m.join(m.self);
    m.splitBand();
    m.announce(TeamEvent::Kind::RoleChange, ctx.pose.position, kRoleDropoff);
  }
  return m.dropoffWaypoint(ctx);
}

void RelayStrategy::onPickup(const SearchContext& /*ctx*/, const Vec2& where) {
  Impl& m = *impl_;
  if (m.role == Role::Dropoff) {
    m.takeOff(where);
  } else {
    m.lastPickup = where;
  }
}

std::optional<Vec2> RelayStrategy::resumeTarget(const SearchContext& /*ctx*/) {
  Impl& m = *impl_;
  if (m.role != Role::Search || !m.lastPickup) return std::nullopt;
  const std::optional<Vec2> at = m.cursor.resumePoint(*m.lastPickup);
  m.lastPickup.reset();
  return at;
}

bool RelayStrategy::wantsCube(const SearchContext& /*ctx*/, const Vec2& where) {
  const Impl& m = *impl_;
  if (m.roster.empty()) return true;  // a lone rover takes every cube home
  const bool relayed = m.inBand(where) || m.nearQueued(where);
  return m.role == Role::Dropoff ? relayed : !relayed;
}

std::optional<Vec2> RelayStrategy::deliveryPoint(const SearchContext& ctx) {
  const Impl& m = *impl_;
  if (m.role != Role::Search || m.roster.empty()) return std::nullopt;
  const double side = ctx.pose.position.x() >= m.field.zone().centre.x() ? 1.0 : -1.0;
  const double x = side > 0.0 ? m.bandBox.max.x() - m.params.edgeOffset
                              : m.bandBox.min.x() + m.params.edgeOffset;
  const Box2& f = m.field.bounds();
  const double margin = m.params.legs.inset + 0.3;
  const double y = std::clamp(ctx.pose.position.y(), std::min(f.min.y() + margin, f.max.y()),
                              std::max(f.max.y() - margin, f.min.y()));
  // Clear of cubes already waiting there: a rover driving in would push them away.
  Vec2 p(x, y);
  for (int k = 1; k < 40 && m.nearQueuedWithin(p, kLeaveSpacing); ++k) {
    const double shifted = y + ((k + 1) / 2) * kLeaveSpacing * (k % 2 == 1 ? 1.0 : -1.0);
    if (shifted < f.min.y() + margin || shifted > f.max.y() - margin) continue;
    p = Vec2(x, shifted);
  }
  if (!m.inBand(p) || !m.field.contains(p) || m.field.clearance(p) < m.params.legs.inset)
    return std::nullopt;  // an odd field: carry it home instead
  return p;
}

void RelayStrategy::onCubeLeft(const SearchContext& /*ctx*/, const Vec2& where) {
  Impl& m = *impl_;
  m.left.push_back(where);
  m.queue.push_back(Impl::Entry{where});
  m.announce(TeamEvent::Kind::CubeLeft, where, 0);
}

void RelayStrategy::onTeamEvent(const SearchContext& /*ctx*/, const TeamEvent& event) {
  Impl& m = *impl_;
  const int from = event.from.value;
  if (from < 0 || from >= m.n || from == m.self) return;
  switch (event.kind) {
    case TeamEvent::Kind::CubeLeft:
      m.queue.push_back(Impl::Entry{event.point});
      break;
    case TeamEvent::Kind::Pickup:
      if (std::binary_search(m.roster.begin(), m.roster.end(), from)) m.takeOff(event.point);
      break;
    case TeamEvent::Kind::Claim:
      if (event.value == kClaimTaken) {
        m.claim(from, event.point, event.sent.seconds);
      } else if (event.value == kClaimMissing && m.find(event.point) != nullptr) {
        m.missing.push_back(event.point);
        m.erase(event.point);
      }
      break;
    case TeamEvent::Kind::RoleChange:
      if (event.value == kRoleDropoff) m.join(from);
      break;
    default:
      break;
  }
}

void RelayStrategy::takeAnnouncements(std::vector<TeamEvent>& out) {
  for (TeamEvent& e : impl_->outbox) out.push_back(std::move(e));
  impl_->outbox.clear();
}

RelayStrategy::Role RelayStrategy::role() const {
  return impl_->role;
}
const std::vector<PolygonWithHoles>& RelayStrategy::part() const {
  return impl_->part;
}
const PolygonWithHoles& RelayStrategy::band() const {
  return impl_->layout.band;
}
int RelayStrategy::searchRovers() const {
  return impl_->initialSearchRovers;
}
int RelayStrategy::dropoffRovers() const {
  return static_cast<int>(impl_->roster.size());
}
const std::vector<Vec2>& RelayStrategy::cubesLeft() const {
  return impl_->left;
}
std::vector<Vec2> RelayStrategy::queue() const {
  std::vector<Vec2> out;
  for (const Impl::Entry& e : impl_->queue) out.push_back(e.point);
  return out;
}
const std::vector<Vec2>& RelayStrategy::picked() const {
  return impl_->picked;
}
const std::vector<Vec2>& RelayStrategy::notFound() const {
  return impl_->missing;
}

}  // namespace swarmplan
