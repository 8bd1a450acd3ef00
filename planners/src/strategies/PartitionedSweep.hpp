#pragma once
// Internal to planners/src: what the `partitioned` and `relay` strategies share.
//  - keepOut(): the ground a sweep leaves alone, as polygons for repartition(): a band `inset`
//    wide along every wall and rock edge of the known field (rectangles on the edges, 16-gons
//    at the vertices) and the collection zone grown by `zoneClearance` on every side.
//  - sweepPath(): a lawnmower path over a part (planCoverage with no inset of its own: the
//    walls' band is already cut out, so neighbouring parts' swaths meet across their shared
//    cut), its legs split into steps no longer than `maxLeg`.
//  - SweepCursor: follows such a path through the behaviour's reached waypoints, give-ups
//    (avoidance, a lost cube) and drop-offs.
// Field frame, metres. Pure functions; SweepCursor is a value type, not thread-safe.

#include <optional>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan::sweep {

[[nodiscard]] std::vector<PolygonWithHoles> keepOut(const Field& field, double inset,
                                                    double zoneClearance);

[[nodiscard]] std::vector<Vec2> sweepPath(const std::vector<PolygonWithHoles>& part, double swath,
                                          double maxLeg, std::optional<Vec2> start);

/// Follows a waypoint list. A proposal asked for while the rover is within `reachTolerance`
/// of the current target completes it (the behaviour reached it, or gave up close enough for
/// the camera, which looks 0.11-0.74 m ahead, to have seen it); farther away the same target
/// is proposed again, at most `maxRetries` times, then skipped (it is blocked).
class SweepCursor {
 public:
  SweepCursor() = default;
  SweepCursor(double reachTolerance, int maxRetries)
      : reachTolerance_(reachTolerance), maxRetries_(maxRetries) {}

  void reset(std::vector<Vec2> path);
  /// The next target for a rover at `at`; nullopt once the path is done.
  std::optional<Vec2> propose(const Vec2& at);
  /// Where to resume after carrying a cube picked up at `pickup` away: the point of the leg
  /// being driven nearest to it; nullopt when no leg is under way. The next propose() then
  /// gives the same target again without counting a retry.
  std::optional<Vec2> resumePoint(const Vec2& pickup);

  [[nodiscard]] const std::vector<Vec2>& path() const { return path_; }
  /// Index of the last waypoint completed (reached or skipped); -1 for none.
  [[nodiscard]] int completed() const { return next_ - 1; }
  [[nodiscard]] bool done() const { return next_ >= static_cast<int>(path_.size()); }

 private:
  double reachTolerance_ = 0.8;
  int maxRetries_ = 2;
  std::vector<Vec2> path_;
  int next_ = 0;
  bool issued_ = false;
  bool resuming_ = false;
  int retries_ = 0;
};

}  // namespace swarmplan::sweep
