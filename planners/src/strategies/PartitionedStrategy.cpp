#include "swarmplan/planners/strategies/PartitionedStrategy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "PartitionedSweep.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/partition/Partition.hpp"
#include "swarmplan/planners/partition/PartitionMemo.hpp"

namespace swarmplan {

namespace {

constexpr int kEpochStride = 1 << 20;  ///< Claim value = epoch * kEpochStride + waypoint index
constexpr double kNever = std::numeric_limits<double>::infinity();

const Field& requireField(const StrategySetup& setup) {
  if (setup.field == nullptr) throw InputError("partitioned: the strategy needs the known field");
  return *setup.field;
}

}  // namespace

void PartitionedParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "method", &method, "partition method: sectors, strips or balanced");
  legs.describe(t, p);
  t.add(p + "zone_clearance", &zoneClearance, "m",
        "clearance round the collection zone that is not swept", 0, 100);
  t.add(p + "peer_timeout", &peerTimeout, "s",
        "a rover silent (no pose broadcast) this long has stopped: re-partition", 0.5, 1e6);
  t.add(p + "sync_delay", &syncDelay, "s",
        "a re-partition triggered at T is computed at T + this, from what was said up to T", 0,
        1e3);
  t.add(p + "min_part_area", &minPartArea, "m^2",
        "a re-partition makes at most (unswept area / this) parts", 1e-3, 1e6);
  t.add(p + "repeat", &repeat, "sweep the field again once it has all been swept");
}

struct PartitionedStrategy::Impl {
  PartitionedParams params;
  PartitionMethod method = PartitionMethod::Sectors;
  Field field;
  // The run's field (this strategy's `field` is a copy of it) and the run's memo: every rover
  // starts from the same split of it, computed once.
  const Field* fieldSource = nullptr;
  std::shared_ptr<PartitionMemo> memo;
  int self = 0;
  int n = 1;
  std::vector<Pose2> starts;
  std::vector<PolygonWithHoles> keep;

  struct Epoch {
    double time = 0.0;
    std::vector<std::vector<PolygonWithHoles>> parts;  ///< per rover; empty: no part
    std::vector<bool> alive;
    std::vector<Vec2> path;  ///< this rover's path over its part
  };
  std::vector<Epoch> epochs;
  std::size_t sweepBase = 0;  ///< epochs before this are forgotten (a fresh sweep)

  /// A waypoint completed, as its rover reported it: 32 bytes, since every rover keeps every
  /// report it hears (n rovers' reports, n times over).
  struct Report {
    double sent = 0.0;
    double x = 0.0, y = 0.0;  ///< the waypoint
    int epoch = 0;
    int index = 0;
    [[nodiscard]] Vec2 point() const { return {x, y}; }
  };
  /// Per rover, its reports in the order heard: a re-partition looks up each rover's, which
  /// must not cost every rover's.
  std::vector<std::vector<Report>> reportsBy;
  void addReport(int rover, int epoch, int index, double sent, const Vec2& point) {
    reportsBy[static_cast<std::size_t>(rover)].push_back(
        Report{sent, point.x(), point.y(), epoch, index});
  }
  std::vector<double> lastPose;  ///< per rover: send time of its latest PeerPose
  std::vector<double> deadAt;    ///< per rover: trigger time of its silence, kNever if alive
  /// At most the earliest silence trigger (lastPose + peer_timeout) of any rover not yet dead:
  /// checkSilence() has nothing to do before it. A lower bound, since poses only move it later.
  double silenceBound = 0.0;

  enum class Cause { PartDone = 0, Silence = 1 };
  struct Candidate {
    double time = 0.0;
    Cause cause = Cause::PartDone;
    int rover = 0;
    int epoch = 0;
  };
  std::vector<Candidate> candidates;

  sweep::SweepCursor cursor;
  int cursorEpoch = 0;
  bool doneAnnounced = false;
  std::optional<Vec2> lastPickup;
  std::vector<TeamEvent> outbox;

  Impl(const StrategySetup& setup, const PartitionedParams& p)
      : params(p), field(requireField(setup)), fieldSource(setup.field), memo(setup.partitionMemo) {
    try {
      method = parsePartitionMethod(p.method);
    } catch (const UnknownNameError& e) {
      throw UnknownNameError(std::string("partitioned: strategy.method: ") + e.what());
    }
    if (!(p.legs.swath > 0.0) || !(p.legs.maxLeg > 0.0) || !(p.minPartArea > 0.0) ||
        p.legs.inset < 0.0 || p.zoneClearance < 0.0)
      throw InputError(
          "partitioned: swath, max_leg and min_part_area must be > 0, inset and "
          "zone_clearance >= 0");
    n = std::max(1, setup.swarmSize);
    self = std::clamp(setup.id.value, 0, n - 1);
    starts = swarmathonStartPoses(n);
    keep = sweep::keepOut(field, p.legs.inset, p.zoneClearance);
    cursor = sweep::SweepCursor(p.legs.reachTolerance, p.legs.maxRetries);
    lastPose.assign(static_cast<std::size_t>(n), 0.0);
    reportsBy.assign(static_cast<std::size_t>(n), {});
    deadAt.assign(static_cast<std::size_t>(n), kNever);
    createEpoch(0.0);
  }

  [[nodiscard]] bool aliveAt(int r, double t) const {
    return r == self || deadAt[static_cast<std::size_t>(r)] > t;
  }

  /// The waypoint of rover r's latest report sent by t, else its start.
  [[nodiscard]] Vec2 positionAt(int r, double t) const {
    const Report* best = nullptr;
    for (const Report& rep : reportsBy[static_cast<std::size_t>(r)]) {
      if (rep.sent > t || rep.epoch >= static_cast<int>(epochs.size())) continue;
      if (best == nullptr ||
          std::tie(rep.sent, rep.epoch, rep.index) > std::tie(best->sent, best->epoch, best->index))
        best = &rep;
    }
    if (best != nullptr) return best->point();
    return starts[static_cast<std::size_t>(r)].position;
  }

  /// Every path prefix reported swept by t, since the current sweep began: per rover and
  /// epoch, the reported waypoints in path order (every waypoint completed is reported, so
  /// they are the path's prefix), collinear runs merged (fewer polygons to join).
  [[nodiscard]] std::vector<std::vector<Vec2>> sweptBy(double t) const {
    std::vector<std::vector<Vec2>> out;
    for (std::size_t e = sweepBase; e < epochs.size(); ++e) {
      for (int r = 0; r < n; ++r) {
        std::vector<std::pair<int, Vec2>> done;
        for (const Report& rep : reportsBy[static_cast<std::size_t>(r)]) {
          if (rep.epoch == static_cast<int>(e) && rep.sent <= t)
            done.emplace_back(rep.index, rep.point());
        }
        if (done.empty()) continue;
        std::sort(done.begin(), done.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<Vec2> line;
        int last = -1;
        for (const auto& [index, point] : done) {
          if (index == last) continue;
          last = index;
          if (line.size() >= 2) {
            const Vec2 a = line[line.size() - 2], b = line.back();
            const Vec2 u = b - a, v = point - b;
            if (std::abs(cross(u, v)) <= 1e-9 * u.norm() * v.norm() && u.dot(v) > 0.0) {
              line.back() = point;  // straight on: one longer segment
              continue;
            }
          }
          line.push_back(point);
        }
        out.push_back(std::move(line));
      }
    }
    return out;
  }

  [[nodiscard]] PartitionPlan partitionAmong(const std::vector<std::vector<Vec2>>& swept,
                                             const std::vector<int>& ids, double t) const {
    PartitionOptions options;
    options.method = method;
    options.swathWidth = params.legs.swath;
    SweptArea area;
    area.polygons = keep;
    area.paths = swept;
    area.pathWidth = params.legs.swath;
    std::vector<int> chosen = ids;
    for (int attempt = 0; attempt < 2; ++attempt) {
      std::vector<Pose2> poses;
      for (int r : chosen) poses.push_back(Pose2{positionAt(r, t), 0.0});
      PartitionPlan plan = memo ? memo->repartition(*fieldSource, area, poses, options)
                                : repartition(field, area, poses, options);
      double left = 0.0;
      for (const Part& part : plan.parts) left += part.area;
      const auto most =
          static_cast<std::size_t>(std::max(1.0, std::floor(left / params.minPartArea)));
      if (plan.parts.size() <= most || attempt == 1) {
        for (Part& part : plan.parts) part.rover = chosen[static_cast<std::size_t>(part.rover)];
        return plan;
      }
      chosen.resize(most);  // the lowest ids, so that every rover drops the same ones
    }
    return {};
  }

  void createEpoch(double t) {
    Epoch epoch;
    epoch.time = t;
    epoch.parts.assign(static_cast<std::size_t>(n), {});
    std::vector<int> ids;
    for (int r = 0; r < n; ++r) {
      epoch.alive.push_back(aliveAt(r, t));
      if (epoch.alive.back()) ids.push_back(r);
    }
    PartitionPlan plan;
    try {
      plan = partitionAmong(sweptBy(t), ids, t);
      if (plan.parts.empty() && params.repeat && !epochs.empty()) {
        sweepBase = epochs.size();  // everything swept: start again with the whole region
        plan = partitionAmong({}, ids, t);
      }
    } catch (const InputError&) {
      plan = {};  // the remainder cannot be split (slivers): nothing to sweep in this epoch
    }
    for (const Part& part : plan.parts)
      epoch.parts[static_cast<std::size_t>(part.rover)] = part.pieces;
    // Only this rover's path is planned: the others' progress arrives as the points they
    // completed.
    const auto& mine = epoch.parts[static_cast<std::size_t>(self)];
    if (!mine.empty()) {
      try {
        epoch.path =
            sweep::sweepPath(mine, params.legs.swath, params.legs.maxLeg, positionAt(self, t));
      } catch (const InputError&) {
        // A degenerate piece: nothing to sweep in this epoch.
      }
    }
    epochs.push_back(std::move(epoch));
    cursor.reset(epochs.back().path);
    cursorEpoch = static_cast<int>(epochs.size()) - 1;
    doneAnnounced = false;
  }

  // Called on every event heard (n rovers hearing n rovers' poses): the scan of every rover
  // runs only when the bound says some rover may have fallen silent by now, and the scan sets
  // the bound again (the same rovers found, in the same order, as a scan on every call).
  void checkSilence(double now) {
    if (silenceBound > now) return;
    double bound = kNever;
    for (int r = 0; r < n; ++r) {
      if (r == self || deadAt[static_cast<std::size_t>(r)] != kNever) continue;
      const double t = lastPose[static_cast<std::size_t>(r)] + params.peerTimeout;
      if (t > now) {
        bound = std::min(bound, t);
        continue;
      }
      deadAt[static_cast<std::size_t>(r)] = t;
      candidates.push_back(Candidate{t, Cause::Silence, r, 0});
    }
    silenceBound = bound;
  }

  void applyDue(double now) {
    for (;;) {
      double first = kNever;
      for (const Candidate& c : candidates) first = std::min(first, c.time);
      if (first == kNever || first + params.syncDelay > now) return;
      bool trigger = false;
      const int current = static_cast<int>(epochs.size()) - 1;
      const bool late = first <= epochs.back().time;  // heard after its epoch was made
      for (const Candidate& c : candidates) {
        if (c.time != first || late) continue;
        if (c.cause == Cause::Silence || c.epoch == current) trigger = true;
      }
      candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                      [&](const Candidate& c) { return c.time == first; }),
                       candidates.end());
      if (trigger) createEpoch(first);
    }
  }

  void tick(double now) {
    checkSilence(now);
    applyDue(now);
  }

  void report(double now) {
    const int index = cursor.completed();
    if (index < 0) return;
    TeamEvent e;
    e.kind = TeamEvent::Kind::Claim;
    e.value = cursorEpoch * kEpochStride + index;
    e.point = cursor.path()[static_cast<std::size_t>(index)];
    addReport(self, cursorEpoch, index, now, e.point);
    outbox.push_back(e);
  }
};

PartitionedStrategy::PartitionedStrategy(const StrategySetup& setup,
                                         const PartitionedParams& params)
    : impl_(std::make_unique<Impl>(setup, params)) {}
PartitionedStrategy::~PartitionedStrategy() = default;
PartitionedStrategy::PartitionedStrategy(PartitionedStrategy&&) noexcept = default;
PartitionedStrategy& PartitionedStrategy::operator=(PartitionedStrategy&&) noexcept = default;

SearchProposal PartitionedStrategy::nextWaypoint(const SearchContext& ctx) {
  Impl& m = *impl_;
  m.tick(ctx.now.seconds);
  const int before = m.cursor.completed();
  const std::optional<Vec2> target = m.cursor.propose(ctx.pose.position);
  if (m.cursor.completed() != before) m.report(ctx.now.seconds);
  if (target) return {*target, false};
  if (!m.cursor.path().empty() && !m.doneAnnounced) {
    m.doneAnnounced = true;
    TeamEvent e;
    e.kind = TeamEvent::Kind::PartDone;
    e.value = m.cursorEpoch;
    e.point = ctx.pose.position;
    m.outbox.push_back(e);
    m.candidates.push_back(
        Impl::Candidate{ctx.now.seconds, Impl::Cause::PartDone, m.self, m.cursorEpoch});
  }
  return {ctx.pose.position, true};
}

void PartitionedStrategy::onPickup(const SearchContext& /*ctx*/, const Vec2& where) {
  impl_->lastPickup = where;
}

std::optional<Vec2> PartitionedStrategy::resumeTarget(const SearchContext& ctx) {
  Impl& m = *impl_;
  m.tick(ctx.now.seconds);
  if (!m.lastPickup) return std::nullopt;
  const std::optional<Vec2> at = m.cursor.resumePoint(*m.lastPickup);
  m.lastPickup.reset();
  return at;
}

void PartitionedStrategy::onTeamEvent(const SearchContext& ctx, const TeamEvent& event) {
  Impl& m = *impl_;
  const int from = event.from.value;
  if (from >= 0 && from < m.n && from != m.self) {
    const auto r = static_cast<std::size_t>(from);
    switch (event.kind) {
      case TeamEvent::Kind::PeerPose:
        m.lastPose[r] = std::max(m.lastPose[r], event.sent.seconds);
        break;
      case TeamEvent::Kind::Claim:
        if (event.value >= 0)
          m.addReport(from, event.value / kEpochStride, event.value % kEpochStride,
                      event.sent.seconds, event.point);
        break;
      case TeamEvent::Kind::PartDone:
        m.candidates.push_back(
            Impl::Candidate{event.sent.seconds, Impl::Cause::PartDone, from, event.value});
        break;
      default:
        break;
    }
  }
  m.tick(ctx.now.seconds);
}

void PartitionedStrategy::takeAnnouncements(std::vector<TeamEvent>& out) {
  for (TeamEvent& e : impl_->outbox) out.push_back(std::move(e));
  impl_->outbox.clear();
}

int PartitionedStrategy::epochCount() const {
  return static_cast<int>(impl_->epochs.size());
}

PartitionedStrategy::EpochView PartitionedStrategy::epoch(int index) const {
  const Impl::Epoch& e = impl_->epochs.at(static_cast<std::size_t>(index));
  return EpochView{e.time, e.parts, e.alive, e.path};
}

}  // namespace swarmplan
