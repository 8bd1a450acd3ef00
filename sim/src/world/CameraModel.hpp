#pragma once
// CameraModel: each rover's forward camera. A frame sees the ground in a trapezoid from
// nearRange to farRange ahead of the rover's centre within the horizontal field of view; it
// holds the cubes on the ground whose centres lie on that footprint and the collection zone's
// edge tags (one every zoneTagSpacing along each edge, from each corner), in the rover frame at
// capture. Frames arrive `latency` after capture, oldest first, from a ring per rover that never
// allocates once warm. Field frame, metres, seconds. Not thread-safe.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "CubeStore.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/sim/PinholeCamera.hpp"
#include "swarmplan/sim/WorldState.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan::detail {

class CameraModel {
 public:
  CameraModel() = default;
  /// `cubeSize`: the cubes' side (the pinhole model sees a cube's face tag half a cube up).
  CameraModel(const CameraParams& params, const CollectionZone& zone, int rovers,
              double cubeSize = 0.05);

  [[nodiscard]] const CameraParams& params() const { return params_; }
  [[nodiscard]] const std::vector<Vec2>& zoneTags() const { return zoneTags_; }

  /// Takes rover `rover`'s frame at time t from (position, unit heading); it is delivered
  /// `latency` later. Returns the frame's true ground footprint.
  /// With camera.detection_probability below 1, each tag in view is kept with that
  /// probability, drawn from `detection` (the rover's sensor stream).
  CameraCapture capture(int rover, double t, const Vec2& position, const Vec2& heading,
                        const CubeStore& cubes, Rng* detection = nullptr);
  /// Moves the frames of `rover` whose latency has passed by time t into `out`, oldest first
  /// (each replaces the one before: `out` ends with the newest due frame).
  void deliver(int rover, double t, CameraFrame& out);
  /// Forgets the frames of `rover` not yet delivered (a camera blackout loses them).
  void dropPending(int rover);

 private:
  /// Frames captured and not yet delivered: a ring reused frame after frame.
  struct Pending {
    std::vector<CameraFrame> frames;
    std::size_t head = 0, count = 0;
  };
  CameraParams params_;
  double tanHalfFov_ = 0.0;
  double zoneReach_ = 0.0;  ///< a frame may see a zone tag only this near the zone's centre
  Vec2 zoneCentre_{0.0, 0.0};
  std::vector<Vec2> zoneTags_;
  std::vector<Pending> pending_;
  // The pinhole model (camera.pinhole, PinholeCamera.hpp): the camera, what it covers in the
  // rover frame on the plane of the cube tags' centres, and the box of candidate tags.
  std::optional<PinholeCamera> pinhole_;
  std::array<Vec2, 4> pinholeFootprint_{};
  Vec2 pinholeLo_{0.0, 0.0}, pinholeHi_{0.0, 0.0};
  double cubeSize_ = 0.05;

  void capturePinhole(CameraFrame& f, const Vec2& position, const Vec2& fwd, const CubeStore& cubes,
                      Rng* detection) const;
};

}  // namespace swarmplan::detail
