#pragma once
// Messages rovers broadcast to each other over the Bus. Plain value types in the field frame
// (metres); the sender's position estimates, never ground truth.

#include <variant>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/RoverId.hpp"
#include "swarmplan/maps/SimTime.hpp"

namespace swarmplan {

/// The sender's estimated pose (sent periodically; lets others tell rovers from obstacles).
struct PoseMessage {
  Pose2 pose;
};
/// A point the sender has searched (anthill's visited points).
struct VisitedMessage {
  Vec2 point;
};
/// An obstacle the sender's sonars met.
struct ObstacleMessage {
  Vec2 point;
};
/// The sender picked up a cube here.
struct PickupMessage {
  Vec2 point;
};
/// The sender saw `count` cubes around here (recruitment, pheromones).
struct CubeSightingMessage {
  Vec2 point;
  int count = 1;
};
/// The sender left a cube here for another rover to carry on (relay).
struct CubeLeftMessage {
  Vec2 point;
};
/// The sender claims a task (a cube, a part) so others leave it alone.
struct ClaimMessage {
  int task = 0;
  Vec2 point;
};
/// The sender changed role (e.g. relay search rover -> drop-off rover).
struct RoleChangeMessage {
  int role = 0;
};
/// The sender finished (or abandoned) its part of a partition plan.
struct PartDoneMessage {
  int part = 0;
};

/// The sender's start-up calibration: the field's heading in its compass frame (rad); the
/// team's mean is the field's heading in the GPS frame (swarm/FrameCalibrator.hpp).
struct CalibrationMessage {
  double compassOffset = 0.0;
};

using Message = std::variant<PoseMessage, VisitedMessage, ObstacleMessage, PickupMessage,
                             CubeSightingMessage, CubeLeftMessage, ClaimMessage, RoleChangeMessage,
                             PartDoneMessage, CalibrationMessage>;

struct Envelope {
  RoverId from;
  SimTime sent;
  Message message;
};

}  // namespace swarmplan
