// The coverage certificate on hand-made paths: it must see excursions that vertices alone would
// hide, and measure coverage to within the raster's resolution.

#include <gtest/gtest.h>

#include <vector>

#include "../../../planners/src/coverage/CoverageCertificate.hpp"

namespace swarmplan {
namespace {

const std::vector<PolygonWithHoles> kSquareWithHole{
    {{Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10)},
     {{Vec2(4, 4), Vec2(4, 6), Vec2(6, 6), Vec2(6, 4)}}}};
constexpr double kTolerance = 1e-9;

TEST(CoverageCertificate, SeesASegmentThroughAHoleBetweenInsideVertices) {
  // Both ends are inside the part; the segment crosses the 2 m hole through its middle.
  const std::vector<Vec2> path{Vec2(2, 5), Vec2(8, 5)};
  const CoverageCertificate c =
      coverage::certifyCoverage(kSquareWithHole, kSquareWithHole, path, 1.0, 0.0, kTolerance);
  EXPECT_NEAR(c.maxExcursion, 1.0, 0.02);  // the hole's centre is 1 m from its walls
}

TEST(CoverageCertificate, SeesACornerCutOutsideTheOuterRing) {
  // An L-shaped part; the diagonal between two inside points cuts across the missing corner.
  const std::vector<PolygonWithHoles> ell{
      {{Vec2(0, 0), Vec2(10, 0), Vec2(10, 4), Vec2(4, 4), Vec2(4, 10), Vec2(0, 10)}, {}}};
  const std::vector<Vec2> path{Vec2(9, 2), Vec2(2, 9)};
  const CoverageCertificate c = coverage::certifyCoverage(ell, ell, path, 1.0, 0.0, kTolerance);
  EXPECT_GT(c.maxExcursion, 0.5);
  // Going around the corner instead stays inside.
  const std::vector<Vec2> around{Vec2(9, 2), Vec2(3, 3), Vec2(2, 9)};
  EXPECT_EQ(coverage::certifyCoverage(ell, ell, around, 1.0, 0.0, kTolerance).maxExcursion, 0.0);
}

TEST(CoverageCertificate, CoveredFractionMatchesTheSweptArea) {
  const std::vector<PolygonWithHoles> square{
      {{Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10)}, {}}};
  // One 2 m wide swath along y = 1 covers the band 0 <= y <= 2 and the end caps' halves.
  const std::vector<Vec2> swath{Vec2(1, 1), Vec2(9, 1)};
  const double capsule = 8.0 * 2.0 + kPi * 1.0;  // fully inside: a 1 m margin everywhere
  for (double frame : {0.0, 0.7}) {
    const CoverageCertificate c =
        coverage::certifyCoverage(square, square, swath, 2.0, frame, kTolerance);
    EXPECT_NEAR(c.coveredFraction, capsule / 100.0, 0.004) << "frame " << frame;
    EXPECT_EQ(c.maxExcursion, 0.0);
  }
  // A point path covers a disc; it spans only 5 rows (w/5 apart), so the midpoint rule is off by
  // a few percent of the disc.
  const CoverageCertificate dot =
      coverage::certifyCoverage(square, square, {Vec2(5, 5)}, 4.0, 0.0, kTolerance);
  EXPECT_NEAR(dot.coveredFraction, kPi * 4.0 / 100.0, 0.01);
}

}  // namespace
}  // namespace swarmplan
