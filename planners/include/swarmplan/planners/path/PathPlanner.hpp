#pragma once
// PathPlanner: collision-free paths for one rover through a field, around its walls, its holes
// (rocks) and obstacle points (the obstacle layer of a SharedMapView), every one of them grown
// by a clearance (the rover's footprint radius by default). Planning happens in R^2, the
// rover's position: the competition rovers turn in place, so a pose's yaw does not constrain
// the path. OMPL does the sampling; OMPL types never leave PathPlanner.cpp.
//
// Contract:
// - Validity is exact geometry (FreeSpace): a state is valid when it lies in the free area at
//   least `clearance` from every wall, hole edge and obstacle point; a motion is valid when the
//   whole segment is (segment-to-segment distances, nothing sampled along it). Every waypoint
//   and every leg of a returned path satisfies this.
// - Determinism: plan() is a pure function of (field, obstacle points, options, seed, from, to,
//   attempt). Each call seeds every sampler and the planner's own generator from
//   (seed, attempt) through swarmplan::Rng; OMPL's global seed plays no part. Planning stops
//   after a budget of work (validity checks, motion checks and termination polls), never
//   after a time; the optional `cancel` guard (for example a wall-clock limit in apps/) ends
//   it early and is reported as Timeout.
// - Outcomes are values (PathOutcome); InputError only for bad options (an unknown planner
//   name, a negative clearance, a budget < 1) and non-finite coordinates.
// - A straight line that keeps the clearance is returned as it is, without OMPL.
// Not thread-safe for setObstacles(); concurrent plan() calls on one instance are safe.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/SharedMapView.hpp"
#include "swarmplan/planners/path/FreeSpace.hpp"

namespace swarmplan {

enum class PathOutcome {
  Exact,         ///< a path from the start to the goal
  Approximate,   ///< the budget ran out; the path ends at the reached state nearest the goal
  Timeout,       ///< the budget ran out (or the guard fired) without any path
  InvalidStart,  ///< the start is outside the free space
  InvalidGoal,   ///< the goal is outside the free space (in or too near a rock or a wall)
};

[[nodiscard]] std::string_view toString(PathOutcome outcome);

struct PathPlannerOptions {
  std::string planner = "RRTConnect";  ///< one of PathPlanner::plannerNames()
  /// m kept from walls, rocks and obstacle points: the Swarmathon rover's footprint radius,
  /// half the diagonal of its 0.26 m x 0.34 m body (callers pass their own rover's)
  double clearance = 0.214;
  long workBudget = 50000;  ///< validity checks + motion checks + termination polls
  /// m, longest edge a tree planner adds per step (0: OMPL's default, a fifth of the field's
  /// extent); ignored by planners without a range
  double range = 0.0;
  bool simplify = true;         ///< shorten the path (seeded, deterministic)
  double goalTolerance = 1e-3;  ///< m, an exact path ends this close to the goal
};

struct PathResult {
  PathOutcome outcome = PathOutcome::Timeout;
  std::vector<Vec2> waypoints;  ///< from the start; empty unless Exact or Approximate
  double length = 0.0;          ///< m, along the waypoints
  double goalDistance = 0.0;    ///< m from the last waypoint to the goal (0 when Exact)
  long work = 0;                ///< work spent (same unit as workBudget)
  bool cancelled = false;       ///< the cancel guard ended planning
  [[nodiscard]] bool found() const { return outcome == PathOutcome::Exact; }
};

class PathPlanner {
 public:
  /// Throws InputError (UnknownNameError for the planner name) for bad options.
  PathPlanner(const Field& field, const PathPlannerOptions& options, std::uint64_t seed);
  ~PathPlanner();
  PathPlanner(PathPlanner&&) noexcept;
  PathPlanner& operator=(PathPlanner&&) noexcept;

  /// Replaces the obstacle points the paths keep clear of.
  void setObstacles(std::span<const Vec2> points);
  /// Takes the obstacle points of a shared map (a copy: later map changes need another call).
  void setObstacles(const SharedMapView& map);

  /// A path from `from` (its yaw is not used) to `to`. `attempt` varies the random streams for
  /// a retry of the same request; `cancel`, polled with the termination condition, ends
  /// planning early when it returns true.
  [[nodiscard]] PathResult plan(const Pose2& from, const Vec2& to, std::uint64_t attempt = 0,
                                const std::function<bool()>& cancel = {}) const;

  [[nodiscard]] const PathPlannerOptions& options() const;
  [[nodiscard]] const FreeSpace& freeSpace() const;

  /// The planners that can be named: OMPL's geometric planners that work in R^2, run in one
  /// thread and can be seeded; RRTConnect first (the default).
  [[nodiscard]] static const std::vector<std::string>& plannerNames();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Length of a polyline (m).
[[nodiscard]] double polylineLength(std::span<const Vec2> points);

}  // namespace swarmplan
