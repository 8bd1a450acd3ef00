#include "RaySonarModel.hpp"

#include <algorithm>
#include <cmath>

#include "../SensorModels.hpp"
#include "SonarRays.hpp"

namespace swarmplan::detail {

RaySonarModel::RaySonarModel(const SonarParams& params, double roverRadius)
    : params_(params), roverRadius_(roverRadius) {
  const double aims[3] = {params.sideAngle, 0.0, -params.sideAngle};
  for (int k = 0; k < 3; ++k)
    for (int ray = 0; ray < params.rays; ++ray) {
      const double offset =
          params.rays == 1
              ? 0.0
              : params.raySpread * (2.0 * ray / static_cast<double>(params.rays - 1) - 1.0);
      rays_[static_cast<std::size_t>(k)].push_back(
          Vec2(std::cos(aims[k] + offset), std::sin(aims[k] + offset)));
    }
}

void RaySonarModel::read(int self, const Vec2& position, const Vec2& fwd, StaticEdgeGrid& edges,
                         const PointBins& rovers, Rng& rng, SimTime stamp,
                         SonarReadings& out) const {
  const SonarParams& sp = params_;
  const Vec2 left(-fwd.y(), fwd.x());
  const double r = roverRadius_;
  const double sides[3] = {sp.sideOffset, 0.0, -sp.sideOffset};
  const Vec2 base = position + sp.mountOffset * fwd;
  // Every wall or rock within range of the sonars lies in this box.
  const double reach = sp.maxRange + sp.sideOffset;
  const Vec2 lo = base - Vec2(reach, reach), hi = base + Vec2(reach, reach);
  // Every ray of the three sonars (fixed offsets from the heading, rotated), then the edges and
  // the rovers in range.
  constexpr int kMaxRays = 64;
  Vec2 origins[3];
  Vec2 dirs[3][kMaxRays];
  double best[3] = {kNoHit, kNoHit, kNoHit};
  const int rays = std::min(sp.rays, kMaxRays);
  for (int k = 0; k < 3; ++k) {
    origins[k] = base + sides[k] * left;
    for (int ray = 0; ray < rays; ++ray) {
      const Vec2& o = rays_[static_cast<std::size_t>(k)][static_cast<std::size_t>(ray)];
      dirs[k][ray] = Vec2(fwd.x() * o.x() - fwd.y() * o.y(), fwd.x() * o.y() + fwd.y() * o.x());
    }
  }
  if (!edges.noneWithin(base))
    edges.forEach(lo, hi, [&](const Edge& e) {
      for (int k = 0; k < 3; ++k)
        for (int ray = 0; ray < rays; ++ray)
          best[k] = std::min(best[k], raySegmentDistance(origins[k], dirs[k][ray], e.a, e.b));
    });
  // Every ray lies in the wedge between the outermost two (under 180 degrees): a rover farther
  // than a body (and the sonars' side offset) outside it meets no ray.
  const Vec2 wedgeLeft = dirs[0][rays - 1], wedgeRight = dirs[2][0];
  const bool wedge =
      sp.sideAngle >= 0.0 && sp.sideAngle + (rays > 1 ? sp.raySpread : 0.0) < 0.5 * kPi;
  const double wedgePad = r + sp.sideOffset + 1e-6;
  auto seeRovers = [&](const Vec2& boxLo, const Vec2& boxHi) {
    // A rover whose nearest point is beyond every sonar's nearest hit (or the range) cannot
    // change a reading.
    const double bound =
        std::min(std::max({best[0], best[1], best[2]}), sp.maxRange) + r + sp.sideOffset;
    const double bound2 = bound * bound;
    rovers.forEachWithPosition(boxLo, boxHi, [&](int j, const Vec2& other) {
      if (j == self) return;
      const Vec2 q = other - base;
      if (q.squaredNorm() > bound2) return;
      if (wedge && (cross(wedgeRight, q) < -wedgePad || cross(q, wedgeLeft) < -wedgePad)) return;
      for (int k = 0; k < 3; ++k)
        for (int ray = 0; ray < rays; ++ray)
          best[k] = std::min(best[k], rayDiscDistance(origins[k], dirs[k][ray], other, r));
    });
  };
  // The near neighbours first, so that their hits bound the scan of the rest (a rover seen
  // twice changes nothing: readings are minima).
  const double nearBox = 1.0 + r + sp.sideOffset;
  seeRovers(base - Vec2(nearBox, nearBox), base + Vec2(nearBox, nearBox));
  const double far =
      std::min(std::max({best[0], best[1], best[2]}), sp.maxRange) + r + sp.sideOffset;
  if (far > nearBox) seeRovers(base - Vec2(far, far), base + Vec2(far, far));
  for (int k = 0; k < 3; ++k) {
    if (best[k] > sp.maxRange) {
      out.range[k] = sp.maxRange;
      continue;
    }
    const double noisy = best[k] + (sp.noiseSigma > 0.0 ? rng.normal(0.0, sp.noiseSigma) : 0.0);
    out.range[k] = std::clamp(noisy, sp.minRange, sp.maxRange);
  }
  out.stamp = stamp;
}

}  // namespace swarmplan::detail
