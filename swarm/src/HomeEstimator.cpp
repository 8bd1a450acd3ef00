#include "swarmplan/swarm/HomeEstimator.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "swarmplan/maps/SinCos.hpp"

namespace swarmplan {

namespace {
constexpr std::size_t kMaxTags = 64;  // more zone tags than one frame can hold

struct EdgeFit {
  int count = 0;
  double across = 0.0;        ///< the shared coordinate (mean)
  double lo = 0.0, hi = 0.0;  ///< extent of the other coordinate
};

// The largest group of points sharing coordinate `axis` within `tol`.
EdgeFit fitEdge(const std::array<Vec2, kMaxTags>& pts, std::size_t n, int axis, double tol) {
  EdgeFit best;
  const int other = 1 - axis;
  for (std::size_t i = 0; i < n; ++i) {
    EdgeFit f;
    double sum = 0.0;
    f.lo = 1e300;
    f.hi = -1e300;
    for (std::size_t j = 0; j < n; ++j) {
      if (std::abs(pts[j][axis] - pts[i][axis]) > tol) continue;
      ++f.count;
      sum += pts[j][axis];
      f.lo = std::min(f.lo, pts[j][other]);
      f.hi = std::max(f.hi, pts[j][other]);
    }
    f.across = sum / f.count;
    if (f.count > best.count) best = f;
  }
  return best;
}
}  // namespace

HomeEstimator::HomeEstimator(const HomeEstimatorOptions& options, const Vec2& initial)
    : options_(options), estimate_(initial) {}

bool HomeEstimator::update(const Pose2& viewer, std::span<const TagDetection> tags) {
  std::array<Vec2, kMaxTags> pts;
  std::size_t n = 0;
  const auto [s, c] = sinCos(viewer.yaw);
  for (const TagDetection& t : tags) {
    if (t.kind != TagKind::Zone || n == kMaxTags) continue;
    pts[n++] = viewer.position + Vec2(c * t.relative.x() - s * t.relative.y(),
                                      s * t.relative.x() + c * t.relative.y());
  }
  if (n == 0) return false;

  const double half = 0.5 * options_.zoneSide;
  // Far from the estimate the viewer is surely outside the zone: the centre lies beyond the
  // edge it sees. Near it, the viewer may be over the zone, so the prior picks the side.
  const bool far = !contains(viewer.position, half);
  std::array<EdgeFit, 2> fits{fitEdge(pts, n, 0, options_.tagTolerance),
                              fitEdge(pts, n, 1, options_.tagTolerance)};
  std::array<bool, 2> use{fits[0].count >= 2, fits[1].count >= 2};
  Vec2 measured = estimate_;
  if (!use[0] && !use[1]) {
    // Lone (or scattered) tags say only that they lie on the zone's boundary: move the
    // estimate the least that puts each of them there.
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 d = pts[i] - measured;
      if (std::max(std::abs(d.x()), std::abs(d.y())) < half) {
        const int axis = std::abs(d.x()) >= std::abs(d.y()) ? 0 : 1;  // push out the nearer way
        measured[axis] = pts[i][axis] - std::copysign(half, d[axis]);
      } else {
        for (int axis = 0; axis < 2; ++axis)
          if (std::abs(d[axis]) > half)
            measured[axis] = pts[i][axis] - std::copysign(half, d[axis]);
      }
    }
  }
  for (int axis = 0; axis < 2; ++axis) {
    if (!use[axis]) continue;
    const EdgeFit& f = fits[axis];
    // Across the edge: half a side to one side of the line. The prior picks the side, unless
    // the viewer is surely outside the zone and that side would put it inside: seen head-on
    // from outside, the centre lies beyond the edge. The viewer's own side of the line alone
    // says nothing when it looks along the edge from beyond the zone's extent (it then stands
    // almost on the edge's line, e.g. near a corner).
    double side = estimate_[axis] >= f.across ? 1.0 : -1.0;
    if (far) {
      const int other = 1 - axis;
      const double centre = f.across + side * half;
      const bool viewerInside = std::abs(viewer.position[axis] - centre) < half &&
                                std::abs(viewer.position[other] - measured[other]) < half;
      if (viewerInside) side = -side;
    }
    measured[axis] = f.across + side * half;
    // Along the edge: the edge must cover every tag seen on it. An axis fixed by its own edge
    // (a corner) is left alone.
    const int other = 1 - axis;
    if (!use[other]) {
      measured[other] = f.hi - f.lo <= 2.0 * half
                            ? std::clamp(measured[other], f.hi - half, f.lo + half)
                            : 0.5 * (f.lo + f.hi);
    }
  }
  estimate_ += options_.gain * (measured - estimate_);
  ++updates_;
  return true;
}

}  // namespace swarmplan
