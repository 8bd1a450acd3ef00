#pragma once
// BehaviourController: the competition rovers' behaviour state machine around a SearchStrategy.
//
//   search --(cube seen)--> approach --(close)--> pickup --(holding)--> return --(at zone)-->
//   dropoff --(released, backed out)--> resume --(at resume target / none)--> search
//
// When the field's rotation is not told (BehaviourEnvironment::fieldRotation), a calibrate
// state comes first: standing on the start pose, the rover estimates the field's heading in its
// compass and GPS frames with its team (FrameCalibrator) and turns every reading into the field
// frame from then on.
//
// Sonar avoidance (turn in place until clear, then a waypoint ahead) pre-empts driving in
// search, return and resume. Driving to a search waypoint, home, a delivery point or a resume
// target, the rover plans a path (PathPlanner) when the straight line runs into a known
// obstacle (a rock of the known field, an obstacle of the shared map) and follows it
// (PathFollower); see docs/BEHAVIOUR.md "Path following". The pose estimate fuses odometry, IMU and
// GPS, re-anchoring when odometry and averaged GPS disagree by more than a threshold; the zone seen
// by the camera re-estimates home. Sees only its RoverIO. Not thread-safe.

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "swarmplan/planners/strategies/SearchStrategy.hpp"
#include "swarmplan/swarm/BehaviourParams.hpp"
#include "swarmplan/swarm/Controller.hpp"

namespace swarmplan {

enum class BehaviourState { Calibrate, Search, Approach, Pickup, Return, Dropoff, Resume, Avoid };

class FrameCalibrator;

/// What a rover knows of its world beyond its sensors. Pointers may be null; what they point
/// to must outlive the controller.
struct BehaviourEnvironment {
  const Field* knownField = nullptr;   ///< walls, zone, and the rocks when they are known
  const SharedMapView* map = nullptr;  ///< the swarm's shared visited/obstacle map
  /// Seeds this rover's path planner: the simulator derives it from (run seed, rover id) with
  /// Rng(seed, RngCategory::Planner, id), so that every rover plans its own way, reproducibly.
  std::uint64_t plannerSeed = 0;
  /// rad, the field's heading in the rovers' GPS/compass frame when they are told it (0: the
  /// frames are one, as in Gazebo); nullopt: not told, the behaviour's calibration estimates it
  /// at the start (state calibrate; swarm/FrameCalibrator.hpp).
  std::optional<double> fieldRotation = 0.0;
};

[[nodiscard]] std::string_view toString(BehaviourState s);

class BehaviourController final : public Controller {
 public:
  /// `start` is the rover's known start pose (the rules tell each rover where it starts).
  BehaviourController(std::unique_ptr<SearchStrategy> strategy, const BehaviourParams& params,
                      const Pose2& start, const BehaviourEnvironment& environment = {});
  ~BehaviourController() override;

  void step(SimTime now, RoverIO& io) override;
  [[nodiscard]] std::string_view stateName() const override;

  [[nodiscard]] BehaviourState state() const;
  /// The estimates of the field's frame in the rover's sensor frames (swarm/FrameCalibrator.hpp).
  [[nodiscard]] const FrameCalibrator& calibration() const;
  /// The current pose estimate and home estimate (field frame).
  [[nodiscard]] Pose2 poseEstimate() const;
  [[nodiscard]] Vec2 homeEstimate() const;
  [[nodiscard]] const SearchStrategy& strategy() const;
  /// What it was built with beyond its sensors (known field, shared map, planner seed).
  [[nodiscard]] const BehaviourEnvironment& environment() const;
  /// Paths planned so far, and the planning work they took (PathPlanner's work units; bounded
  /// by path.work_rate, docs/BEHAVIOUR.md).
  [[nodiscard]] int pathPlans() const;
  [[nodiscard]] long pathWork() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan
