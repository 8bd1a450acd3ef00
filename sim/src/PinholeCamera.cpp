#include "swarmplan/sim/PinholeCamera.hpp"

#include <algorithm>
#include <cmath>

namespace swarmplan {

// The camera looks along f = (cos p, 0, -sin p) in the rover frame; image right is the rover's
// -y; image down is d = (-sin p, 0, -cos p). A point q relative to the camera has depth q.f,
// u = cx + F (q.r) / depth, v = cy + F (q.d) / depth.
PinholeCamera::PinholeCamera(const CameraParams& p)
    : mountX_(p.mountX),
      mountY_(p.mountY),
      height_(p.height),
      cosPitch_(std::cos(p.pitch)),
      sinPitch_(std::sin(p.pitch)),
      focal_(0.5 * p.imageWidth / std::tan(0.5 * p.horizontalFov)),
      cx_(0.5 * p.imageWidth),
      cy_(0.5 * p.imageHeight),
      width_(p.imageWidth),
      height2_(p.imageHeight),
      minEdge_(p.minTagPixels) {}

std::optional<ImagePoint> PinholeCamera::project(double x, double y, double z) const {
  const double qx = x - mountX_, qy = y - mountY_, qz = z - height_;
  const double depth = cosPitch_ * qx - sinPitch_ * qz;
  if (!(depth > 1e-9)) return std::nullopt;
  const double right = -qy;
  const double down = -sinPitch_ * qx - cosPitch_ * qz;
  return ImagePoint{cx_ + focal_ * right / depth, cy_ + focal_ * down / depth};
}

bool PinholeCamera::seesFlatTag(const Vec2& centre, double z, double size) const {
  const double h = 0.5 * size;
  const double xs[4] = {centre.x() - h, centre.x() + h, centre.x() + h, centre.x() - h};
  const double ys[4] = {centre.y() - h, centre.y() - h, centre.y() + h, centre.y() + h};
  const double zs[4] = {z, z, z, z};
  return seesQuad(xs, ys, zs);
}

bool PinholeCamera::seesUprightTag(const Vec2& centre, double z, double size) const {
  const double h = 0.5 * size;
  // Across the horizontal line of sight from the camera.
  const double dx = centre.x() - mountX_, dy = centre.y() - mountY_;
  const double len = std::hypot(dx, dy);
  const double ax = len > 1e-12 ? -dy / len : 0.0, ay = len > 1e-12 ? dx / len : 1.0;
  const double xs[4] = {centre.x() - h * ax, centre.x() + h * ax, centre.x() + h * ax,
                        centre.x() - h * ax};
  const double ys[4] = {centre.y() - h * ay, centre.y() + h * ay, centre.y() + h * ay,
                        centre.y() - h * ay};
  const double zs[4] = {z - h, z - h, z + h, z + h};
  return seesQuad(xs, ys, zs);
}

bool PinholeCamera::seesQuad(const double (&xs)[4], const double (&ys)[4],
                             const double (&zs)[4]) const {
  ImagePoint pts[4];
  for (int k = 0; k < 4; ++k) {
    const std::optional<ImagePoint> q = project(xs[k], ys[k], zs[k]);
    if (!q || q->u < 0.0 || q->u > width_ || q->v < 0.0 || q->v > height2_) return false;
    pts[k] = *q;
  }
  const double min2 = minEdge_ * minEdge_;
  for (int k = 0; k < 4; ++k) {
    const ImagePoint& a = pts[k];
    const ImagePoint& b = pts[(k + 1) % 4];
    const double du = a.u - b.u, dv = a.v - b.v;
    if (du * du + dv * dv < min2) return false;
  }
  return true;
}

std::array<Vec2, 4> PinholeCamera::footprint(double z, double maxReach) const {
  // Image corners: bottom-left, bottom-right (near), top-right, top-left (far).
  const double us[4] = {0.0, width_, width_, 0.0};
  const double vs[4] = {height2_, height2_, 0.0, 0.0};
  std::array<Vec2, 4> out;
  for (int k = 0; k < 4; ++k) {
    const double xn = (us[k] - cx_) / focal_, yn = (vs[k] - cy_) / focal_;
    // Ray direction f + xn r + yn d in the rover frame.
    const double dx = cosPitch_ - yn * sinPitch_;
    const double dy = -xn;
    const double dz = -sinPitch_ - yn * cosPitch_;
    double t;
    if (dz < -1e-9) {
      t = (z - height_) / dz;
    } else {
      t = maxReach / std::max(std::hypot(dx, dy), 1e-9);
    }
    const double horizontal = t * std::hypot(dx, dy);
    if (horizontal > maxReach) t *= maxReach / horizontal;
    out[static_cast<std::size_t>(k)] = Vec2(mountX_ + t * dx, mountY_ + t * dy);
  }
  return out;
}

}  // namespace swarmplan
