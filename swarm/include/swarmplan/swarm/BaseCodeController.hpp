#pragma once
// BaseCodeController (`--behaviour base-code`): the competition's base code as it is
// (BCLab-UNM SwarmBaseCode-ROS, src/behaviours), around a SearchStrategy that stands in for its
// SearchController (the strategy `random-walk` with strategy.site_fidelity=false is that
// controller's correlated walk). What it does, by priority:
//
//   searching:  pickup > obstacle > search        returning:  obstacle > drop-off
//
// - drive: turn in place until the heading error is under basecode.heading_tolerance, then
//   drive while steering; stop and turn again above re_turn_threshold (omega = gain x error);
// - search: the first waypoint is first_leg straight back, then the strategy's waypoints;
// - pickup: the PickUpController's timeline from the lock (blind drive, close at 1.5 s, raise
//   and reverse at 2 s, open at 4 s, re-acquire at 4.2 s, give up at 4.8 s); a nest tag in
//   view aborts it. Confirmation: the gripper reports Holding (the base code reads a held cube
//   on the centre sonar, which in this simulator is blind to cubes) or the tag is nearer than
//   confirm_range before confirm_before;
// - drop-off: to the nest estimate; there without tags a spiral; tags in view steer it in by
//   the left/right counts; inside once more than enter_tag_count tags are in one frame; the
//   drop after drop_delay without tags; open, reverse back_out_time at back_out_speed;
// - obstacles: any sonar under trigger_range (the centre ignored while holding) or, without a
//   cube, a nest tag in view: turn in place until all clear for clear_time, then
//   escape_distance straight ahead;
// - localisation: odometry only; the nest estimate starts nest_distance ahead of the start
//   pose and is moved nest_shift toward the GPS's nest whenever they differ by more than
//   drift_tolerance (the map frame is the mean GPS offset of the last gps_average_count fixes).
//
// No shared map and no messages (the base code has neither): strategies that listen to the
// swarm hear nothing. Sees only its RoverIO. Not thread-safe.

#include <memory>
#include <string_view>

#include "swarmplan/planners/strategies/SearchStrategy.hpp"
#include "swarmplan/swarm/BaseCodeParams.hpp"
#include "swarmplan/swarm/Controller.hpp"

namespace swarmplan {

class BaseCodeController final : public Controller {
 public:
  /// `start` is the rover's known start pose.
  BaseCodeController(std::unique_ptr<SearchStrategy> strategy, const BaseCodeParams& params,
                     const Pose2& start);
  ~BaseCodeController() override;

  void step(SimTime now, RoverIO& io) override;
  /// "search", "approach", "pickup", "return", "dropoff", "avoid".
  [[nodiscard]] std::string_view stateName() const override;

  /// The nest estimate (odometry frame).
  [[nodiscard]] Vec2 nestEstimate() const;
  [[nodiscard]] const SearchStrategy& strategy() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan
