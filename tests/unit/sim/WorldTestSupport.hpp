#pragma once
// Helpers shared by the World, Sensor, Bus and Simulation tests: square test fields, an ideal
// (noise-free) parameter set built here rather than through applyNoiseProfile, and scripted
// controllers, so the World is tested without the behaviour state machine.

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/swarm/Controller.hpp"

namespace swarmplan::testing {

inline Field squareField(double side, std::vector<Ring> rocks = {}, double zoneSide = 1.0) {
  PolygonWithHoles region;
  region.outer = squareRing(Vec2::Zero(), side);
  region.holes = std::move(rocks);
  return Field::create("test", std::move(region), CollectionZone{Vec2::Zero(), zoneSide}, "test");
}

/// The box the World's spatial grids cover: the field's bounds padded by 1 m (the components'
/// tests build their grids over it as the World does).
inline Box2 worldBox(const Field& field) {
  return {field.bounds().min - Vec2(1.0, 1.0), field.bounds().max + Vec2(1.0, 1.0)};
}

/// Every noise, drift and grab failure off.
inline WorldParams idealParams() {
  WorldParams p;
  p.sonar.noiseSigma = 0.0;
  p.gps.noiseSigma = 0.0;
  p.gps.driftSigma = 0.0;
  p.imu.yawNoiseSigma = 0.0;
  p.imu.yawDriftRate = 0.0;
  p.odometry.linearNoise = 0.0;
  p.odometry.angularNoise = 0.0;
  p.gripper.successProbability = 1.0;
  return p;
}

/// The `gazebo` world profile with every noise off and no start delay: its geometry alone.
inline WorldParams quietGazeboParams() {
  WorldParams p;
  applyWorldProfile(p, "gazebo");
  p.sonar.noiseSigma = p.gps.noiseSigma = p.imu.yawNoiseSigma = 0.0;
  p.gps.noiseSigmaY = p.imu.yawRateNoiseSigma = p.imu.yawRateBiasRate = 0.0;
  p.startDelay = 0.0;
  return p;
}

/// A controller whose step is a lambda.
class ScriptedController final : public Controller {
 public:
  using Step = std::function<void(SimTime, RoverIO&)>;
  explicit ScriptedController(Step step, std::string name = "scripted")
      : step_(std::move(step)), name_(std::move(name)) {}
  void step(SimTime now, RoverIO& io) override { step_(now, io); }
  [[nodiscard]] std::string_view stateName() const override { return name_; }

 private:
  Step step_;
  std::string name_;
};

inline std::vector<std::unique_ptr<Controller>> scripted(int n,
                                                         const ScriptedController::Step& step) {
  std::vector<std::unique_ptr<Controller>> out;
  for (int i = 0; i < n; ++i) out.push_back(std::make_unique<ScriptedController>(step));
  return out;
}

inline std::vector<std::unique_ptr<Controller>> idle(int n) {
  return scripted(n, [](SimTime, RoverIO&) {});
}

}  // namespace swarmplan::testing
