// SonarModel on its own: walls and rovers seen at their true distance from the apex, nothing
// in range reads the maximum, noise stays within [min, max], and both the nearest-first scan of
// the rover bins and the look at every rover of a small swarm give bitwise the minimum over
// every rover and edge (the brute force).

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "SensorModels.hpp"
#include "WorldTestSupport.hpp"
#include "world/RoverFrame.hpp"
#include "world/SonarModel.hpp"

namespace swarmplan {
namespace {

using testing::squareField;

/// The model with its edge grid and rover bins, as the World sets them up.
struct SonarScene {
  Field field;
  SonarParams params;
  double radius = 0.2;
  detail::SonarModel model;
  detail::StaticEdgeGrid edges;
  detail::PointBins bins;
  std::vector<Vec2> rovers;

  SonarScene(Field f, SonarParams p, std::vector<Vec2> positions)
      : field(std::move(f)), params(p), rovers(std::move(positions)) {
    const Box2 box = testing::worldBox(field);
    model = detail::SonarModel(params, radius);
    edges = detail::StaticEdgeGrid(field, detail::UniformGrid(box, 1.0));
    edges.prepareReach(model.queryReach());
    bins = detail::PointBins(detail::UniformGrid(box, 2.0));
    bins.rebuild(static_cast<int>(rovers.size()), [&](int i) { return rovers[i]; });
  }
  SonarReadings read(int self, double yaw, std::uint64_t seed = 1) {
    Rng rng(seed, RngCategory::Sensors, 0);
    SonarReadings out;
    model.read(self, rovers[self], detail::heading(yaw), edges, bins, rng, SimTime{0.0}, out);
    return out;
  }
};

SonarParams noiseFree() {
  SonarParams p;
  p.noiseSigma = 0.0;
  return p;
}

TEST(SonarModel, AWallAheadReadsItsDistanceFromTheApexInEveryCone) {
  // The east wall at x = 5; the rover at x = 3.5 facing east: 1.5 - mount offset in all cones.
  SonarScene s(squareField(10.0), noiseFree(), {Vec2(3.5, 0.0)});
  const SonarReadings r = s.read(0, 0.0);
  for (double range : r.range) EXPECT_NEAR(range, 1.5 - s.params.mountOffset, 1e-12);
}

TEST(SonarModel, NothingInRangeReadsTheMaximumExactly) {
  SonarScene s(squareField(20.0), noiseFree(), {Vec2(0.0, 0.0)});
  const SonarReadings r = s.read(0, 0.0);
  for (double range : r.range) EXPECT_EQ(range, s.params.maxRange);
}

TEST(SonarModel, AnotherRoverIsSeenAsItsContactDisc) {
  // A rover 1.5 m straight ahead: the centre cone reads the distance to its disc.
  SonarScene s(squareField(20.0), noiseFree(), {Vec2(0.0, 0.0), Vec2(1.5, 0.0)});
  const SonarReadings r = s.read(0, 0.0);
  EXPECT_NEAR(r.range[1], 1.5 - s.params.mountOffset - s.radius, 1e-12);
  // Seen from the other side, the first rover is behind: the other reads nothing.
  const SonarReadings back = s.read(1, 0.0);
  for (double range : back.range) EXPECT_EQ(range, s.params.maxRange);
}

TEST(SonarModel, NoisyReadingsStayWithinTheReportedRange) {
  SonarParams p;
  p.noiseSigma = 0.5;  // large, so that clamping matters
  SonarScene s(squareField(10.0), p, {Vec2(4.5, 0.0)});
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const SonarReadings r = s.read(0, 0.0, seed);
    for (double range : r.range) {
      EXPECT_GE(range, p.minRange);
      EXPECT_LE(range, p.maxRange);
    }
  }
}

TEST(SonarModel, TheNearestFirstScanEqualsTheMinimumOverEverything) {
  // A crowd of rovers and a rock: the model's readings must be bitwise the brute-force minimum
  // over every edge and every other rover's disc, for every rover and many headings. 60 rovers
  // take the nearest-first scan of the bins' cells; 20 (at most 32) the look at every rover.
  for (const std::size_t crowd : {std::size_t{60}, std::size_t{20}}) {
    const Ring rock = squareRing(Vec2(2.0, -1.0), 0.8);
    Rng layout(7, RngCategory::Layout, crowd);
    std::vector<Vec2> rovers;
    while (rovers.size() < crowd) {
      const Vec2 p(layout.uniform(-4.5, 4.5), layout.uniform(-4.5, 4.5));
      if ((p - Vec2(2.0, -1.0)).cwiseAbs().maxCoeff() > 0.7) rovers.push_back(p);
    }
    SonarScene s(squareField(10.0, {rock}), noiseFree(), rovers);
    const double aims[3] = {s.params.sideAngle, 0.0, -s.params.sideAngle};
    for (int i = 0; i < static_cast<int>(rovers.size()); ++i) {
      const double yaw = layout.uniform(-kPi, kPi);
      const SonarReadings r = s.read(i, yaw);
      const Vec2 apex = rovers[i] + s.params.mountOffset * detail::heading(yaw);
      for (int k = 0; k < 3; ++k) {
        const detail::SonarCone cone = detail::makeCone(apex, yaw + aims[k], s.params.halfCone);
        double best = detail::kNoHit;
        for (const detail::Edge& e : s.edges.edges())
          best = std::min(best, detail::coneSegmentDistance(cone, e.a, e.b));
        for (int j = 0; j < static_cast<int>(rovers.size()); ++j)
          if (j != i) best = std::min(best, detail::coneDiscDistance(cone, rovers[j], s.radius));
        const double expected = best > s.params.maxRange
                                    ? s.params.maxRange
                                    : std::clamp(best, s.params.minRange, s.params.maxRange);
        EXPECT_NEAR(r.range[k], expected, 1e-12)
            << crowd << " rovers: rover " << i << " cone " << k;
      }
    }
  }
}

TEST(SonarModel, TheCullingBoxHoldsEverythingInRangeAtAnyHeading) {
  // The box that culls edges and rover cells, at the headings where its shape changes (an axis
  // direction entering or leaving the wedge, the wedge's rays on an axis) and in between, for
  // the usual cones and for cones too wide for the wedge (the sampled arc): every reading is the
  // brute-force minimum over every edge and every other rover. One other rover at just under
  // the maximum range along the heading, at the wedge's edge or off it, from readers shifted
  // across the bins' cells, catches a box short by a sliver in any direction. Forty more rovers
  // parked out of reach in a corner make the reading scan the bins' cells (with 32 rovers or
  // fewer it looks at every rover, and the box would only cull edges).
  std::vector<Vec2> parked;
  for (int k = 0; k < 40; ++k) parked.emplace_back(5.0 + 0.02 * k, 5.5 - 0.01 * k);
  int hits = 0;
  for (const double side : {-1.0, 1.2}) {  // -1: the defaults
    SonarParams p = noiseFree();
    if (side > 0.0) p.sideAngle = side;  // 1.2 + halfCone is past 90 degrees: no wedge
    const double spread = p.sideAngle + p.halfCone;
    const double aims[3] = {p.sideAngle, 0.0, -p.sideAngle};
    for (int q = -2; q <= 2; ++q)
      for (const double off : {0.0, 1e-12, -1e-12, 0.3, spread, -spread})
        for (const double at : {0.0, spread - 1e-3, -(spread - 1e-3)})
          for (int shift = 0; shift < 20; ++shift) {
            const double yaw = q * 0.5 * kPi + off;
            const Vec2 reader(-1.5 + 0.1 * shift, -1.5 + 0.07 * shift);
            const Vec2 apex = reader + p.mountOffset * detail::heading(yaw);
            const Vec2 other = apex + (p.maxRange + 0.2 - 1e-4) * detail::heading(yaw + at);
            std::vector<Vec2> all{reader, other};
            all.insert(all.end(), parked.begin(), parked.end());
            SonarScene s(squareField(12.0), p, all);
            const SonarReadings r = s.read(0, yaw);
            for (int k = 0; k < 3; ++k) {
              const detail::SonarCone cone = detail::makeCone(apex, yaw + aims[k], p.halfCone);
              double best = detail::kNoHit;
              for (const detail::Edge& e : s.edges.edges())
                best = std::min(best, detail::coneSegmentDistance(cone, e.a, e.b));
              for (std::size_t j = 1; j < all.size(); ++j)
                best = std::min(best, detail::coneDiscDistance(cone, all[j], s.radius));
              const double expected =
                  best > p.maxRange ? p.maxRange : std::clamp(best, p.minRange, p.maxRange);
              hits += expected < p.maxRange;
              EXPECT_NEAR(r.range[k], expected, 1e-12)
                  << "side " << side << " yaw " << yaw << " at " << at << " cone " << k;
            }
          }
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace swarmplan
