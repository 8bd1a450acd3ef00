#include "CubePusher.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "RoverFrame.hpp"

namespace swarmplan::detail {

namespace {
// Spots tried on each side of a pushed cube's exit point before it may touch another cube.
constexpr int kPushLanes = 8;
}  // namespace

CubePusher::CubePusher(const RoverBodyParams& body, double cubeSize)
    : body_(body), cubeSize_(cubeSize) {}

void CubePusher::push(const std::vector<RoverTruth>& truth, const std::vector<Pose2>& previous,
                      const std::vector<Vec2>& headings, CubeStore& cubes,
                      StaticObstacles& statics) {
  const RoverBodyParams& b = body_;
  const double hl = 0.5 * b.length, hw = 0.5 * b.width;
  const double halfDiagonal = std::hypot(hl, hw);
  const double half = 0.5 * cubeSize_;
  constexpr double kMargin = 1e-4;  // pushed just clear of the body edge
  const int n = static_cast<int>(truth.size());
  underBody_.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const Pose2& pose = truth[i].pose;
    const Pose2& before = previous[i];
    if (pose.position == before.position && pose.yaw == before.yaw) continue;
    scratch_.clear();
    const Vec2 p = pose.position;
    const RoverFrame frame(pose.position, headings[static_cast<std::size_t>(i)]);
    // Only cubes under the body are candidates; the test is cheap, the push is not.
    cubes.forEachOnGround(p - Vec2(halfDiagonal, halfDiagonal),
                          p + Vec2(halfDiagonal, halfDiagonal), [&](int c, const Vec2& at) {
                            const Vec2 rel = frame.toLocal(at);
                            if (std::abs(rel.x()) < hl && std::abs(rel.y()) < hw)
                              scratch_.push_back(c);
                          });
    underBody_[static_cast<std::size_t>(i)] = static_cast<int>(scratch_.size());
    if (scratch_.empty()) continue;
    const Vec2 fwd(frame.c, frame.s);
    const Vec2 left(-fwd.y(), fwd.x());
    for (int c : scratch_) {
      const Vec2 rel = frame.toLocal(cubes.position(c));
      // Out through the nearest side of the body that leads to free ground.
      struct Exit {
        double depth;
        Vec2 to;
        Vec2 along;  ///< direction of that side of the body
      };
      Exit exits[4] = {
          {hl - rel.x(), p + (hl + kMargin) * fwd + rel.y() * left, left},
          {hl + rel.x(), p - (hl + kMargin) * fwd + rel.y() * left, left},
          {hw - rel.y(), p + rel.x() * fwd + (hw + kMargin) * left, fwd},
          {hw + rel.y(), p + rel.x() * fwd - (hw + kMargin) * left, fwd},
      };
      std::sort(std::begin(exits), std::end(exits),
                [](const Exit& x, const Exit& y) { return x.depth < y.depth; });
      const Vec2 from = cubes.position(c);
      auto reachable = [&](const Vec2& to) {
        return statics.freeSegment(from, to, half) && statics.contains(to);
      };
      // Cubes are solid: a pushed cube goes to the nearest spot along that side that is a cube
      // apart from every other cube on the ground (a pile row pushed along its own line would
      // otherwise collapse onto one point). Any spot on the side's line is off the body.
      bool moved = false;
      for (const Exit& e : exits) {
        for (int k = 0; k <= 2 * kPushLanes && !moved; ++k) {
          const int lane = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
          const Vec2 to = e.to + (lane * cubeSize_) * e.along;
          if (!cubes.clearOfOthers(c, to, cubeSize_) || !reachable(to)) continue;
          cubes.setOnGround(c, to);
          moved = true;
        }
        if (moved) break;
      }
      // A crowd with no free spot nearby: off the body through the nearest open side anyway.
      for (const Exit& e : exits) {
        if (moved) break;
        if (reachable(e.to)) {
          cubes.setOnGround(c, e.to);
          moved = true;
        }
      }
    }
  }
}

}  // namespace swarmplan::detail
