// The oracle upper bound: the nearest cube no other rover holds a claim on, claims resolved the
// same way by every rover, legs that end where the camera sees the cube.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/strategies/OracleStrategy.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"

using namespace swarmplan;

namespace {

class FakeOracle final : public CubeOracle {
 public:
  std::vector<Vec2> cubes;
  void cubesOutsideZone(std::vector<Vec2>& out) const override {
    out.insert(out.end(), cubes.begin(), cubes.end());
  }
};

SearchContext at(const Vec2& p, double now = 0.0, int id = 0) {
  SearchContext ctx;
  ctx.id = RoverId{id};
  ctx.pose = Pose2{p, 0.0};
  ctx.now = SimTime{now};
  return ctx;
}

StrategySetup setupFor(const CubeOracle& /*truth: given to the constructor*/, int id = 0) {
  StrategySetup s;
  s.id = RoverId{id};
  return s;
}

TeamEvent claim(int by, const Vec2& point, double sent) {
  TeamEvent e;
  e.kind = TeamEvent::Kind::Claim;
  e.from = RoverId{by};
  e.sent = SimTime{sent};
  e.point = point;
  return e;
}

/// The cube a waypoint from `from` heads for: the waypoint lies on the segment towards it.
bool headsFor(const Vec2& from, const Vec2& waypoint, const Vec2& cube) {
  return distanceToSegment(waypoint, from, cube) < 1e-9 && (waypoint - from).norm() > 1e-9;
}

}  // namespace

TEST(OracleStrategy, GoesForTheNearestCubeAndClaimsIt) {
  FakeOracle oracle;
  const Vec2 a(1.5, 0.5), b(-2.0, 0.0), c(0.0, 3.0);  // 1.58 m, 2 m and 3 m from the origin
  oracle.cubes = {c, b, a};
  OracleStrategy s(setupFor(oracle), OracleParams{}, oracle);
  const Vec2 from(0.0, 0.0);
  const SearchProposal w = s.nextWaypoint(at(from, 5.0));
  ASSERT_FALSE(w.finished);
  ASSERT_TRUE(s.target().has_value());
  EXPECT_EQ(*s.target(), a);
  EXPECT_TRUE(headsFor(from, w.waypoint, a));
  // The last leg ends `standoff` short of the cube, facing it.
  EXPECT_NEAR((a - w.waypoint).norm(), OracleParams{}.standoff, 1e-9);
  std::vector<TeamEvent> out;
  s.takeAnnouncements(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, TeamEvent::Kind::Claim);
  EXPECT_EQ(out[0].point, a);
  // Asking again for the same cube does not claim it again.
  (void)s.nextWaypoint(at(from + Vec2(0.1, 0.0), 6.0));
  out.clear();
  s.takeAnnouncements(out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(s.hearsTeam());
}

TEST(OracleStrategy, SkipsCubesOtherRoversClaimedAndTheirLatestClaimReplacesTheOld) {
  FakeOracle oracle;
  const Vec2 a(1.0, 0.0), b(2.0, 0.0), c(3.0, 0.0);
  oracle.cubes = {a, b, c};
  OracleStrategy s(setupFor(oracle, 0), OracleParams{}, oracle);
  s.onTeamEvent(at({0, 0}, 1.0), claim(1, a, 1.0));
  s.onTeamEvent(at({0, 0}, 1.0), claim(2, b, 1.0));
  (void)s.nextWaypoint(at({0.0, 0.0}, 2.0));
  EXPECT_EQ(*s.target(), c);
  s.onTeamEvent(at({0, 0}, 3.0), claim(1, Vec2(9.0, 9.0), 3.0));  // rover 1 moved on: a is free
  (void)s.nextWaypoint(at({0.0, 0.0}, 4.0));
  EXPECT_EQ(*s.target(), a);
  // Claims older than claim_max_age are ignored: b's claim (t = 1 s) lapses after 300 s.
  OracleStrategy t(setupFor(oracle, 0), OracleParams{}, oracle);
  t.onTeamEvent(at({0, 0}, 1.0), claim(1, a, 1.0));
  (void)t.nextWaypoint(at({0.0, 0.0}, 100.0));
  EXPECT_EQ(*t.target(), b);
  (void)t.nextWaypoint(at({0.0, 0.0}, 302.0));
  EXPECT_EQ(*t.target(), a);
}

// Claims are looked up by cell (claim_radius a side): against the plain rule over every claim,
// with claims scattered round the cubes from inside to beyond the radius, on the cells' edges
// and exactly at the radius along an axis, fresh and lapsed, from many rovers.
TEST(OracleStrategy, ChoosesAsTheRuleOverEveryClaimDoesWhereverTheClaimsLie) {
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> coord(3.0, 9.0), unit(0.0, 1.0);
  OracleParams params;
  params.nearestRoverFirst = false;  // no peers: only the claims decide
  const double r = params.claimRadius, r2 = r * r;
  int claimedChoices = 0;
  for (int trial = 0; trial < 300; ++trial) {
    FakeOracle oracle;
    for (int k = 0; k < 30; ++k) {
      Vec2 c(coord(gen), coord(gen));
      if (k % 3 == 0) c = Vec2(std::round(c.x() / r) * r, std::round(c.y() / r) * r);  // an edge
      oracle.cubes.push_back(c);
    }
    OracleStrategy s(setupFor(oracle, 0), params, oracle);
    const double now = 400.0;
    std::vector<TeamEvent> claims;
    for (int by = 1; by <= 60; ++by) {
      const Vec2& near = oracle.cubes[static_cast<std::size_t>(gen() % oracle.cubes.size())];
      Vec2 p;
      switch (by % 4) {
        case 0:  // exactly the radius away along an axis
          p = near + Vec2(by % 8 == 0 ? r : -r, 0.0);
          break;
        default: {
          const double a = 6.283185307179586 * unit(gen), d = 2.0 * r * unit(gen);
          p = near + d * Vec2(std::cos(a), std::sin(a));
        }
      }
      const double sent = by % 5 == 0 ? now - params.claimMaxAge - 1.0 : now - 10.0 * unit(gen);
      claims.push_back(claim(by, p, sent));
      s.onTeamEvent(at({0, 0}, now), claims.back());
    }
    // The rule: the nearest cube with no fresh claim within the radius.
    const Vec2 from(0.0, 0.0);
    const Vec2* expected = nullptr;
    for (const Vec2& c : oracle.cubes) {
      bool claimed = false;
      for (const TeamEvent& e : claims)
        claimed = claimed ||
                  (now - e.sent.seconds <= params.claimMaxAge && (e.point - c).squaredNorm() <= r2);
      if (claimed) {
        ++claimedChoices;
        continue;
      }
      if (expected == nullptr || (c - from).squaredNorm() < (*expected - from).squaredNorm())
        expected = &c;
    }
    (void)s.nextWaypoint(at(from, now));
    ASSERT_TRUE(expected != nullptr);
    ASSERT_TRUE(s.target().has_value()) << trial;
    EXPECT_EQ(*s.target(), *expected) << "trial " << trial;
  }
  EXPECT_GT(claimedChoices, 1000);  // the claims did rule cubes out
}

// Two rovers that claimed the same cube agree on the winner: the earlier claim, and at the same
// time the lower rover id. The loser goes for the next nearest cube.
TEST(OracleStrategy, ClashingClaimsGoToTheEarlierThenTheLowerId) {
  FakeOracle oracle;
  const Vec2 a(1.0, 0.0), b(0.0, 2.0);
  oracle.cubes = {a, b};
  OracleStrategy low(setupFor(oracle, 1), OracleParams{}, oracle);
  OracleStrategy high(setupFor(oracle, 2), OracleParams{}, oracle);
  (void)low.nextWaypoint(at({0.0, 0.0}, 5.0, 1));
  (void)high.nextWaypoint(at({0.0, 0.0}, 5.0, 2));
  ASSERT_EQ(*low.target(), a);
  ASSERT_EQ(*high.target(), a);
  low.onTeamEvent(at({0, 0}, 5.1, 1), claim(2, a, 5.0));
  high.onTeamEvent(at({0, 0}, 5.1, 2), claim(1, a, 5.0));
  (void)low.nextWaypoint(at({0.1, 0.0}, 6.0, 1));
  (void)high.nextWaypoint(at({0.1, 0.0}, 6.0, 2));
  EXPECT_EQ(*low.target(), a);
  EXPECT_EQ(*high.target(), b);

  // The earlier claim holds even against a lower id.
  OracleStrategy first(setupFor(oracle, 3), OracleParams{}, oracle);
  (void)first.nextWaypoint(at({0.0, 0.0}, 5.0, 3));
  first.onTeamEvent(at({0, 0}, 7.1, 3), claim(0, a, 7.0));
  (void)first.nextWaypoint(at({0.1, 0.0}, 8.0, 3));
  EXPECT_EQ(*first.target(), a);
}

TEST(OracleStrategy, LongDrivesAreSplitIntoLegs) {
  FakeOracle oracle;
  const Vec2 far(5.0, 0.0);
  oracle.cubes = {far};
  OracleParams p;
  OracleStrategy s(setupFor(oracle), p, oracle);
  Vec2 pos(0.0, 0.0);
  std::vector<double> legs;
  for (int i = 0; i < 10 && (far - pos).norm() > p.standoff + 1e-6; ++i) {
    const Vec2 w = s.nextWaypoint(at(pos, i)).waypoint;
    ASSERT_TRUE(headsFor(pos, w, far));
    legs.push_back((w - pos).norm());
    pos = w;
  }
  // 5 m - 0.4 m standoff = 4.6 m: 2 + 2 + 0.6.
  ASSERT_EQ(legs.size(), 3u);
  EXPECT_NEAR(legs[0], 2.0, 1e-9);
  EXPECT_NEAR(legs[1], 2.0, 1e-9);
  EXPECT_NEAR(legs[2], 0.6, 1e-9);
}

// At the standoff without having seen the cube the rover drives onto it; after max_attempts
// arrivals it skips the cube for skip_time and takes the next; with nothing left it is finished.
TEST(OracleStrategy, UnseenCubesAreSkippedAndNothingLeftMeansFinished) {
  FakeOracle oracle;
  const Vec2 a(1.0, 0.0), b(-3.0, 0.0);
  oracle.cubes = {a, b};
  OracleParams p;
  OracleStrategy s(setupFor(oracle), p, oracle);
  (void)s.nextWaypoint(at({0.0, 0.0}, 0.0));
  const Vec2 standoff = a - Vec2(p.standoff, 0.0);
  EXPECT_EQ(s.nextWaypoint(at(standoff, 1.0)).waypoint, a);  // attempt 1: onto the cube
  EXPECT_EQ(s.nextWaypoint(at(a, 2.0)).waypoint, a);         // attempt 2
  (void)s.nextWaypoint(at(a, 3.0));                          // attempt 3: skip it
  EXPECT_EQ(*s.target(), b);
  (void)s.nextWaypoint(at(a, 3.0 + p.skipTime + 1.0));
  EXPECT_EQ(*s.target(), a) << "skipped for skip_time only";

  oracle.cubes.clear();
  const SearchProposal done = s.nextWaypoint(at(a, 100.0));
  EXPECT_TRUE(done.finished);
  EXPECT_FALSE(s.target().has_value());
}

TEST(OracleStrategy, OnlyItsFactoryIsGivenGroundTruthAndItRefusesToRunWithout) {
  const StrategyRegistry registry = builtinStrategies();
  for (const std::string& name : registry.names())
    EXPECT_EQ(registry.get(name).needsGroundTruth(), name == "oracle") << name;
  const StrategyEntry& entry = registry.get("oracle");
  EXPECT_THROW((void)entry.make(StrategySetup{}, *entry.defaults()), InputError);
  OracleParams p;
  ParameterTable t;
  p.describe(t, "strategy.");
  for (const char* name :
       {"strategy.standoff", "strategy.max_leg", "strategy.claim_radius", "strategy.claim_max_age",
        "strategy.max_attempts", "strategy.skip_time", "strategy.nearest_rover_first",
        "strategy.peer_max_age", "strategy.zone_margin"})
    EXPECT_TRUE(t.has(name)) << name;
}

// With nearest_rover_first the rover leaves a cube to a rover that is nearer to it (by its
// broadcast pose) and takes the nearest cube it is the nearest rover to; a stale pose (older
// than peer_max_age) does not count, and with the option off the nearest cube wins.
TEST(OracleStrategy, LeavesCubesToNearerRovers) {
  FakeOracle oracle;
  const Vec2 a(1.0, 0.0), b(-2.0, 0.0);
  oracle.cubes = {a, b};
  TeamEvent peer;
  peer.kind = TeamEvent::Kind::PeerPose;
  peer.from = RoverId{1};
  peer.sent = SimTime{10.0};
  peer.point = Vec2(1.5, 0.0);  // 0.5 m from a, 3.5 m from b
  {
    OracleStrategy s(setupFor(oracle), OracleParams{}, oracle);
    s.onTeamEvent(at({0, 0}, 10.1), peer);
    (void)s.nextWaypoint(at({0.0, 0.0}, 11.0));
    EXPECT_EQ(*s.target(), b);
  }
  {
    OracleStrategy s(setupFor(oracle), OracleParams{}, oracle);
    s.onTeamEvent(at({0, 0}, 10.1), peer);
    (void)s.nextWaypoint(at({0.0, 0.0}, 10.0 + OracleParams{}.peerMaxAge + 1.0));
    EXPECT_EQ(*s.target(), a) << "a stale pose";
  }
  {
    OracleParams p;
    p.nearestRoverFirst = false;
    OracleStrategy s(setupFor(oracle), p, oracle);
    s.onTeamEvent(at({0, 0}, 10.1), peer);
    (void)s.nextWaypoint(at({0.0, 0.0}, 11.0));
    EXPECT_EQ(*s.target(), a);
  }
  {
    // Every cube has a nearer rover: the nearest one after all.
    oracle.cubes = {a};
    OracleStrategy s(setupFor(oracle), OracleParams{}, oracle);
    s.onTeamEvent(at({0, 0}, 10.1), peer);
    (void)s.nextWaypoint(at({0.0, 0.0}, 11.0));
    EXPECT_EQ(*s.target(), a);
  }
}
