#include "PathNavigator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

namespace {

/// Keeps a planner's copy of the map's obstacle points at the map's version.
void syncMap(PathPlanner& planner, const SharedMapView* map, bool& has, std::uint64_t& version) {
  if (map == nullptr) return;
  const std::uint64_t v = map->obstacleVersion();
  if (has && v == version) return;
  planner.setObstacles(*map);
  has = true;
  version = v;
}

}  // namespace

PathNavigator::PathNavigator(const PathParams& params, const DriveParams& drive,
                             const BehaviourEnvironment& environment)
    : params_(params), environment_(environment), follower_(drive) {
  const auto& names = PathPlanner::plannerNames();
  if (std::find(names.begin(), names.end(), params_.planner) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw UnknownNameError("path.planner '" + params_.planner + "' is not one of: " + list);
  }
  if (params_.enabled && environment_.knownField != nullptr &&
      !environment_.knownField->holes().empty())
    rocks_.emplace(*environment_.knownField, params_.clearance + params_.margin);
  bucket_ = 2.0 * params_.workBudget;
}

PathNavigator::~PathNavigator() = default;

void PathNavigator::reset() {
  mode_ = Mode::Idle;
  follower_.clear();
}

bool PathNavigator::anyObstacleKnown() const {
  if (!params_.enabled || environment_.knownField == nullptr) return false;
  return rocks_.has_value() || environment_.map != nullptr;
}

bool PathNavigator::lineBlocked(const Vec2& a, const Vec2& b, bool askMap) const {
  if (rocks_ && rocks_->obstacleAlong(a, b)) return true;
  if (!askMap || environment_.map == nullptr) return false;
  // The way ahead: from `pad` ahead of the rover, so that an echo beside or behind it (the one
  // it just turned away from) does not count, while one in front still lies within pad.
  const double pad = params_.clearance + params_.margin;
  const double length = (b - a).norm();
  const Vec2 from = length > pad ? Vec2(a + (b - a) * (pad / length)) : b;
  return environment_.map->obstacleAlong(from, b, pad);
}

bool PathNavigator::retarget(const Vec2& target) {
  const std::vector<Vec2>& path = follower_.path();
  if (path.empty() || follower_.nextWaypoint() >= path.size()) return false;
  const std::size_t last = path.size() - 1;
  // The leg into the new target starts at the waypoint before the last one, or at the last
  // one itself when the rover is already heading for it.
  const std::size_t keep = std::max(follower_.nextWaypoint(), last > 0 ? last - 1 : 0);
  std::vector<Vec2> bent(path.begin() + static_cast<std::ptrdiff_t>(follower_.nextWaypoint()),
                         path.begin() + static_cast<std::ptrdiff_t>(keep) + 1);
  const Vec2 from = bent.back();
  if (rocks_ && rocks_->obstacleAlong(from, target)) return false;
  if (environment_.map != nullptr && environment_.map->obstacleAlong(from, target, pathClearance_))
    return false;
  if (keep == last)
    bent.back() = target;
  else
    bent.push_back(target);
  follower_.setPath(bent);
  goal_ = target;
  return true;
}

bool PathNavigator::canPlan(double now) {
  const double capacity = 2.0 * params_.workBudget;
  if (now > bucketTime_) {
    bucket_ = std::min(capacity, bucket_ + (now - bucketTime_) * params_.workRate);
    bucketTime_ = now;
  }
  return bucket_ >= params_.workBudget;
}

bool PathNavigator::restOfPathBlocked(const Vec2& position) const {
  if (environment_.map == nullptr) return false;
  const std::vector<Vec2>& path = follower_.path();
  Vec2 from = position;
  for (std::size_t k = follower_.nextWaypoint(); k < path.size(); ++k) {
    if (environment_.map->obstacleAlong(from, path[k], pathClearance_)) return true;
    from = path[k];
  }
  return false;
}

void PathNavigator::plan(double now, const Pose2& pose, const Vec2& target) {
  ++attempt_;
  ++plans_;
  PathPlannerOptions options;
  options.planner = params_.planner;
  options.workBudget = params_.workBudget;
  options.clearance = params_.clearance + params_.margin;
  if (!planner_)
    planner_ =
        std::make_unique<PathPlanner>(*environment_.knownField, options, environment_.plannerSeed);
  syncMap(*planner_, environment_.map, plannerHasMap_, plannerMapVersion_);
  PathResult r = planner_->plan(pose, target, attempt_);
  bucket_ -= static_cast<double>(r.work);
  workSpent_ += r.work;
  pathClearance_ = options.clearance;
  // Too near an obstacle to start or end with the margin: try again with the clearance alone,
  // when the bucket still holds a plan's budget.
  if ((r.outcome == PathOutcome::InvalidStart || r.outcome == PathOutcome::InvalidGoal) &&
      params_.margin > 0.0 && canPlan(now)) {
    options.clearance = params_.clearance;
    if (!tightPlanner_) {
      tightPlanner_ = std::make_unique<PathPlanner>(*environment_.knownField, options,
                                                    environment_.plannerSeed);
      tightHasMap_ = false;
    }
    syncMap(*tightPlanner_, environment_.map, tightHasMap_, tightMapVersion_);
    r = tightPlanner_->plan(pose, target, attempt_);
    bucket_ -= static_cast<double>(r.work);
    workSpent_ += r.work;
    pathClearance_ = options.clearance;
  }
  goal_ = target;
  if (environment_.map != nullptr) mapVersion_ = environment_.map->obstacleVersion();
  if (r.outcome == PathOutcome::Exact) {
    follower_.setPath(r.waypoints);
    mode_ = Mode::Path;
  } else {
    follower_.clear();
    mode_ = Mode::Fallback;
    retryAt_ = now + params_.retryPeriod;
  }
}

WaypointDriveResult PathNavigator::step(double now, const Pose2& pose, const Vec2& target,
                                        double speed, double tolerance, WaypointDriver& straight) {
  if (!anyObstacleKnown()) {
    return straight.step(pose, target, speed, tolerance);
  }
  const std::uint64_t version =
      environment_.map != nullptr ? environment_.map->obstacleVersion() : 0;
  bool moved = (target - goal_).norm() > params_.retargetDistance;
  if (mode_ == Mode::Path && moved) {
    if (retarget(target))
      moved = false;
    else
      reset();
  }
  if (mode_ == Mode::Fallback && (moved || now >= retryAt_)) reset();
  if (mode_ == Mode::Path && version != mapVersion_) {
    mapVersion_ = version;
    if (restOfPathBlocked(pose.position)) reset();
  }
  // Twice at most: a path that ends this tick hands over to the straight line at once.
  for (int pass = 0; pass < 2; ++pass) {
    if (mode_ == Mode::Idle || mode_ == Mode::Straight) {
      // The rocks are asked every tick (the rover drifts off the line it checked); the map
      // only when it changed, the target moved, or the line is new.
      const bool askMap = mode_ == Mode::Idle || moved || version != mapVersion_;
      if (!lineBlocked(pose.position, target, askMap)) {
        if (mode_ != Mode::Straight) straight.reset();
        mode_ = Mode::Straight;
        goal_ = target;
        mapVersion_ = version;
        return straight.step(pose, target, speed, tolerance);
      }
      if (canPlan(now)) {
        plan(now, pose, target);
      } else {
        // Out of planning work: straight on, sonar avoidance, and a plan once it has refilled.
        follower_.clear();
        mode_ = Mode::Fallback;
        goal_ = target;
        retryAt_ = now + (params_.workBudget - bucket_) / params_.workRate;
      }
    }
    if (mode_ == Mode::Fallback) {
      return straight.step(pose, target, speed, tolerance);
    }
    const PathFollowResult r = follower_.step(pose, speed, tolerance);
    if (!r.finished) {
      WaypointDriveResult out;
      out.command = r.command;
      out.distance = (target - pose.position).norm();
      return out;
    }
    // The end of the path: the target itself when it has not moved since.
    reset();
    if ((target - pose.position).norm() <= tolerance) {
      WaypointDriveResult out;
      out.reached = true;
      return out;
    }
  }
  return straight.step(pose, target, speed, tolerance);
}

}  // namespace swarmplan
