// CameraModel on its own: a frame holds exactly the cubes on its ground footprint (in the rover
// frame), the zone's edge tags where the footprint covers them, and arrives after the latency.

#include <gtest/gtest.h>

#include <vector>

#include "WorldTestSupport.hpp"
#include "world/CameraModel.hpp"
#include "world/CubeStore.hpp"
#include "world/RoverFrame.hpp"

namespace swarmplan {
namespace {

using testing::squareField;

struct CameraScene {
  Field field;
  CameraParams params;
  detail::CubeStore cubes;
  detail::CameraModel camera;
  CameraScene(Field f, const CameraParams& p, const std::vector<Vec2>& cubePositions,
              int rovers = 1)
      : field(std::move(f)), params(p) {
    const Box2 box = testing::worldBox(field);
    cubes = detail::CubeStore(field, detail::UniformGrid(box, 1.0), cubePositions);
    camera = detail::CameraModel(params, field.zone(), rovers);
  }
};

int count(const CameraFrame& f, TagKind kind) {
  int n = 0;
  for (const TagDetection& d : f.tags) n += d.kind == kind ? 1 : 0;
  return n;
}

TEST(CameraModel, AFrameHoldsExactlyTheCubesOnItsFootprint) {
  // Rover at (-3, 0) facing east: the footprint spans x in [-3 + near, -3 + far].
  CameraParams p;
  const double mid = 0.5 * (p.nearRange + p.farRange);
  const std::vector<Vec2> cubes = {
      Vec2(-3.0 + mid, 0.0),                // on it, straight ahead
      Vec2(-3.0 + mid, 0.05),               // on it, a little left
      Vec2(-3.0 + p.farRange + 0.05, 0.0),  // beyond the far edge
      Vec2(-3.0 + 0.5 * p.nearRange, 0.0),  // under the near edge
      Vec2(-3.0 + mid, 1.0),                // outside the field of view
  };
  CameraScene s(squareField(10.0), p, cubes);
  const CameraCapture capture = s.camera.capture(0, 0.0, Vec2(-3.0, 0.0), Vec2(1.0, 0.0), s.cubes);
  EXPECT_EQ(capture.rover, 0);
  CameraFrame frame;
  s.camera.deliver(0, p.latency, frame);
  EXPECT_EQ(frame.captured.seconds, 0.0);
  ASSERT_EQ(count(frame, TagKind::Cube), 2);
  for (const TagDetection& d : frame.tags) {
    EXPECT_NEAR(d.relative.x(), mid, 1e-12);
    EXPECT_TRUE(std::abs(d.relative.y()) < 1e-12 || std::abs(d.relative.y() - 0.05) < 1e-12);
  }
  // The footprint is the trapezoid the parameters describe, corners in ring order.
  const double tanHalf = std::tan(0.5 * p.horizontalFov);
  EXPECT_NEAR(capture.footprint[0].y(), p.nearRange * tanHalf, 1e-12);
  EXPECT_NEAR(capture.footprint[2].y(), -p.farRange * tanHalf, 1e-12);
  EXPECT_NEAR(capture.footprint[3].x(), -3.0 + p.farRange, 1e-12);
}

TEST(CameraModel, FramesArriveOnlyOnceTheirLatencyHasPassed) {
  CameraParams p;
  CameraScene s(squareField(10.0), p, {});
  s.camera.capture(0, 0.0, Vec2(-3.0, 0.0), Vec2(1.0, 0.0), s.cubes);
  s.camera.capture(0, 0.1, Vec2(-3.0, 0.0), Vec2(1.0, 0.0), s.cubes);
  CameraFrame frame;
  s.camera.deliver(0, p.latency - 0.05, frame);
  EXPECT_LT(frame.captured.seconds, 0.0);  // nothing yet
  s.camera.deliver(0, p.latency, frame);
  EXPECT_EQ(frame.captured.seconds, 0.0);
  s.camera.deliver(0, p.latency + 0.1, frame);
  EXPECT_NEAR(frame.captured.seconds, 0.1, 1e-12);
}

TEST(CameraModel, ZoneTagsLineTheZoneAtTheirSpacingAndAreSeenNearIt) {
  CameraParams p;
  CameraScene s(squareField(10.0, {}, 1.0), p, {});
  // Four edges of 1 m, a tag every 0.25 m from each corner.
  EXPECT_EQ(s.camera.zoneTags().size(), 16u);
  for (const Vec2& tag : s.camera.zoneTags()) EXPECT_NEAR(tag.cwiseAbs().maxCoeff(), 0.5, 1e-12);
  // Facing the zone's west edge from just outside it: some of that edge's tags are seen.
  s.camera.capture(0, 0.0, Vec2(-0.9, 0.0), Vec2(1.0, 0.0), s.cubes);
  CameraFrame frame;
  s.camera.deliver(0, p.latency, frame);
  EXPECT_GT(count(frame, TagKind::Zone), 0);
  // Far from it: none.
  s.camera.capture(0, 1.0, Vec2(-4.0, 0.0), Vec2(1.0, 0.0), s.cubes);
  s.camera.deliver(0, 1.0 + p.latency, frame);
  EXPECT_EQ(count(frame, TagKind::Zone), 0);
}

}  // namespace
}  // namespace swarmplan
