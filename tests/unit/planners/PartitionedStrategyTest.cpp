// PartitionedStrategy without the simulator: rovers that exchange their announcements through
// a lossless in-test "bus" and teleport to each waypoint. The first plan is a partition of the
// sweep region; every rover builds the same record; a rover that finishes or falls silent
// starts a re-partition of what is left, and a re-partition covers what was left.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/partition/PartitionMemo.hpp"
#include "swarmplan/planners/strategies/PartitionedStrategy.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"

using namespace swarmplan;

namespace {

Field prelim() {
  return buildArena(arenaPreset("swarmathon-prelim").arena, 1, "prelim");
}

struct Swarm {
  Field field;
  PartitionedParams params;
  std::vector<std::unique_ptr<PartitionedStrategy>> rovers;
  std::vector<Vec2> at;
  std::vector<bool> stopped;
  std::vector<std::vector<Vec2>> driven;  // waypoints each rover reached, in order

  // The in-test bus delivers a second later; sync_delay must exceed that plus one step.
  static PartitionedParams withDelay(PartitionedParams p) {
    p.syncDelay = 2.0;
    return p;
  }
  Swarm(int n, PartitionedParams p = {}, std::shared_ptr<PartitionMemo> memo = nullptr)
      : field(prelim()), params(withDelay(p)) {
    const std::vector<Pose2> starts = swarmathonStartPoses(n);
    for (int i = 0; i < n; ++i) {
      StrategySetup s;
      s.id = RoverId{i};
      s.swarmSize = n;
      s.field = &field;
      s.start = starts[static_cast<std::size_t>(i)];
      s.partitionMemo = memo;
      rovers.push_back(std::make_unique<PartitionedStrategy>(s, params));
      at.push_back(starts[static_cast<std::size_t>(i)].position);
    }
    stopped.assign(static_cast<std::size_t>(n), false);
    driven.assign(static_cast<std::size_t>(n), {});
  }

  SearchContext ctx(int i, double t) const {
    SearchContext c;
    c.id = RoverId{i};
    c.swarmSize = static_cast<int>(rovers.size());
    c.now = SimTime{t};
    c.pose = Pose2{at[static_cast<std::size_t>(i)], 0.0};
    return c;
  }

  // One second: every live rover hears what was said, then (if `move`) takes one waypoint
  // and jumps to it, then says its pose and announcements.
  std::vector<std::pair<int, TeamEvent>> pending;
  void second(double t, const std::function<bool(int)>& move) {
    std::vector<std::pair<int, TeamEvent>> heard;
    heard.swap(pending);
    for (int i = 0; i < static_cast<int>(rovers.size()); ++i) {
      if (stopped[static_cast<std::size_t>(i)]) continue;
      for (const auto& [from, e] : heard)
        if (from != i) rovers[static_cast<std::size_t>(i)]->onTeamEvent(ctx(i, t), e);
    }
    for (int i = 0; i < static_cast<int>(rovers.size()); ++i) {
      if (stopped[static_cast<std::size_t>(i)]) continue;
      auto& r = *rovers[static_cast<std::size_t>(i)];
      if (move(i)) {
        const SearchProposal p = r.nextWaypoint(ctx(i, t));
        if (!p.finished) {
          at[static_cast<std::size_t>(i)] = p.waypoint;
          driven[static_cast<std::size_t>(i)].push_back(p.waypoint);
        }
      }
      TeamEvent pose;
      pose.kind = TeamEvent::Kind::PeerPose;
      pose.from = RoverId{i};
      pose.sent = SimTime{t};
      pose.point = at[static_cast<std::size_t>(i)];
      pending.emplace_back(i, pose);
      std::vector<TeamEvent> out;
      r.takeAnnouncements(out);
      for (TeamEvent& e : out) {
        e.from = RoverId{i};
        e.sent = SimTime{t};
        pending.emplace_back(i, e);
      }
    }
  }
};

// Every rover's own path in epoch e.
std::vector<std::vector<Vec2>> ownPaths(const Swarm& s, int e) {
  std::vector<std::vector<Vec2>> out;
  for (const auto& r : s.rovers) out.push_back(r->epoch(e).path);
  return out;
}

double pathLength(const std::vector<Vec2>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// Share of grid points of the sweep region within swath/2 of some path.
double covered(const Field& field, const std::vector<std::vector<Vec2>>& paths,
               const PartitionedParams& p) {
  long in = 0, hit = 0;
  const double keep = 0.5 * field.zone().side + p.zoneClearance;
  for (double x = field.bounds().min.x(); x <= field.bounds().max.x(); x += 0.1)
    for (double y = field.bounds().min.y(); y <= field.bounds().max.y(); y += 0.1) {
      const Vec2 q(x + 0.05, y + 0.05);
      if (!field.contains(q) || field.clearance(q) < p.legs.inset ||
          q.lpNorm<Eigen::Infinity>() < keep)
        continue;
      ++in;
      bool h = false;
      for (const auto& path : paths)
        for (std::size_t i = 0; i + 1 < path.size() && !h; ++i)
          h = distanceToSegment(q, path[i], path[i + 1]) <= 0.5 * p.legs.swath + 1e-9;
      hit += h ? 1 : 0;
    }
  return static_cast<double>(hit) / static_cast<double>(in);
}

TEST(PartitionedStrategy, FirstPlanSweepsTheRegionOnePathPerRoverForAnyN) {
  for (int n : {1, 3, 5}) {
    Swarm s(n);
    const auto e = s.rovers[0]->epoch(0);
    const auto paths = ownPaths(s, 0);
    ASSERT_EQ(static_cast<int>(e.parts.size()), n);
    for (int i = 0; i < n; ++i) {
      EXPECT_FALSE(paths[static_cast<std::size_t>(i)].empty()) << n << " rovers, rover " << i;
      EXPECT_FALSE(e.parts[static_cast<std::size_t>(i)].empty());
      EXPECT_TRUE(s.rovers[static_cast<std::size_t>(i)]->epoch(0).parts == e.parts);
      for (const Vec2& w : paths[static_cast<std::size_t>(i)]) {
        EXPECT_GE(s.field.clearance(w), s.params.legs.inset - 1e-6);
        EXPECT_GE(w.lpNorm<Eigen::Infinity>(), 0.5 + s.params.zoneClearance - 1e-6);
      }
      const auto& path = paths[static_cast<std::size_t>(i)];
      for (std::size_t k = 1; k < path.size(); ++k)
        EXPECT_LE((path[k] - path[k - 1]).norm(), s.params.legs.maxLeg + 1e-9);
    }
    EXPECT_GE(covered(s.field, paths, s.params), 0.97) << n << " rovers";
    // Equal-area parts: path lengths within a third of each other.
    double lo = 1e300, hi = 0.0;
    for (const auto& p : paths) {
      lo = std::min(lo, pathLength(p));
      hi = std::max(hi, pathLength(p));
    }
    EXPECT_LE(hi, 1.34 * lo) << n << " rovers";
  }
}

TEST(PartitionedStrategy, TheRoversOfOneRunComputeTheFirstPlanOnceAndPlanAsAlone) {
  // A run's memo (buildControllers gives one to every rover): one repartition for the swarm's
  // first plan instead of one per rover; and every rover's epoch and path are those of a swarm
  // whose rovers each computed alone, before and after a silent rover's re-partition.
  const int n = 7;
  auto memo = std::make_shared<PartitionMemo>();
  Swarm shared(n, {}, memo);
  EXPECT_EQ(memo->computed(), 1u);
  EXPECT_EQ(memo->reused(), static_cast<std::size_t>(n - 1));
  Swarm alone(n);
  for (Swarm* s : {&shared, &alone}) {
    s->stopped[3] = true;  // rover 3 falls silent from the start
    for (int t = 1; t <= 40; ++t) s->second(t, [](int) { return true; });
  }
  for (int i = 0; i < n; ++i) {
    if (i == 3) continue;
    const auto& a = *shared.rovers[static_cast<std::size_t>(i)];
    const auto& b = *alone.rovers[static_cast<std::size_t>(i)];
    ASSERT_EQ(a.epochCount(), b.epochCount()) << "rover " << i;
    for (int e = 0; e < a.epochCount(); ++e) {
      EXPECT_TRUE(a.epoch(e).parts == b.epoch(e).parts) << "rover " << i << " epoch " << e;
      EXPECT_EQ(a.epoch(e).path, b.epoch(e).path) << "rover " << i << " epoch " << e;
    }
    EXPECT_EQ(shared.driven[static_cast<std::size_t>(i)],
              alone.driven[static_cast<std::size_t>(i)]);
  }
  EXPECT_GT(shared.rovers[0]->epochCount(), 1);  // the silence was noticed: a re-partition
  EXPECT_GT(memo->reused(), static_cast<std::size_t>(n - 1));  // which the rovers shared too
}

TEST(PartitionedStrategy, MethodsAreSelectableAndBadParametersAreRejected) {
  for (const char* m : {"strips", "balanced"}) {
    PartitionedParams p;
    p.method = m;
    Swarm s(3, p);
    EXPECT_GE(covered(s.field, ownPaths(s, 0), p), 0.97) << m;
  }
  PartitionedParams bad;
  bad.method = "wedges";
  EXPECT_ANY_THROW(Swarm(3, bad));
  StrategySetup noField;
  EXPECT_THROW(PartitionedStrategy(noField, PartitionedParams{}), InputError);
}

TEST(PartitionedStrategy, ASilentRoverIsDetectedAndItsRestIsSweptByTheOthers) {
  Swarm s(3);
  auto always = [](int) { return true; };
  double t = 0.0;
  for (; t < 20.0; t += 1.0) s.second(t, always);
  s.stopped[1] = true;                      // its last pose was sent at t = 19
  std::vector<std::vector<Vec2>> reported;  // what each had reached when the trigger fired
  for (; t < 40.0; t += 1.0) {
    s.second(t, always);
    if (t == 19.0 + s.params.peerTimeout) reported = s.driven;
  }
  for (int i : {0, 2}) {
    const auto& r = *s.rovers[static_cast<std::size_t>(i)];
    ASSERT_EQ(r.epochCount(), 2) << "rover " << i;
    const auto e = r.epoch(1);
    EXPECT_DOUBLE_EQ(e.time, 19.0 + s.params.peerTimeout);
    EXPECT_FALSE(e.alive[1]);
    EXPECT_TRUE(e.parts[1].empty());
    EXPECT_FALSE(e.parts[static_cast<std::size_t>(i)].empty());
    EXPECT_FALSE(e.path.empty());
  }
  EXPECT_TRUE(s.rovers[0]->epoch(1).parts == s.rovers[2]->epoch(1).parts);
  // The new paths and everything already driven sweep the region again.
  const std::vector<std::vector<Vec2>> secondPlan = {s.rovers[0]->epoch(1).path,
                                                     s.rovers[2]->epoch(1).path};
  std::vector<std::vector<Vec2>> all = secondPlan;
  const auto firstPlan = ownPaths(s, 0);
  for (int i = 0; i < 3; ++i) {
    std::vector<Vec2> done;
    const auto& first = firstPlan[static_cast<std::size_t>(i)];
    // What rover i had reached of its first path when the trigger fired (teleporting: one
    // waypoint a second).
    const std::size_t k = std::min(first.size(), reported[static_cast<std::size_t>(i)].size());
    done.assign(first.begin(), first.begin() + static_cast<std::ptrdiff_t>(k));
    all.push_back(done);
  }
  EXPECT_GE(covered(s.field, all, s.params), 0.96);
  // The survivors' new paths are shorter in total than the three first paths (less is left).
  double before = 0.0, after = 0.0;
  for (const auto& p : firstPlan) before += pathLength(p);
  for (const auto& p : secondPlan) after += pathLength(p);
  EXPECT_LT(after, before);
}

TEST(PartitionedStrategy, RoversFallingSilentAtDifferentTimesAreEachDetectedOnTime) {
  // The silence check skips its scan until the earliest deadline of a rover still heard: each
  // rover's silence must still be noticed the moment its own deadline passes, whichever rovers
  // fell silent before or after it, and a rover heard again late is never taken for silent.
  Swarm s(6);
  auto always = [](int) { return true; };
  const double timeout = s.params.peerTimeout;
  // A re-partition triggered at T is made at the first second >= T + sync_delay.
  const double firstDue = std::ceil(19.0 + timeout + s.params.syncDelay);
  const double secondDue = std::ceil(25.0 + timeout + s.params.syncDelay);
  double t = 0.0;
  for (; t < 20.0; t += 1.0) s.second(t, always);
  s.stopped[4] = true;  // last pose at t = 19
  for (; t < 26.0; t += 1.0) s.second(t, always);
  s.stopped[1] = true;  // last pose at t = 25
  for (; t < secondDue + 10.0; t += 1.0) {
    s.second(t, always);
    const int expected = t < firstDue ? 1 : t < secondDue ? 2 : 3;
    EXPECT_EQ(s.rovers[0]->epochCount(), expected) << "at t = " << t;
  }
  for (int i : {0, 2, 3, 5}) {
    const auto& r = *s.rovers[static_cast<std::size_t>(i)];
    ASSERT_EQ(r.epochCount(), 3) << "rover " << i;
    EXPECT_DOUBLE_EQ(r.epoch(1).time, 19.0 + timeout) << "rover " << i;
    EXPECT_FALSE(r.epoch(1).alive[4]);
    EXPECT_TRUE(r.epoch(1).alive[1]);
    EXPECT_DOUBLE_EQ(r.epoch(2).time, 25.0 + timeout) << "rover " << i;
    EXPECT_FALSE(r.epoch(2).alive[1]);
    for (int j : {0, 2, 3, 5}) EXPECT_TRUE(r.epoch(2).alive[static_cast<std::size_t>(j)]);
  }
}

TEST(PartitionedStrategy, AFinishedRoverStartsTheSameRepartitionEverywhere) {
  // Rover 0 moves every second, the others every fourth: rover 0 finishes first.
  Swarm s(3);
  auto pace = [](double t) {
    return [t](int i) { return i == 0 || static_cast<int>(t) % 4 == 0; };
  };
  double t = 0.0;
  while (s.rovers[0]->epochCount() < 2 && t < 2000.0) {
    s.second(t, pace(t));
    t += 1.0;
  }
  ASSERT_EQ(s.rovers[0]->epochCount(), 2);
  for (int k = 0; k < 3; ++k) s.second(t + k, pace(t + k));
  const auto e = s.rovers[0]->epoch(1);
  for (int i : {1, 2}) {
    ASSERT_GE(s.rovers[static_cast<std::size_t>(i)]->epochCount(), 2);
    EXPECT_EQ(s.rovers[static_cast<std::size_t>(i)]->epoch(1).time, e.time);
    EXPECT_TRUE(s.rovers[static_cast<std::size_t>(i)]->epoch(1).parts == e.parts);
  }
  // Everyone alive gets a part of what the slow rovers had left.
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(e.parts[static_cast<std::size_t>(i)].empty()) << i;
    EXPECT_FALSE(s.rovers[static_cast<std::size_t>(i)]->epoch(1).path.empty()) << i;
  }
}

TEST(PartitionedStrategy, ResumesOnTheLegItLeftAndThenHeadsForTheSameWaypoint) {
  Swarm s(3);
  auto& r = *s.rovers[0];
  SearchContext c = s.ctx(0, 0.0);
  SearchProposal a = r.nextWaypoint(c);
  c.pose.position = a.waypoint;
  const SearchProposal b = r.nextWaypoint(c);
  ASSERT_FALSE(b.finished);
  // Half-way along the leg a -> b, a cube 0.4 m to the side is picked up and carried home.
  const Vec2 mid = 0.5 * (a.waypoint + b.waypoint);
  const Vec2 d = (b.waypoint - a.waypoint).normalized();
  const Vec2 cube = mid + 0.4 * Vec2(-d.y(), d.x());
  r.onPickup(c, cube);
  c.pose.position = Vec2(0.0, 0.9);  // at home
  const std::optional<Vec2> back = r.resumeTarget(c);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT(distanceToSegment(*back, a.waypoint, b.waypoint), 1e-9);
  EXPECT_LT((*back - mid).norm(), 1e-6);
  c.pose.position = *back;
  const SearchProposal next = r.nextWaypoint(c);
  EXPECT_EQ(next.waypoint, b.waypoint);
}

TEST(PartitionedStrategy, IsRegisteredWithItsParameters) {
  StrategyRegistry reg = builtinStrategies();
  ParameterTable t;
  const auto values = reg.get("partitioned").defaults();
  values->describe(t, "strategy.");
  for (const char* name : {"strategy.method", "strategy.swath", "strategy.inset",
                           "strategy.peer_timeout", "strategy.min_part_area"})
    EXPECT_TRUE(t.has(name)) << name;
}

}  // namespace
