#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmplan/swarm/HomeEstimator.hpp"

using namespace swarmplan;

namespace {
// Zone edge tags of a zone centred at `c` that a viewer sees within [near, far] and +-29 deg.
std::vector<TagDetection> visibleTags(const Vec2& c, double side, const Pose2& viewer) {
  std::vector<TagDetection> out;
  const double h = 0.5 * side;
  const int n = 4;
  std::vector<Vec2> tags;
  for (int k = 0; k < n; ++k) {
    const double a = -h + k * side / n;
    tags.insert(tags.end(), {c + Vec2(a, -h), c + Vec2(h, a), c + Vec2(-a, h), c + Vec2(-h, -a)});
  }
  const double co = std::cos(viewer.yaw), si = std::sin(viewer.yaw);
  for (const Vec2& t : tags) {
    const Vec2 d = t - viewer.position;
    const Vec2 rel(co * d.x() + si * d.y(), -si * d.x() + co * d.y());
    if (rel.x() < 0.11 || rel.x() > 0.74 || std::abs(std::atan2(rel.y(), rel.x())) > 0.506)
      continue;
    out.push_back({TagKind::Zone, rel});
  }
  return out;
}
}  // namespace

TEST(HomeEstimator, StartsAtTheOriginAndIgnoresFramesWithoutZoneTags) {
  HomeEstimator h(HomeEstimatorOptions{});
  EXPECT_EQ(h.estimate(), Vec2(0.0, 0.0));
  const std::vector<TagDetection> cubes{{TagKind::Cube, {0.3, 0.0}}};
  EXPECT_FALSE(h.update(Pose2{{2.0, 0.0}, kPi}, cubes));
  EXPECT_EQ(h.updates(), 0);
  EXPECT_TRUE(h.contains({0.49, -0.49}));
  EXPECT_FALSE(h.contains({0.51, 0.0}));
  EXPECT_TRUE(h.contains({0.55, 0.0}, 0.1));
}

// From each side of a zone that is really elsewhere, sightings move the estimate onto it.
TEST(HomeEstimator, SightingsFromAnySideConvergeOnTheTrueCentre) {
  const Vec2 truth(0.35, -0.25);
  for (int side = 0; side < 8; ++side) {
    const double a = side * kPi / 4;  // N, E, S, W and the diagonals
    const Vec2 dir(std::cos(a), std::sin(a));
    HomeEstimator h(HomeEstimatorOptions{1.0, 0.5, 0.1});
    for (int k = 0; k < 12; ++k) {
      // Viewer outside the zone, looking at the centre of the true zone from ~1.1 m.
      const double dist = side % 2 == 0 ? 1.05 : 1.25;
      const Pose2 viewer{truth + dist * dir, wrapAngle(a + kPi)};
      const auto tags = visibleTags(truth, 1.0, viewer);
      ASSERT_FALSE(tags.empty()) << side;
      h.update(viewer, tags);
    }
    if (side % 2 == 1) {
      // A corner shows two edges: both coordinates are fixed.
      EXPECT_LT((h.estimate() - truth).norm(), 0.03) << "side " << side;
    } else {
      // Head-on, one edge fixes the coordinate across it; along it the prior stays as long as
      // the zone it implies still covers every tag seen.
      const int across = std::abs(dir.x()) > 0.5 ? 0 : 1;
      EXPECT_LT(std::abs(h.estimate()[across] - truth[across]), 0.03) << "side " << side;
      EXPECT_LT(std::abs(h.estimate()[1 - across] - truth[1 - across]), 0.5) << "side " << side;
    }
  }
}

TEST(HomeEstimator, AnEdgeFixesTheCentreAcrossItAndBoundsItAlongIt) {
  HomeEstimator h(HomeEstimatorOptions{1.0, 1.0, 0.1}, Vec2(0.0, 0.0));
  // The east edge of a zone centred at (0.2, 0): tags at x = 0.7, y in [-0.25, 0.25].
  const Pose2 viewer{{1.2, 0.0}, kPi};
  const auto tags = visibleTags({0.2, 0.0}, 1.0, viewer);
  ASSERT_GE(tags.size(), 2u);
  ASSERT_TRUE(h.update(viewer, tags));
  EXPECT_NEAR(h.estimate().x(), 0.2, 1e-9);
  EXPECT_NEAR(h.estimate().y(), 0.0, 1e-9);  // the prior already fits the tags along the edge
}

// Beside the zone, almost on the line of its north edge, looking along that edge toward the
// corner (a rover driving home that is about to drop off): the edge says nothing about which
// side of it the centre is, so the (right) prior must stay; it used to be flipped a side away.
TEST(HomeEstimator, AnEdgeSeenAlongItsLineKeepsTheCentreOnThePriorSide) {
  HomeEstimator h(HomeEstimatorOptions{1.0, 1.0, 0.1}, Vec2(0.0, 0.0));
  const Pose2 viewer{{1.06, 0.47}, -2.72};
  const auto tags = visibleTags({0.0, 0.0}, 1.0, viewer);
  ASSERT_GE(tags.size(), 2u);
  ASSERT_TRUE(h.update(viewer, tags));
  EXPECT_LT(h.estimate().norm(), 0.1) << h.estimate().transpose();
}
