#pragma once
// PathNavigator: how the behaviour drives to a target when obstacles are known. While the
// straight line from the pose estimate to the target keeps `clearance + margin` from every
// known rock (BehaviourEnvironment::knownField's holes) and mapped obstacle
// (BehaviourEnvironment::map), it drives straight with the caller's WaypointDriver. Mapped
// obstacles block only the way ahead: the line is tested from `clearance + margin` ahead of the
// rover, so that the echo a rover has just turned away from (beside or behind it) does not
// make it plan. When the line runs into one, it plans a path (PathPlanner, built on first need)
// and follows it with a PathFollower. A plan is reused while it stays valid: when the target
// moves more than retargetDistance and the path's last leg can be bent to the new target
// without meeting an obstacle, only that leg changes; otherwise, or when the map's
// obstacleVersion() changes and the rest of the path now runs into an obstacle, it plans again.
// Planning work is bounded per rover: a bucket of two plans' work budgets refills at
// `work_rate` per second, and a plan starts only when the bucket holds a whole budget. When no
// path is found (also after a second try with the clearance alone, for a start or goal too near
// an obstacle), or the bucket is short, it drives straight and leaves the rest to sonar
// avoidance, trying again after retryPeriod (or when the bucket has refilled). Private to
// swarm/; field frame, metres, seconds. Not thread-safe.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/planners/path/FreeSpace.hpp"
#include "swarmplan/planners/path/PathPlanner.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"
#include "swarmplan/swarm/PathFollower.hpp"
#include "swarmplan/swarm/WaypointDriver.hpp"

namespace swarmplan {

class PathNavigator {
 public:
  /// Throws InputError when params.planner is not a planner name.
  PathNavigator(const PathParams& params, const DriveParams& drive,
                const BehaviourEnvironment& environment);
  ~PathNavigator();

  /// One tick toward `target` at `speed`, reached within `tolerance`; `straight` drives the
  /// straight legs (the caller's driver, so that its phase carries over).
  WaypointDriveResult step(double now, const Pose2& pose, const Vec2& target, double speed,
                           double tolerance, WaypointDriver& straight);
  /// Forgets the path and any failed target (call when the rover left its course).
  void reset();

  [[nodiscard]] bool followingPath() const { return mode_ == Mode::Path; }
  [[nodiscard]] int plansMade() const { return plans_; }
  /// Planning work spent so far (work units of PathPlanner).
  [[nodiscard]] long workSpent() const { return workSpent_; }

 private:
  enum class Mode { Idle, Straight, Path, Fallback };
  [[nodiscard]] bool anyObstacleKnown() const;
  [[nodiscard]] bool lineBlocked(const Vec2& a, const Vec2& b, bool askMap) const;
  [[nodiscard]] bool restOfPathBlocked(const Vec2& position) const;
  /// Bends the path's last leg to `target` when that leg stays clear; false otherwise.
  bool retarget(const Vec2& target);
  /// Refills the work bucket up to `now`; true when it holds a whole plan's budget.
  bool canPlan(double now);
  void plan(double now, const Pose2& pose, const Vec2& target);

  PathParams params_;
  BehaviourEnvironment environment_;
  std::optional<FreeSpace> rocks_;             ///< the known field, grown by clearance + margin
  std::unique_ptr<PathPlanner> planner_;       ///< clearance + margin, built on first need
  std::unique_ptr<PathPlanner> tightPlanner_;  ///< the clearance alone, for a second try
  PathFollower follower_;
  Mode mode_ = Mode::Idle;
  Vec2 goal_{0.0, 0.0};           ///< the target of the path, the failure or the straight check
  double pathClearance_ = 0.0;    ///< clearance the current path was planned with
  std::uint64_t mapVersion_ = 0;  ///< of the map when the path or line was last checked
  std::uint64_t plannerMapVersion_ = 0;  ///< of the map when planner_ took its obstacles
  bool plannerHasMap_ = false;
  std::uint64_t tightMapVersion_ = 0;
  bool tightHasMap_ = false;
  double retryAt_ = 0.0;
  std::uint64_t attempt_ = 0;
  int plans_ = 0;
  double bucket_ = 0.0;      ///< planning work the rover may still spend
  double bucketTime_ = 0.0;  ///< when bucket_ was last refilled
  long workSpent_ = 0;
};

}  // namespace swarmplan
