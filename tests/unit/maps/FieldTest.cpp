#include "swarmplan/maps/Field.hpp"

#include <gtest/gtest.h>

#include "ErrorOf.hpp"

#include <algorithm>
#include <limits>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {
namespace {

/// Runs f and returns the InputError's message ("" when nothing was thrown).
using testing::errorOf;

PolygonWithHoles square(double side) {
  PolygonWithHoles p;
  p.outer = squareRing(Vec2::Zero(), side);
  return p;
}

TEST(Field, RepairsOrientationAndRepeatedVertices) {
  PolygonWithHoles p;
  p.outer = squareRing(Vec2::Zero(), 10.0);
  std::reverse(p.outer.begin(), p.outer.end());     // clockwise outer
  p.outer.push_back(p.outer.front());               // closing vertex
  p.outer.insert(p.outer.begin() + 1, p.outer[1]);  // consecutive duplicate
  p.holes.push_back(squareRing(Vec2(3, 3), 1.0));   // counter-clockwise hole
  const Field f = Field::create("f", p, CollectionZone{}, "test");
  EXPECT_EQ(f.outer().size(), 4u);
  EXPECT_GT(signedArea(f.outer()), 0.0);
  ASSERT_EQ(f.holes().size(), 1u);
  EXPECT_LT(signedArea(f.holes()[0]), 0.0);
  EXPECT_NEAR(f.area(), 99.0, 1e-12);
  EXPECT_NEAR(f.bounds().min.x(), -5.0, 1e-12);
  EXPECT_NEAR(f.bounds().max.y(), 5.0, 1e-12);
  EXPECT_TRUE(f.contains(Vec2(0, 4)));
  EXPECT_FALSE(f.contains(Vec2(3, 3)));
  EXPECT_NEAR(f.clearance(Vec2(0, 4)), 1.0, 1e-12);
}

TEST(Field, RejectsTooFewVertices) {
  PolygonWithHoles p;
  p.outer = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 0)};
  EXPECT_NE(errorOf([&] { (void)Field::create("f", p, {}, "src.geojson"); }).find("fewer than 3"),
            std::string::npos);
}

TEST(Field, RejectsSelfIntersectionNamingSource) {
  PolygonWithHoles p;
  p.outer = {Vec2(-5, -5), Vec2(5, 5), Vec2(5, -5), Vec2(-5, 5)};
  const std::string msg = errorOf([&] { (void)Field::create("f", p, {}, "bow.geojson"); });
  EXPECT_NE(msg.find("bow.geojson"), std::string::npos) << msg;
  EXPECT_NE(msg.find("self-intersecting"), std::string::npos) << msg;
}

TEST(Field, RejectsZeroArea) {
  PolygonWithHoles p;
  p.outer = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)};
  const std::string msg = errorOf([&] { (void)Field::create("f", p, {}, "flat"); });
  EXPECT_FALSE(msg.empty());
}

TEST(Field, RejectsHoleOutsideOrCrossingTheWall) {
  PolygonWithHoles outside = square(10.0);
  outside.holes.push_back(squareRing(Vec2(20, 20), 1.0));
  EXPECT_NE(
      errorOf([&] { (void)Field::create("f", outside, {}, "s"); }).find("hole 1 is not inside"),
      std::string::npos);
  PolygonWithHoles crossing = square(10.0);
  crossing.holes.push_back(squareRing(Vec2(5, 0), 1.0));
  EXPECT_NE(errorOf([&] { (void)Field::create("f", crossing, {}, "s"); }).find("not inside"),
            std::string::npos);
}

TEST(Field, RejectsOverlappingAndNestedHoles) {
  PolygonWithHoles p = square(10.0);
  p.holes.push_back(squareRing(Vec2(3, 3), 1.0));
  p.holes.push_back(squareRing(Vec2(3.5, 3), 1.0));
  EXPECT_NE(errorOf([&] { (void)Field::create("f", p, {}, "s"); }).find("holes 1 and 2 overlap"),
            std::string::npos);
  PolygonWithHoles nested = square(10.0);
  nested.holes.push_back(squareRing(Vec2(3, 3), 2.0));
  nested.holes.push_back(squareRing(Vec2(3, 3), 0.5));
  EXPECT_NE(errorOf([&] { (void)Field::create("f", nested, {}, "s"); }).find("overlap"),
            std::string::npos);
}

TEST(Field, RejectsZoneOutsideOrOnARock) {
  EXPECT_NE(errorOf([&] {
              (void)Field::create("f", square(10.0), CollectionZone{Vec2(8, 0), 1.0}, "s");
            }).find("zone is not inside"),
            std::string::npos);
  PolygonWithHoles p = square(10.0);
  p.holes.push_back(squareRing(Vec2(0.5, 0.5), 0.6));
  EXPECT_NE(errorOf([&] {
              (void)Field::create("f", p, CollectionZone{}, "s");
            }).find("zone overlaps hole 1"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)Field::create("f", square(10.0), CollectionZone{Vec2::Zero(), 0.0}, "s");
            }).find("positive"),
            std::string::npos);
}

TEST(Field, PlansWithoutAZoneFromAHomeInsideIt) {
  // A C shape around the origin: the origin and the centroid both lie in the notch.
  PolygonWithHoles c;
  c.outer = {{-8, -8}, {8, -8}, {8, -4}, {-4, -4}, {-4, 4}, {8, 4}, {8, 8}, {-8, 8}};
  const Field f = Field::createWithOptionalZone("c", c, std::nullopt, "c.geojson");
  EXPECT_FALSE(f.hasZone());
  EXPECT_TRUE(f.contains(f.home()));
  EXPECT_FALSE(f.contains(Vec2(0, 0)));
  EXPECT_NE(errorOf([&] { (void)f.zone(); }).find("no collection zone"), std::string::npos);
  // With a hole over the centroid the home moves off it too.
  PolygonWithHoles s = square(10.0);
  s.holes.push_back(squareRing(Vec2(0, 0), 2.0));
  const Field g = Field::createWithOptionalZone("s", s, std::nullopt);
  EXPECT_TRUE(g.contains(g.home()));
  // A field with a zone keeps its centre as home.
  const Field h = Field::create("h", square(10.0), CollectionZone{Vec2(1, 2), 1.0});
  EXPECT_TRUE(h.hasZone());
  EXPECT_EQ(h.home(), Vec2(1, 2));
}

TEST(Field, RejectsNonFiniteCoordinates) {
  PolygonWithHoles p = square(10.0);
  p.outer[2].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf([&] { (void)Field::create("f", p, {}, "s"); }).find("non-finite"),
            std::string::npos);
}

TEST(Field, RemoveRepeatedVerticesKeepsNaNVertices) {
  Ring r = squareRing(Vec2::Zero(), 1.0);
  r[1].y() = std::numeric_limits<double>::quiet_NaN();
  removeRepeatedVertices(r);
  EXPECT_EQ(r.size(), 4u);
}

TEST(Field, RemoveRepeatedVerticesDropsDuplicatesAndClosure) {
  Ring r = {Vec2(0, 0), Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(1, 1), Vec2(0, 0)};
  removeRepeatedVertices(r);
  EXPECT_EQ(r.size(), 3u);
}

}  // namespace
}  // namespace swarmplan
