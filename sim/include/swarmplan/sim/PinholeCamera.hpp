#pragma once
// PinholeCamera: the competition rover's camera as a pinhole at its mount (CameraParams with
// pinhole = true): `mountX`, `mountY` ahead/left of the rover centre, `height` above the ground,
// pitched down by `pitch`, `horizontalFov` over `imageWidth` x `imageHeight` square pixels.
// A square tag is detectable when all four corners project into the image and each edge
// is at least `minTagPixels` long (AprilTag's limit); what the camera covers on the ground follows
// from that geometry. Rover frame: x forward, y left, z up (m); image: u right, v down (px),
// origin at the top-left corner. Immutable after construction; thread-safe to read.

#include <array>
#include <optional>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/scenario/WorldParams.hpp"

namespace swarmplan {

struct ImagePoint {
  double u = 0.0;  ///< px, to the right
  double v = 0.0;  ///< px, down
};

class PinholeCamera {
 public:
  explicit PinholeCamera(const CameraParams& params);

  /// The image point of (x, y, z) in the rover frame; nullopt behind the image plane.
  [[nodiscard]] std::optional<ImagePoint> project(double x, double y, double z) const;
  /// Whether a flat square tag of side `size` centred at `centre` (rover frame) on the plane at
  /// height `z`, edges along the rover's axes, is whole in the image with every edge at least
  /// minTagPixels long.
  [[nodiscard]] bool seesFlatTag(const Vec2& centre, double z, double size) const;
  /// The same for an upright square tag (a cube's face) centred at `centre` at height `z`,
  /// facing the camera across the ground (its plane perpendicular to the horizontal line of
  /// sight): the face a camera sees best of a cube, whatever the cube's yaw.
  [[nodiscard]] bool seesUprightTag(const Vec2& centre, double z, double size) const;
  /// Where the rays through the image's corners meet the plane at height `z` (rover frame), in
  /// ring order: near left, near right, far right, far left. A ray that does not come down to
  /// the plane is cut at `maxReach` metres along the ground.
  [[nodiscard]] std::array<Vec2, 4> footprint(double z, double maxReach = 10.0) const;
  [[nodiscard]] double focalLength() const { return focal_; }

 private:
  double mountX_, mountY_, height_;
  double cosPitch_, sinPitch_;
  double focal_;  ///< px
  double cx_, cy_;
  double width_, height2_;  ///< image size, px
  double minEdge_;

  [[nodiscard]] bool seesQuad(const double (&xs)[4], const double (&ys)[4],
                              const double (&zs)[4]) const;
};

}  // namespace swarmplan
