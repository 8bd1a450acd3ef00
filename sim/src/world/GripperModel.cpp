#include "GripperModel.hpp"

#include <cmath>

#include "Tolerances.hpp"

namespace swarmplan::detail {

GripperModel::GripperModel(const GripperParams& params, double graspRadius, double cubeSize,
                           std::uint64_t seed, int rovers)
    : params_(params), graspRadius_(graspRadius), cubeSize_(cubeSize) {
  grippers_.reserve(static_cast<std::size_t>(rovers));
  for (int i = 0; i < rovers; ++i)
    grippers_.push_back(Gripper{Rng(seed, RngCategory::Gripper, static_cast<std::uint64_t>(i))});
}

void GripperModel::step(int i, std::optional<GripperCommand> command, double t, double tEnd,
                        RoverTruth& truth, const Vec2& gripperPoint, CubeStore& cubes,
                        StaticObstacles& statics) {
  const GripperParams& gp = params_;
  Gripper& r = grippers_[static_cast<std::size_t>(i)];
  if (command) {
    if (*command == GripperCommand::Close &&
        (r.state == GripperState::Open || r.state == GripperState::Empty)) {
      r.state = GripperState::Closing;
      r.since = t;
      r.grabDecided = false;
    } else if (*command == GripperCommand::Open &&
               (r.state == GripperState::Closing || r.state == GripperState::Holding ||
                r.state == GripperState::Empty)) {
      r.state = GripperState::Opening;
      r.since = t;
    }
  }
  // Timed transitions: a state is reached by the end of the tick in which its time elapses,
  // so the controller sees it on the first step at or after that time.
  if (r.state == GripperState::Closing) {
    if (!r.grabDecided && tEnd + kTimeEps >= r.since + gp.closeTime) {
      r.grabDecided = true;
      decideGrab(i, truth, gripperPoint, cubes);
    }
    if (r.grabDecided && tEnd + kTimeEps >= r.since + gp.closeTime + gp.liftTime)
      r.state = truth.carriedCube >= 0 ? GripperState::Holding : GripperState::Empty;
  } else if (r.state == GripperState::Opening) {
    if (tEnd + kTimeEps >= r.since + gp.openTime) {
      release(truth, gripperPoint, cubes, statics);
      r.state = GripperState::Open;
    }
  } else if (r.state == GripperState::Holding && gp.slipHazard > 0.0 && truth.carriedCube >= 0 &&
             r.rng.bernoulli(1.0 - std::exp(-gp.slipHazard * (tEnd - t)))) {
    // The held cube slips out (gripper.slip_hazard): on the ground at the gripper point, the
    // fingers closed on nothing.
    release(truth, gripperPoint, cubes, statics);
    ++truth.slips;
    r.state = GripperState::Empty;
  }
}

void GripperModel::decideGrab(int i, RoverTruth& rt, const Vec2& g, CubeStore& cubes) {
  if (rt.carriedCube >= 0) return;
  const double reach = graspRadius_;
  int nearest = -1;
  double bestD2 = reach * reach;
  cubes.forEachOnGround(g - Vec2(reach, reach), g + Vec2(reach, reach), [&](int c, const Vec2& at) {
    const double d2 = (at - g).squaredNorm();
    if (d2 <= bestD2) {
      bestD2 = d2;
      nearest = c;
    }
  });
  if (nearest < 0 ||
      !grippers_[static_cast<std::size_t>(i)].rng.bernoulli(params_.successProbability)) {
    ++rt.failedGrabs;
    return;
  }
  cubes.pickUp(nearest, i, g);
  rt.carriedCube = nearest;
  ++rt.pickups;
}

void GripperModel::release(RoverTruth& rt, const Vec2& g, CubeStore& cubes,
                           StaticObstacles& statics) const {
  const int c = rt.carriedCube;
  if (c < 0) return;
  // On the ground at the gripper point; if that is in or too near a wall or rock (the rover
  // pressing against it), as far out along the rover's axis as is free. The rover's centre is
  // always free, so the cube never leaves the field.
  const Vec2 centre = rt.pose.position;
  const double half = 0.5 * cubeSize_;
  Vec2 at = centre;
  for (double f : {1.0, 0.75, 0.5, 0.25}) {
    const Vec2 q = centre + f * (g - centre);
    if (statics.freeSegment(centre, q, half)) {
      at = q;
      break;
    }
  }
  rt.carriedCube = -1;
  cubes.setOnGround(c, at);
  if (cubes.cubes()[static_cast<std::size_t>(c)].state == CubeState::Collected) ++rt.dropoffs;
}

}  // namespace swarmplan::detail
