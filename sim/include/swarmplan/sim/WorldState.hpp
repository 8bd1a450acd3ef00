#pragma once
// The ground truth's value types: what the World and its components (sim/src/world/) hold of
// cubes and rovers, the contacts they count and the camera footprints of a tick. Field frame,
// SI units.

#include <array>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

enum class CubeState { Field, Carried, Collected };

struct CubeTruth {
  Vec2 position;
  CubeState state = CubeState::Field;  ///< Collected: centre inside the zone, not carried
  int carrier = -1;                    ///< rover index while carried
};

struct RoverTruth {
  Pose2 pose;
  double linearVelocity = 0.0;
  double angularVelocity = 0.0;
  int carriedCube = -1;
  double distance = 0.0;  ///< m driven
  int pickups = 0;        ///< successful grabs
  int failedGrabs = 0;
  int dropoffs = 0;           ///< cubes released inside the zone
  bool stopped = false;       ///< failed (RoverFailure): no longer stepped, sends nothing
  int slips = 0;              ///< held cubes that slipped out (gripper.slip_hazard)
  int pileStucks = 0;         ///< times the rover rode up onto a pile (body.pile_stuck_probability)
  bool stuck = false;         ///< on a pile now: no forward motion or turn until it reverses
  double stuckSeconds = 0.0;  ///< s spent stuck on piles
  int relocations = 0;        ///< times moved off a pile (body.relocate_after)
};

struct ContactCounts {
  long wall = 0;  ///< rover-tick pairs in contact with a wall
  long rock = 0;
  long rover = 0;              ///< rover-rover pairs in contact per tick
  long rockWhileCarrying = 0;  ///< rover-tick pairs in contact with a rock while holding a cube
};

/// A camera frame captured in the last tick: the true ground footprint of the rover's camera
/// (a trapezoid from camera.near_range to camera.far_range ahead, field frame), corners in
/// ring order (near left, near right, far right, far left).
struct CameraCapture {
  int rover = 0;
  std::array<Vec2, 4> footprint;
};

}  // namespace swarmplan
