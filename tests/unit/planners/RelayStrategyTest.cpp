// RelayStrategy without the simulator: the 3- and 6-rover layouts of the seed's figures (and
// any N), who wants which cube, where cubes are left, the queue with its claims, and the role
// change of a search rover that finishes; a team sharing a run's PartitionMemo plans exactly
// as rovers planning alone.

#include <gtest/gtest.h>

#include <algorithm>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/partition/PartitionMemo.hpp"
#include "swarmplan/planners/strategies/RelayStrategy.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"

using namespace swarmplan;

namespace {

Field arena(const char* preset) {
  return buildArena(arenaPreset(preset).arena, 1, preset);
}

std::vector<std::unique_ptr<RelayStrategy>> team(const Field& field, int n,
                                                 const RelayParams& p = {},
                                                 std::shared_ptr<PartitionMemo> memo = nullptr) {
  std::vector<std::unique_ptr<RelayStrategy>> out;
  const std::vector<Pose2> starts = swarmathonStartPoses(n);
  for (int i = 0; i < n; ++i) {
    StrategySetup s;
    s.id = RoverId{i};
    s.swarmSize = n;
    s.seed = 7;
    s.field = &field;
    s.start = starts[static_cast<std::size_t>(i)];
    s.partitionMemo = memo;
    out.push_back(std::make_unique<RelayStrategy>(s, p));
  }
  return out;
}

SearchContext at(int id, const Vec2& p, double t = 0.0) {
  SearchContext c;
  c.id = RoverId{id};
  c.now = SimTime{t};
  c.pose = Pose2{p, 0.0};
  return c;
}

Box2 boundsOf(const std::vector<PolygonWithHoles>& pieces) {
  Box2 b = bounds(pieces.front().outer);
  for (const auto& q : pieces) {
    b.min = b.min.cwiseMin(bounds(q.outer).min);
    b.max = b.max.cwiseMax(bounds(q.outer).max);
  }
  return b;
}

struct Counts {
  int search = 0, dropoff = 0, west = 0, east = 0;
};

Counts layoutOf(const std::vector<std::unique_ptr<RelayStrategy>>& rovers) {
  Counts c;
  const Box2 band = bounds(rovers.front()->band().outer);
  for (const auto& r : rovers) {
    EXPECT_EQ(r->band().outer, rovers.front()->band().outer);  // everyone has the same band
    const Box2 b = boundsOf(r->part());
    if (r->role() == RelayStrategy::Role::Search) {
      ++c.search;
      if (b.max.x() <= band.min.x() + 1e-9) ++c.west;
      if (b.min.x() >= band.max.x() - 1e-9) ++c.east;
    } else {
      ++c.dropoff;
      EXPECT_GE(b.min.x(), band.min.x() - 1e-9);  // drop-off parts lie in the band
      EXPECT_LE(b.max.x(), band.max.x() + 1e-9);
    }
  }
  return c;
}

TEST(RelayStrategy, ThreeRoversOneSearchRoverEachSideOneDropoffRover) {
  const Field f = arena("swarmathon-prelim");
  const auto rovers = team(f, 3);
  const Counts c = layoutOf(rovers);
  EXPECT_EQ(c.search, 2);
  EXPECT_EQ(c.dropoff, 1);
  EXPECT_EQ(c.west, 1);
  EXPECT_EQ(c.east, 1);
  // The band is the central third, and the north starter (rover 2) works it.
  const Box2 band = bounds(rovers[0]->band().outer);
  EXPECT_NEAR(band.max.x() - band.min.x(), 15.0 / 3.0, 1e-9);
  EXPECT_EQ(rovers[2]->role(), RelayStrategy::Role::Dropoff);
}

TEST(RelayStrategy, SixRoversTwoSearchStripsEachSideTwoDropoffRovers) {
  const Field f = arena("swarmathon-final");
  const auto rovers = team(f, 6);
  const Counts c = layoutOf(rovers);
  EXPECT_EQ(c.search, 4);
  EXPECT_EQ(c.dropoff, 2);
  EXPECT_EQ(c.west, 2);
  EXPECT_EQ(c.east, 2);
  for (const auto& r : rovers) EXPECT_EQ(r->dropoffRovers(), 2);
}

TEST(RelayStrategy, AnyNHasSearchAndDropoffRoles) {
  const Field f = arena("swarmathon-final");
  for (int n : {1, 2, 4, 9}) {
    const auto rovers = team(f, n);
    const Counts c = layoutOf(rovers);
    EXPECT_EQ(c.search + c.dropoff, n);
    EXPECT_GE(c.search, 1) << n;
    EXPECT_EQ(c.dropoff, n == 1 ? 0 : std::max(1, (n + 1) / 3)) << n;
  }
}

TEST(RelayStrategy, SearchRoversLeaveCubesAtTheBandEdgeAndIgnoreBandCubes) {
  const Field f = arena("swarmathon-prelim");
  auto rovers = team(f, 3);
  const RelayParams p;
  const Box2 band = bounds(rovers[0]->band().outer);
  RelayStrategy* west = nullptr;
  RelayStrategy* east = nullptr;
  for (auto& r : rovers) {
    if (r->role() != RelayStrategy::Role::Search) continue;
    (boundsOf(r->part()).max.x() <= band.min.x() + 1e-9 ? west : east) = r.get();
  }
  ASSERT_NE(west, nullptr);
  ASSERT_NE(east, nullptr);
  const SearchContext w = at(0, Vec2(-5.0, 3.2));
  const std::optional<Vec2> dw = west->deliveryPoint(w);
  ASSERT_TRUE(dw.has_value());
  EXPECT_NEAR(dw->x(), band.min.x() + p.edgeOffset, 1e-9);
  EXPECT_NEAR(dw->y(), 3.2, 1e-9);
  const std::optional<Vec2> de = east->deliveryPoint(at(1, Vec2(6.0, -7.2)));
  ASSERT_TRUE(de.has_value());
  EXPECT_NEAR(de->x(), band.max.x() - p.edgeOffset, 1e-9);
  EXPECT_GE(f.clearance(*de), p.legs.inset);  // clamped away from the wall
  EXPECT_TRUE(west->wantsCube(w, Vec2(-4.0, 1.0)));
  EXPECT_FALSE(west->wantsCube(w, Vec2(-2.0, 1.0)));  // in the band: for the drop-off rovers
  EXPECT_TRUE(rovers[2]->wantsCube(w, Vec2(-2.0, 1.0)));
  EXPECT_FALSE(rovers[2]->wantsCube(w, Vec2(-4.0, 1.0)));
  EXPECT_FALSE(rovers[2]->deliveryPoint(w).has_value());  // drop-off rovers go home
}

// Delivers every announcement of `from` to every other rover.
void relayAnnouncements(std::vector<std::unique_ptr<RelayStrategy>>& rovers, int from, double t) {
  std::vector<TeamEvent> out;
  rovers[static_cast<std::size_t>(from)]->takeAnnouncements(out);
  for (TeamEvent& e : out) {
    e.from = RoverId{from};
    e.sent = SimTime{t};
    for (std::size_t i = 0; i < rovers.size(); ++i)
      if (static_cast<int>(i) != from)
        rovers[i]->onTeamEvent(at(static_cast<int>(i), Vec2::Zero(), t), e);
  }
}

TEST(RelayStrategy, DropoffRoversWorkTheQueueNearestFirstWithClaims) {
  const Field f = arena("swarmathon-final");
  auto rovers = team(f, 6);
  std::vector<int> search, dropoff;
  for (int i = 0; i < 6; ++i)
    (rovers[static_cast<std::size_t>(i)]->role() == RelayStrategy::Role::Search ? search : dropoff)
        .push_back(i);
  ASSERT_EQ(dropoff.size(), 2u);
  const int s = search.front();
  const Vec2 near(-3.4, 1.0), far(-3.4, -6.0);
  rovers[static_cast<std::size_t>(s)]->onCubeLeft(at(s, near), near);
  rovers[static_cast<std::size_t>(s)]->onCubeLeft(at(s, far), far);
  relayAnnouncements(rovers, s, 1.0);
  for (const auto& r : rovers) EXPECT_EQ(r->queue().size(), 2u);
  // Both drop-off rovers stand by the band's west edge; both go for the nearer cube at once.
  const int a = dropoff[0], b = dropoff[1];
  const SearchProposal pa =
      rovers[static_cast<std::size_t>(a)]->nextWaypoint(at(a, Vec2(-2.0, 0.5), 2.0));
  const SearchProposal pb =
      rovers[static_cast<std::size_t>(b)]->nextWaypoint(at(b, Vec2(-2.0, 0.6), 2.0));
  EXPECT_EQ(pa.waypoint, near);
  EXPECT_EQ(pb.waypoint, near);
  relayAnnouncements(rovers, a, 2.0);
  relayAnnouncements(rovers, b, 2.0);
  // The lower id keeps it; the other turns to the next one.
  EXPECT_EQ(rovers[static_cast<std::size_t>(a)]->nextWaypoint(at(a, Vec2(-2.5, 0.6), 3.0)).waypoint,
            near);
  EXPECT_EQ(rovers[static_cast<std::size_t>(b)]->nextWaypoint(at(b, Vec2(-2.5, 0.6), 3.0)).waypoint,
            far);
  // a picks the cube up: the Pickup (sent by its behaviour) takes it off everyone's queue.
  rovers[static_cast<std::size_t>(a)]->onPickup(at(a, near, 4.0), near + Vec2(0.05, 0.0));
  TeamEvent pick;
  pick.kind = TeamEvent::Kind::Pickup;
  pick.from = RoverId{a};
  pick.sent = SimTime{4.0};
  pick.point = near + Vec2(0.05, 0.0);
  for (int i = 0; i < 6; ++i)
    if (i != a) rovers[static_cast<std::size_t>(i)]->onTeamEvent(at(i, Vec2::Zero(), 4.0), pick);
  for (const auto& r : rovers) {
    ASSERT_EQ(r->queue().size(), 1u);
    EXPECT_EQ(r->queue().front(), far);
    EXPECT_EQ(r->picked().size(), 1u);
  }
  // b arrives at the far one and finds nothing: it looks round the point (four points
  // 0.6 m away), then drops it everywhere.
  Vec2 pos = far + Vec2(0.1, 0.0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(rovers[0]->queue().size(), 1u) << k;
    const SearchProposal look =
        rovers[static_cast<std::size_t>(b)]->nextWaypoint(at(b, pos, 60.0 + k));
    if (k < 4) {
      EXPECT_NEAR((look.waypoint - far).norm(), 0.6, 1e-9) << k;
    }
    pos = look.waypoint;
    relayAnnouncements(rovers, b, 60.0 + k);
  }
  for (const auto& r : rovers) {
    EXPECT_TRUE(r->queue().empty());
    EXPECT_EQ(r->notFound().size(), 1u);
  }
  // With nothing queued, drop-off rovers search their share of the band at random.
  const Box2 band = bounds(rovers[0]->band().outer);
  for (int k = 0; k < 20; ++k) {
    const Vec2 w = rovers[static_cast<std::size_t>(a)]
                       ->nextWaypoint(at(a, Vec2(-2.0, 3.0), 61.0 + k))
                       .waypoint;
    EXPECT_GE(w.x(), band.min.x() - 1e-9);
    EXPECT_LE(w.x(), band.max.x() + 1e-9);
    EXPECT_GE(f.clearance(w), RelayParams{}.legs.inset - 1e-9);
  }
}

TEST(RelayStrategy, AFinishedSearchRoverBecomesADropoffRoverAndTheBandIsSplitAgain) {
  const Field f = arena("swarmathon-prelim");
  auto rovers = team(f, 3);
  int s = -1;
  for (int i = 0; i < 3; ++i)
    if (rovers[static_cast<std::size_t>(i)]->role() == RelayStrategy::Role::Search) s = i;
  ASSERT_GE(s, 0);
  const double bandArea = area(rovers[0]->band());
  auto partArea = [](const RelayStrategy& r) {
    double a = 0.0;
    for (const auto& q : r.part()) a += area(q);
    return a;
  };
  EXPECT_NEAR(partArea(*rovers[2]), bandArea, 1e-6 * bandArea);
  // Teleport rover s along its path until it runs out.
  Vec2 pos = swarmathonStartPoses(3)[static_cast<std::size_t>(s)].position;
  for (int k = 0;
       k < 10000 && rovers[static_cast<std::size_t>(s)]->role() == RelayStrategy::Role::Search;
       ++k) {
    const SearchProposal p = rovers[static_cast<std::size_t>(s)]->nextWaypoint(at(s, pos, k));
    pos = p.waypoint;
  }
  ASSERT_EQ(rovers[static_cast<std::size_t>(s)]->role(), RelayStrategy::Role::Dropoff);
  relayAnnouncements(rovers, s, 10001.0);
  for (const auto& r : rovers) EXPECT_EQ(r->dropoffRovers(), 2);
  EXPECT_NEAR(partArea(*rovers[2]) + partArea(*rovers[static_cast<std::size_t>(s)]), bandArea,
              1e-6 * bandArea);
  EXPECT_NEAR(partArea(*rovers[2]), 0.5 * bandArea, 1e-6 * bandArea);
}

TEST(RelayStrategy, ATeamSharingAMemoPlansAsRoversAlone) {
  const Field f = arena("swarmathon-final");
  const int n = 9;
  auto memo = std::make_shared<PartitionMemo>();
  auto shared = team(f, n, {}, memo);
  auto alone = team(f, n);
  EXPECT_GE(memo->reused(), static_cast<std::size_t>(n - 1));  // one layout for the team
  auto expectSame = [&] {
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      EXPECT_EQ(shared[k]->role(), alone[k]->role()) << i;
      EXPECT_TRUE(shared[k]->part() == alone[k]->part()) << i;
      EXPECT_TRUE(shared[k]->band() == alone[k]->band()) << i;
      EXPECT_EQ(shared[k]->dropoffRovers(), alone[k]->dropoffRovers()) << i;
    }
  };
  expectSame();
  // A search rover finishes and joins the band: every drop-off rover splits it again.
  int s = -1;
  for (int i = 0; i < n && s < 0; ++i)
    if (alone[static_cast<std::size_t>(i)]->role() == RelayStrategy::Role::Search) s = i;
  ASSERT_GE(s, 0);
  const std::size_t reusedBefore = memo->reused();
  for (auto* rovers : {&shared, &alone}) {
    Vec2 pos = swarmathonStartPoses(n)[static_cast<std::size_t>(s)].position;
    auto& r = (*rovers)[static_cast<std::size_t>(s)];
    for (int k = 0; k < 20000 && r->role() == RelayStrategy::Role::Search; ++k)
      pos = r->nextWaypoint(at(s, pos, k)).waypoint;
    ASSERT_EQ(r->role(), RelayStrategy::Role::Dropoff);
    relayAnnouncements(*rovers, s, 20001.0);
  }
  expectSame();
  EXPECT_GT(memo->reused(), reusedBefore);  // the new split was shared
}

TEST(RelayStrategy, IsRegistered) {
  StrategyRegistry reg = builtinStrategies();
  ParameterTable t;
  const auto values = reg.get("relay").defaults();
  values->describe(t, "strategy.");
  for (const char* name : {"strategy.band_fraction", "strategy.dropoff_rovers",
                           "strategy.edge_offset", "strategy.claim_timeout"})
    EXPECT_TRUE(t.has(name)) << name;
  StrategySetup noField;
  EXPECT_THROW(RelayStrategy(noField, RelayParams{}), InputError);
}

}  // namespace
