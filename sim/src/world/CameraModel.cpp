#include "CameraModel.hpp"

#include <cmath>

#include "../SensorModels.hpp"
#include "RoverFrame.hpp"
#include "Tolerances.hpp"

namespace swarmplan::detail {

CameraModel::CameraModel(const CameraParams& params, const CollectionZone& zone, int rovers)
    : params_(params), zoneCentre_(zone.centre) {
  tanHalfFov_ = std::tan(0.5 * params_.horizontalFov);
  zoneReach_ = params_.farRange * std::sqrt(1.0 + tanHalfFov_ * tanHalfFov_) + 0.75 * zone.side;
  // Frames in flight at most: latency * rate, plus the one being captured and a spare.
  const std::size_t ring = static_cast<std::size_t>(std::ceil(params_.latency * params_.rate)) + 2;
  pending_.resize(static_cast<std::size_t>(rovers));
  for (Pending& p : pending_) p.frames.resize(ring);
  // Zone tags every zoneTagSpacing along the zone's four edges, starting at each corner.
  const Ring zoneRing = zone.ring();
  for (std::size_t k = 0; k < zoneRing.size(); ++k) {
    const Vec2& a = zoneRing[k];
    const Vec2& b = zoneRing[(k + 1) % zoneRing.size()];
    const double len = (b - a).norm();
    for (double s = 0.0; s < len - 1e-9; s += params_.zoneTagSpacing)
      zoneTags_.push_back(a + (s / len) * (b - a));
  }
}

CameraCapture CameraModel::capture(int rover, double t, const Vec2& position, const Vec2& fwd,
                                   const CubeStore& cubes) {
  Pending& r = pending_[static_cast<std::size_t>(rover)];
  if (r.count == r.frames.size()) {  // cannot happen with the ring's size; stay safe
    if (++r.head == r.frames.size()) r.head = 0;
    --r.count;
  }
  // The ring's slot after the last pending frame (head + count, wrapped once: count < size).
  std::size_t slot = r.head + r.count;
  if (slot >= r.frames.size()) slot -= r.frames.size();
  CameraFrame& f = r.frames[slot];
  ++r.count;
  f.captured = SimTime{t};
  f.tags.clear();

  const CameraParams& cp = params_;
  const double tanHalf = tanHalfFov_;
  const Vec2 left(-fwd.y(), fwd.x());
  // Footprint corners: a trapezoid from nearRange to farRange ahead.
  const Vec2 corners[4] = {position + cp.nearRange * fwd + cp.nearRange * tanHalf * left,
                           position + cp.nearRange * fwd - cp.nearRange * tanHalf * left,
                           position + cp.farRange * fwd + cp.farRange * tanHalf * left,
                           position + cp.farRange * fwd - cp.farRange * tanHalf * left};
  Vec2 lo = corners[0], hi = corners[0];
  for (const Vec2& c : corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const RoverFrame frame(position, fwd);
  cubes.forEachOnGround(lo, hi, [&](int c) {
    const Vec2 rel = frame.toLocal(cubes.position(c));
    if (inFootprint(rel, cp.nearRange, cp.farRange, tanHalf))
      f.tags.push_back(TagDetection{TagKind::Cube, rel});
  });
  // Zone tags: skip the loop unless the footprint can reach the zone.
  if ((position - zoneCentre_).squaredNorm() <= zoneReach_ * zoneReach_) {
    for (const Vec2& tag : zoneTags_) {
      const Vec2 rel = frame.toLocal(tag);
      if (inFootprint(rel, cp.nearRange, cp.farRange, tanHalf))
        f.tags.push_back(TagDetection{TagKind::Zone, rel});
    }
  }
  return CameraCapture{rover, {corners[0], corners[1], corners[3], corners[2]}};
}

void CameraModel::deliver(int rover, double t, CameraFrame& out) {
  Pending& r = pending_[static_cast<std::size_t>(rover)];
  while (r.count > 0) {
    CameraFrame& f = r.frames[r.head];
    if (f.captured.seconds + params_.latency > t + kTimeEps) break;
    out.captured = f.captured;
    // A swap, not a copy: the slot is free now and the next capture into it clears it.
    out.tags.swap(f.tags);
    if (++r.head == r.frames.size()) r.head = 0;
    --r.count;
  }
}

}  // namespace swarmplan::detail
