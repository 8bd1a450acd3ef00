// CPFA (Hecker & Moses 2015): site fidelity, pheromone laying, decay and following, the
// travel/search switch and the informed search's decaying turns, each checked against the
// published rule and parameter values.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/planners/strategies/CpfaStrategy.hpp"

using namespace swarmplan;

namespace {

SearchContext at(const Vec2& p, double yaw = 0.0, double now = 0.0, int id = 0) {
  SearchContext ctx;
  ctx.id = RoverId{id};
  ctx.pose = Pose2{p, yaw};
  ctx.now = SimTime{now};
  return ctx;
}

StrategySetup seeded(std::uint64_t seed, int id = 0) {
  StrategySetup s;
  s.seed = seed;
  s.id = RoverId{id};
  return s;
}

/// Drives a strategy through a pickup at `site` (with `cubes` seen in one frame) and a drop-off.
std::optional<Vec2> pickupAndDropoff(CpfaStrategy& s, const Vec2& site,
                                     const std::vector<Vec2>& cubes, double now) {
  (void)s.nextWaypoint(at({1.0, 0.0}, 0.0, now - 20.0));
  for (const Vec2& c : cubes) s.onCubeSeen(at(site, 0.0, now - 10.0), c);
  s.onPickup(at(site, 0.0, now - 9.0), site);
  s.onDropoff(at({0.6, 0.0}, kPi, now));
  return s.resumeTarget(at({0.6, 0.0}, kPi, now));
}

}  // namespace

// P(X <= k), X ~ Poisson(lambda), by hand: P(X <= 1; 4.27) = e^-4.27 (1 + 4.27) = 0.0736840;
// P(X <= 0; 4.27) = e^-4.27 = 0.0139818; P(X <= 1; 3.75) = e^-3.75 * 4.75 = 0.1117093.
TEST(CpfaStrategy, PoissonCdf) {
  EXPECT_NEAR(poissonCdf(1, 4.27), 0.0736840, 1e-7);
  EXPECT_NEAR(poissonCdf(0, 4.27), 0.0139818, 1e-7);
  EXPECT_NEAR(poissonCdf(1, 3.75), 0.1117093, 1e-7);
  EXPECT_NEAR(poissonCdf(200, 4.27), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(poissonCdf(-1, 4.27), 0.0);
  EXPECT_DOUBLE_EQ(poissonCdf(3, 0.0), 1.0);
}

TEST(CpfaStrategy, DefaultsAreThePublishedParameterSet) {
  CpfaParams p;
  ParameterTable t;
  p.describe(t, "strategy.");
  EXPECT_EQ(t.get("strategy.switch_probability"), "0.504");
  EXPECT_EQ(t.get("strategy.give_up_probability"), "0.001");
  EXPECT_NEAR(std::stod(t.get("strategy.uninformed_sigma")), 7.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(t.get("strategy.informed_decay"), "0.28");
  EXPECT_EQ(t.get("strategy.site_fidelity_rate"), "4.27");
  EXPECT_EQ(t.get("strategy.pheromone_rate"), "3.75");
  EXPECT_EQ(t.get("strategy.pheromone_decay"), "0.03");
  EXPECT_THROW(t.set("strategy.switch_probability", "1.5"), InputError);
  p.giveUpProbability = -0.1;
  EXPECT_THROW(CpfaStrategy(StrategySetup{}, p), InputError);
}

// Site fidelity: with lambda_sf = 0 (P = 1) the rover always returns to its last pickup site,
// then searches there; with the published lambda_sf = 4.27 and one cube seen (c = 1) it does
// so with probability 0.0736840 (laying is switched off: a rover's own pheromone would also
// lead it back to the site).
TEST(CpfaStrategy, SiteFidelityReturnsToTheLastPickupSiteAtThePublishedRate) {
  const Vec2 site(3.0, -2.0);
  {
    CpfaParams p;
    p.siteFidelityRate = 0.0;
    CpfaStrategy s(seeded(1), p);
    (void)pickupAndDropoff(s, Vec2(-4.0, 1.0), {{-4.0, 1.0}}, 50.0);
    const auto r = pickupAndDropoff(s, site, {site}, 100.0);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(s.phase(), CpfaStrategy::Phase::TravelInformed);
    ASSERT_TRUE(s.site().has_value());
    EXPECT_EQ(*s.site(), site) << "the latest pickup site, not an earlier one";
    // From the drop-off at the zone the way there starts round the zone, then goes straight.
    Vec2 pos = *r;
    for (int leg = 0; leg < 6 && pos != site; ++leg)
      pos = s.nextWaypoint(at(pos, 0.0, 101.0)).waypoint;
    EXPECT_EQ(pos, site);
    EXPECT_EQ(s.phase(), CpfaStrategy::Phase::TravelInformed);
    EXPECT_FALSE(s.wantsCube(at({1.0, -0.5}), {1.2, -0.5})) << "travelling ignores cubes";
    (void)s.nextWaypoint(at(site + Vec2(0.1, 0.0), 0.0, 130.0));
    EXPECT_EQ(s.phase(), CpfaStrategy::Phase::SearchInformed);
    EXPECT_TRUE(s.wantsCube(at(site), site + Vec2(0.3, 0.0)));
  }
  CpfaParams p;
  p.pheromoneRate = 1e3;  // P(lay) = PoissonCDF(1; 1000) ~ 0
  const int n = 20000;
  int returned = 0;
  for (int i = 0; i < n; ++i) {
    CpfaStrategy s(seeded(1000 + i), p);
    const auto r = pickupAndDropoff(s, site, {site}, 100.0);
    ASSERT_EQ(s.lastDensity(), 1);
    if (r) {
      ASSERT_EQ(s.site(), site);
      ++returned;
    }
  }
  const double expected = poissonCdf(1, 4.27);
  EXPECT_NEAR(static_cast<double>(returned) / n, expected,
              4 * std::sqrt(expected * (1 - expected) / n));
}

// c is the most cubes one camera frame showed within density_radius (0.2 m) of the pickup
// point: frame 1 shows 3 near and 1 far (3), frame 2 shows 5 near (5), so c = 5; with c = 9 the
// rover returns with P(X <= 9; 4.27) = 0.988.
TEST(CpfaStrategy, DensityIsTheMostCubesOneFrameShowedAroundThePickup) {
  CpfaStrategy s(seeded(2), CpfaParams{});
  const Vec2 site(2.0, 2.0);
  (void)s.nextWaypoint(at({1.0, 0.0}));
  for (const Vec2& c : {Vec2(2.0, 2.0), Vec2(2.1, 2.0), Vec2(2.0, 2.1), Vec2(2.5, 2.0)})
    s.onCubeSeen(at(site, 0.0, 10.0), c);
  for (const Vec2& c :
       {Vec2(2.0, 2.0), Vec2(2.1, 2.0), Vec2(2.0, 2.1), Vec2(1.9, 2.0), Vec2(2.0, 1.9)})
    s.onCubeSeen(at(site, 0.0, 10.1), c);
  s.onPickup(at(site, 0.0, 11.0), site);
  EXPECT_EQ(s.lastDensity(), 5);
  // Sightings before the search last resumed do not count.
  (void)s.nextWaypoint(at({1.0, 0.0}, 0.0, 20.0));
  s.onPickup(at(site, 0.0, 21.0), site);
  EXPECT_EQ(s.lastDensity(), 1);

  CpfaParams p;
  p.pheromoneRate = 1e3;
  int returned = 0;
  const int n = 4000;
  std::vector<Vec2> nine;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy) nine.push_back(site + 0.1 * Vec2(dx, dy));
  for (int i = 0; i < n; ++i) {
    CpfaStrategy t(seeded(50000 + i), p);
    if (pickupAndDropoff(t, site, nine, 100.0)) ++returned;
    ASSERT_EQ(t.lastDensity(), 9);
  }
  const double expected = poissonCdf(9, 4.27);
  EXPECT_NEAR(static_cast<double>(returned) / n, expected,
              4 * std::sqrt(expected * (1 - expected) / n));
}

// Laying: with lambda_lp = 0 (P = 1) every drop-off broadcasts a CubeSighting at the pickup
// site with c. Decay: a pheromone heard at t = 10 s weighs exp(-0.03 (t - 10)), e^-3 = 0.0497871
// at t = 110 s, and is gone once that is <= 0.001, i.e. after ln(1000) / 0.03 = 230.26 s.
TEST(CpfaStrategy, PheromonesAreLaidAndDecayAtThePublishedRate) {
  CpfaParams p;
  p.pheromoneRate = 0.0;
  p.siteFidelityRate = 1e3;
  CpfaStrategy s(seeded(3), p);
  const Vec2 site(-2.0, 3.0);
  (void)pickupAndDropoff(s, site, {site, site + Vec2(0.1, 0.0)}, 40.0);
  std::vector<TeamEvent> out;
  s.takeAnnouncements(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, TeamEvent::Kind::CubeSighting);
  EXPECT_EQ(out[0].point, site);
  EXPECT_EQ(out[0].value, 2);

  CpfaStrategy h(seeded(4), CpfaParams{});
  TeamEvent e;
  e.kind = TeamEvent::Kind::CubeSighting;
  e.from = RoverId{1};
  e.sent = SimTime{10.0};
  e.point = Vec2(4.0, 4.0);
  e.value = 3;
  h.onTeamEvent(at({0.0, 0.0}, 0.0, 10.2), e);
  auto ph = h.pheromones(110.0);
  ASSERT_EQ(ph.size(), 1u);
  EXPECT_EQ(ph[0].first.point, Vec2(4.0, 4.0));
  EXPECT_NEAR(ph[0].second, 0.0497871, 1e-7);
  EXPECT_NEAR(h.pheromones(40.0)[0].second, std::exp(-0.9), 1e-12);
  EXPECT_EQ(h.pheromones(10.0 + 230.0).size(), 1u);
  EXPECT_TRUE(h.pheromones(10.0 + 230.5).empty());
}

// Following: declining site fidelity, the rover follows a pheromone chosen with probability
// proportional to its weight: at t = 100 s one laid at t = 0 (weight e^-3) and one at t = 100
// (weight 1): P(old) = e^-3 / (1 + e^-3) = 0.0474259. Once both faded it travels uninformed.
TEST(CpfaStrategy, PheromonesAreFollowedInProportionToTheirWeight) {
  CpfaParams p;
  p.siteFidelityRate = 1e3;
  p.pheromoneRate = 1e3;
  const Vec2 oldSite(5.0, 0.0), newSite(-5.0, 0.0);
  auto heard = [](const Vec2& where, double sent) {
    TeamEvent e;
    e.kind = TeamEvent::Kind::CubeSighting;
    e.from = RoverId{2};
    e.sent = SimTime{sent};
    e.point = where;
    return e;
  };
  const int n = 20000;
  int old = 0;
  for (int i = 0; i < n; ++i) {
    CpfaStrategy s(seeded(90000 + i), p);
    s.onTeamEvent(at({0, 0}, 0, 0.1), heard(oldSite, 0.0));
    s.onTeamEvent(at({0, 0}, 0, 100.0), heard(newSite, 100.0));
    const auto r = pickupAndDropoff(s, {1.0, 1.0}, {}, 100.0);
    ASSERT_TRUE(r.has_value());
    ASSERT_TRUE(s.site() == oldSite || s.site() == newSite);
    if (s.site() == oldSite) ++old;
  }
  const double expected = std::exp(-3.0) / (1.0 + std::exp(-3.0));
  EXPECT_NEAR(static_cast<double>(old) / n, expected, 4 * std::sqrt(expected * (1 - expected) / n));

  CpfaStrategy s(seeded(7), p);
  s.onTeamEvent(at({0, 0}, 0, 0.1), heard(oldSite, 0.0));
  EXPECT_FALSE(pickupAndDropoff(s, {1.0, 1.0}, {}, 300.0).has_value());
  EXPECT_EQ(s.phase(), CpfaStrategy::Phase::TravelUninformed);
}

// Uninformed travel: legs of travel_step along one bearing from home; after each leg the rover
// starts searching with probability p_s, so the number of legs is geometric with mean
// 1 / 0.504 = 1.984. Travelling rovers ignore cubes; searching ones do not. (Giving up is
// switched off: a rover that gives up next to home departs again on a new bearing.)
TEST(CpfaStrategy, TravelSwitchesToSearchingWithProbabilityPsPerLeg) {
  CpfaParams params;
  params.giveUpProbability = 0.0;
  params.zoneMargin = 0.0;  // no detours round the zone (tested in ZoneDetourTest)
  const int n = 20000;
  double legs = 0.0;
  for (int i = 0; i < n; ++i) {
    CpfaStrategy s(seeded(200000 + i), params);
    Vec2 pos(0.0, 0.0);
    int k = 0;
    std::optional<Vec2> dir;
    while (true) {
      const Vec2 next = s.nextWaypoint(at(pos)).waypoint;
      if (s.phase() != CpfaStrategy::Phase::TravelUninformed) break;
      ++k;
      ASSERT_NEAR((next - pos).norm(), 0.5, 1e-9);
      const Vec2 d = (next - pos).normalized();
      if (dir) {
        ASSERT_NEAR((d - *dir).norm(), 0.0, 1e-9) << "one bearing";
      }
      dir = d;
      ASSERT_FALSE(s.wantsCube(at(next), next));
      pos = next;
      ASSERT_LT(k, 200);
    }
    EXPECT_TRUE(s.wantsCube(at(pos), pos));
    legs += k;
  }
  const double p = 0.504;
  EXPECT_NEAR(legs / n, 1.0 / p, 4 * std::sqrt((1 - p) / (p * p) / n));
}

// Informed search turns by N(0, omega + (4 pi - omega) exp(-0.28 t)) at step t: at t = 0 that is
// 4 pi, i.e. (wrapped) a uniform turn with mean |turn| = pi / 2; by t = 40 it is omega = 7 deg.
TEST(CpfaStrategy, InformedSearchTurnsDecayToTheUninformedSigma) {
  CpfaParams p;
  p.siteFidelityRate = 0.0;
  p.giveUpProbability = 0.0;
  const int n = 4000;
  double absFirst = 0.0, sqLate = 0.0;
  int late = 0;
  for (int i = 0; i < n; ++i) {
    CpfaStrategy s(seeded(300000 + i), p);
    const Vec2 site(2.0, 2.0);
    ASSERT_TRUE(pickupAndDropoff(s, site, {site}, 10.0).has_value());
    Vec2 pos = site;
    double yaw = 0.3;
    for (int t = 0; t <= 45; ++t) {
      const Vec2 next = s.nextWaypoint(at(pos, yaw, 20.0 + t)).waypoint;
      ASSERT_EQ(s.phase(), CpfaStrategy::Phase::SearchInformed);
      const double heading = std::atan2(next.y() - pos.y(), next.x() - pos.x());
      const double turn = wrapAngle(heading - yaw);
      if (t == 0) absFirst += std::abs(turn);
      if (t >= 40) {
        sqLate += turn * turn;
        ++late;
      }
      pos = next;
      yaw = heading;
    }
  }
  EXPECT_NEAR(absFirst / n, kPi / 2, 4 * (kPi / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sqLate / late), p.uninformedSigma, 0.03 * p.uninformedSigma);
}

// Giving up (p_r = 1 here): the rover heads for the nest radius, and once there departs again.
TEST(CpfaStrategy, GivingUpReturnsToTheNestAndDepartsAgain) {
  CpfaParams p;
  p.giveUpProbability = 1.0;
  p.switchProbability = 1.0;
  p.zoneMargin = 0.0;  // straight legs, no detours round the zone
  CpfaStrategy s(seeded(8), p);
  (void)s.nextWaypoint(at({1.0, 0.0}));                    // first travel leg
  const Vec2 w = s.nextWaypoint(at({5.0, 0.0})).waypoint;  // switch, then give up at once
  EXPECT_EQ(s.phase(), CpfaStrategy::Phase::GiveUp);
  EXPECT_NEAR(w.x(), p.nestRadius, 1e-12);
  EXPECT_NEAR(w.y(), 0.0, 1e-12);
  EXPECT_FALSE(s.wantsCube(at({3.0, 0.0}), {2.8, 0.0}));
  (void)s.nextWaypoint(at(w));
  EXPECT_EQ(s.phase(), CpfaStrategy::Phase::TravelUninformed);
}

TEST(CpfaStrategy, SearchStaysInsideTheWalls) {
  const Field field =
      Field::create("square", PolygonWithHoles{squareRing({0, 0}, 15.0), {}}, CollectionZone{});
  StrategySetup setup = seeded(9);
  setup.field = &field;
  CpfaParams p;
  CpfaStrategy s(setup, p);
  Vec2 pos(1.0, 1.0);
  double yaw = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const Vec2 next = s.nextWaypoint(at(pos, yaw, 0.5 * i)).waypoint;
    ASSERT_TRUE(field.contains(next));
    ASSERT_GE(field.clearance(next), p.wallMargin - 1e-9) << next.transpose();
    if ((next - pos).norm() > 1e-9) yaw = std::atan2(next.y() - pos.y(), next.x() - pos.x());
    pos = next;
  }
}
