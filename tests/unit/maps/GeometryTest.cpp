#include "swarmplan/maps/Geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "swarmplan/maps/Random.hpp"

namespace swarmplan {
namespace {

TEST(Geometry, WrapAngleStaysInHalfOpenIntervalAndKeepsDirection) {
  Rng rng(7);
  for (int i = 0; i < 1000; ++i) {
    const double a = rng.uniform(-50.0, 50.0);
    const double w = wrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(3.0 * kPi), kPi);
}

TEST(Geometry, SignedAreaFollowsOrientation) {
  Ring sq = squareRing(Vec2(1.0, 2.0), 3.0);
  EXPECT_NEAR(signedArea(sq), 9.0, 1e-12);
  std::reverse(sq.begin(), sq.end());
  EXPECT_NEAR(signedArea(sq), -9.0, 1e-12);
  EXPECT_NEAR(perimeter(sq), 12.0, 1e-12);
}

TEST(Geometry, AreaWithHolesSubtractsAbsoluteHoleAreas) {
  PolygonWithHoles p;
  p.outer = squareRing(Vec2::Zero(), 10.0);
  p.holes.push_back(squareRing(Vec2(2, 2), 1.0));
  Ring cw = squareRing(Vec2(-2, -2), 2.0);
  std::reverse(cw.begin(), cw.end());
  p.holes.push_back(cw);
  EXPECT_NEAR(area(p), 100.0 - 1.0 - 4.0, 1e-12);
}

TEST(Geometry, RegularPolygonAreaApproachesDisc) {
  const Ring r = regularPolygon(Vec2(3, -1), 2.0, 256);
  EXPECT_NEAR(signedArea(r), kPi * 4.0, 0.01);
  for (const Vec2& p : r) EXPECT_NEAR((p - Vec2(3, -1)).norm(), 2.0, 1e-12);
  const Box2 b = bounds(r);
  EXPECT_NEAR(b.min.x(), 1.0, 1e-3);
  EXPECT_NEAR(b.max.y(), 1.0, 1e-3);
}

TEST(Geometry, ContainsMatchesAnalyticDiscForRandomPoints) {
  const Ring r = regularPolygon(Vec2::Zero(), 1.0, 512);
  Rng rng(3);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    const double d = p.norm();
    if (std::abs(d - 1.0) < 1e-3) continue;  // too close to the polygon's chord error
    EXPECT_EQ(contains(r, p), d < 1.0) << p.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 1900);
}

TEST(Geometry, ContainsWithHolesExcludesHoles) {
  PolygonWithHoles p;
  p.outer = squareRing(Vec2::Zero(), 4.0);
  p.holes.push_back(squareRing(Vec2(1, 1), 1.0));
  EXPECT_TRUE(contains(p, Vec2(-1, -1)));
  EXPECT_FALSE(contains(p, Vec2(1, 1)));
  EXPECT_FALSE(contains(p, Vec2(3, 0)));
}

TEST(Geometry, DistancesToSegmentsAndBoundaries) {
  EXPECT_NEAR(distanceToSegment(Vec2(0, 1), Vec2(-1, 0), Vec2(1, 0)), 1.0, 1e-12);
  EXPECT_NEAR(distanceToSegment(Vec2(3, 4), Vec2(-1, 0), Vec2(0, 0)), 5.0, 1e-12);
  const Vec2 c = closestPointOnSegment(Vec2(0.5, 2), Vec2(0, 0), Vec2(1, 0));
  EXPECT_NEAR(c.x(), 0.5, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
  PolygonWithHoles p;
  p.outer = squareRing(Vec2::Zero(), 10.0);
  EXPECT_NEAR(distanceToBoundary(p, Vec2(4, 0)), 1.0, 1e-12);
  p.holes.push_back(squareRing(Vec2(2, 0), 1.0));
  EXPECT_NEAR(distanceToBoundary(p, Vec2(0, 0)), 1.5, 1e-12);
}

TEST(Geometry, SegmentIntersection) {
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(2, 2), Vec2(0, 2), Vec2(2, 0)));
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(1, 1)));
  // Touching at an end point counts.
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(1, 1)));
  // Collinear overlap counts, collinear disjoint does not.
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(3, 0)));
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0)));
  const auto t = segmentIntersectionParam(Vec2(0, 0), Vec2(4, 0), Vec2(1, -1), Vec2(1, 1));
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 0.25, 1e-12);
  EXPECT_FALSE(segmentIntersectionParam(Vec2(0, 0), Vec2(4, 0), Vec2(5, -1), Vec2(5, 1)));
}

TEST(Geometry, RaySegmentDistanceRespectsRangeAndDirection) {
  const Vec2 dir(1, 0);
  const auto d = raySegmentDistance(Vec2::Zero(), dir, Vec2(2, -1), Vec2(2, 1), 3.0);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 2.0, 1e-12);
  EXPECT_FALSE(raySegmentDistance(Vec2::Zero(), dir, Vec2(2, -1), Vec2(2, 1), 1.5));
  EXPECT_FALSE(raySegmentDistance(Vec2::Zero(), -dir, Vec2(2, -1), Vec2(2, 1), 3.0));
}

TEST(Geometry, SimplicityDetectsBowtiesAndFoldBacks) {
  EXPECT_TRUE(isSimple(squareRing(Vec2::Zero(), 1.0)));
  const Ring bowtie = {Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1)};
  EXPECT_FALSE(isSimple(bowtie));
  const Ring spike = {Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(1, 1)};
  EXPECT_FALSE(isSimple(spike));
  const Ring lShape = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(1, 1), Vec2(1, 2), Vec2(0, 2)};
  EXPECT_TRUE(isSimple(lShape));
}

TEST(Geometry, RingsIntersect) {
  const Ring a = squareRing(Vec2::Zero(), 2.0);
  EXPECT_TRUE(ringsIntersect(a, squareRing(Vec2(1, 1), 1.0)));
  EXPECT_FALSE(ringsIntersect(a, squareRing(Vec2(5, 5), 1.0)));
  // Nested without touching: edges do not cross.
  EXPECT_FALSE(ringsIntersect(a, squareRing(Vec2::Zero(), 0.5)));
}

}  // namespace
}  // namespace swarmplan
