#include "CameraModel.hpp"

#include <algorithm>
#include <cmath>

#include "../SensorModels.hpp"
#include "RoverFrame.hpp"
#include "Tolerances.hpp"

namespace swarmplan::detail {

namespace {
/// m: a tag this far outside the footprint's box may still pass the rover-frame test by
/// rounding, so it is tested; anything farther is not in view.
constexpr double kBoxPad = 1e-6;
}  // namespace

CameraModel::CameraModel(const CameraParams& params, const CollectionZone& zone, int rovers,
                         double cubeSize)
    : params_(params), zoneCentre_(zone.centre), cubeSize_(cubeSize) {
  tanHalfFov_ = std::tan(0.5 * params_.horizontalFov);
  zoneReach_ = params_.farRange * std::sqrt(1.0 + tanHalfFov_ * tanHalfFov_) + 0.75 * zone.side;
  // Frames in flight at most: latency * rate, plus the one being captured and a spare.
  const std::size_t ring = static_cast<std::size_t>(std::ceil(params_.latency * params_.rate)) + 2;
  pending_.resize(static_cast<std::size_t>(rovers));
  for (Pending& p : pending_) p.frames.resize(ring);
  if (params_.pinhole) {
    pinhole_.emplace(params_);
    pinholeFootprint_ = pinhole_->footprint(0.5 * cubeSize_);
    // Candidates: the footprints on the ground (nest tags) and at the cube tags' centres,
    // padded by a tag.
    const std::array<Vec2, 4> ground = pinhole_->footprint(0.0);
    pinholeLo_ = pinholeHi_ = ground[0];
    const std::array<const std::array<Vec2, 4>*, 2> rings = {&ground, &pinholeFootprint_};
    for (const auto* ring : rings)
      for (const Vec2& c : *ring) {
        pinholeLo_ = pinholeLo_.cwiseMin(c);
        pinholeHi_ = pinholeHi_.cwiseMax(c);
      }
    const double pad = std::max(params_.cubeTagSize, params_.zoneTagSize);
    pinholeLo_ -= Vec2(pad, pad);
    pinholeHi_ += Vec2(pad, pad);
    zoneReach_ = std::max(pinholeHi_.norm(), pinholeLo_.norm()) + 0.75 * zone.side;
  }
  // Zone tags every zoneTagSpacing along the zone's four edges, starting at each corner; or
  // (zoneTagRows > 0) the cells of a zoneTagSpacing grid within zoneTagRows cells of the edge
  // (the competition's nest mat).
  if (params_.zoneTagRows > 0) {
    const double pitch = params_.zoneTagSpacing;
    const int cells = std::max(1, static_cast<int>(std::floor(zone.side / pitch + 1e-9)));
    const int rows = params_.zoneTagRows;
    const double first = -0.5 * (cells - 1) * pitch;
    for (int a = 0; a < cells; ++a)
      for (int b = 0; b < cells; ++b) {
        const int edgeDistance = std::min({a, b, cells - 1 - a, cells - 1 - b});
        if (edgeDistance < rows)
          zoneTags_.push_back(zone.centre + Vec2(first + a * pitch, first + b * pitch));
      }
  }
  const Ring zoneRing = zone.ring();
  for (std::size_t k = 0; k < zoneRing.size() && params_.zoneTagRows == 0; ++k) {
    const Vec2& a = zoneRing[k];
    const Vec2& b = zoneRing[(k + 1) % zoneRing.size()];
    const double len = (b - a).norm();
    for (double s = 0.0; s < len - 1e-9; s += params_.zoneTagSpacing)
      zoneTags_.push_back(a + (s / len) * (b - a));
  }
}

CameraCapture CameraModel::capture(int rover, double t, const Vec2& position, const Vec2& fwd,
                                   const CubeStore& cubes, Rng* detection) {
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
  if (pinhole_) {
    capturePinhole(f, position, fwd, cubes, detection);
    const Vec2 left(-fwd.y(), fwd.x());
    CameraCapture capture{rover, {}};
    for (std::size_t k = 0; k < 4; ++k)
      capture.footprint[k] =
          position + pinholeFootprint_[k].x() * fwd + pinholeFootprint_[k].y() * left;
    return capture;
  }
  const bool thin = detection != nullptr && params_.detectionProbability < 1.0;
  auto detected = [&] { return !thin || detection->bernoulli(params_.detectionProbability); };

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
  // In view: on the ground footprint, in the rover frame (frame.toLocal(p) = (x, y), x ahead)
  // nearRange <= x <= farRange and |y| <= x tan(fov / 2); y is worked out only for points
  // within range ahead (most candidates are not).
  const double nearRange = cp.nearRange, farRange = cp.farRange;
  auto inView = [&](const Vec2& p, Vec2& rel) {
    const Vec2 d = p - frame.origin;
    const double x = frame.c * d.x() + frame.s * d.y();
    if (!(x >= nearRange && x <= farRange)) return false;
    const double y = -frame.s * d.x() + frame.c * d.y();
    if (!(std::abs(y) <= x * tanHalf)) return false;
    rel = Vec2(x, y);
    return true;
  };
  Vec2 rel;
  cubes.forEachOnGround(lo, hi, [&](int, const Vec2& at) {
    if (inView(at, rel) && detected()) f.tags.push_back(TagDetection{TagKind::Cube, rel});
  });
  // Zone tags: skip the loop unless the footprint can reach the zone, and a tag outside the
  // footprint's box (padded against rounding: the test in the rover frame decides) at once.
  if ((position - zoneCentre_).squaredNorm() <= zoneReach_ * zoneReach_) {
    const Vec2 pad(kBoxPad, kBoxPad);
    const Vec2 boxLo = lo - pad, boxHi = hi + pad;
    for (const Vec2& tag : zoneTags_) {
      if (tag.x() < boxLo.x() || tag.x() > boxHi.x() || tag.y() < boxLo.y() || tag.y() > boxHi.y())
        continue;
      if (inView(tag, rel) && detected()) f.tags.push_back(TagDetection{TagKind::Zone, rel});
    }
  }
  return CameraCapture{rover, {corners[0], corners[1], corners[3], corners[2]}};
}

void CameraModel::capturePinhole(CameraFrame& f, const Vec2& position, const Vec2& fwd,
                                 const CubeStore& cubes, Rng* detection) const {
  const CameraParams& cp = params_;
  const bool thin = detection != nullptr && cp.detectionProbability < 1.0;
  auto detected = [&] { return !thin || detection->bernoulli(cp.detectionProbability); };
  const Vec2 left(-fwd.y(), fwd.x());
  auto toField = [&](const Vec2& rel) { return position + rel.x() * fwd + rel.y() * left; };
  // The field box of the rover-frame candidate box.
  const Vec2 corners[4] = {toField(pinholeLo_), toField(Vec2(pinholeLo_.x(), pinholeHi_.y())),
                           toField(pinholeHi_), toField(Vec2(pinholeHi_.x(), pinholeLo_.y()))};
  Vec2 lo = corners[0], hi = corners[0];
  for (const Vec2& c : corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const RoverFrame frame(position, fwd);
  auto candidate = [&](const Vec2& rel) {
    return rel.x() >= pinholeLo_.x() && rel.x() <= pinholeHi_.x() && rel.y() >= pinholeLo_.y() &&
           rel.y() <= pinholeHi_.y();
  };
  cubes.forEachOnGround(lo, hi, [&](int, const Vec2& at) {
    const Vec2 rel = frame.toLocal(at);
    if (!candidate(rel)) return;
    if (pinhole_->seesUprightTag(rel, 0.5 * cubeSize_, cp.cubeTagSize) && detected())
      f.tags.push_back(TagDetection{TagKind::Cube, rel});
  });
  if ((position - zoneCentre_).squaredNorm() <= zoneReach_ * zoneReach_) {
    for (const Vec2& tag : zoneTags_) {
      if (tag.x() < lo.x() || tag.x() > hi.x() || tag.y() < lo.y() || tag.y() > hi.y()) continue;
      const Vec2 rel = frame.toLocal(tag);
      if (!candidate(rel)) continue;
      if (pinhole_->seesFlatTag(rel, 0.0, cp.zoneTagSize) && detected())
        f.tags.push_back(TagDetection{TagKind::Zone, rel});
    }
  }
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

void CameraModel::dropPending(int rover) {
  Pending& r = pending_[static_cast<std::size_t>(rover)];
  r.head = 0;
  r.count = 0;
}

}  // namespace swarmplan::detail
