#include "CoverageRegion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmplan::coverage {

CoverageRegion::CoverageRegion(std::vector<PolygonWithHoles> pieces, double tolerance)
    : pieces_(std::move(pieces)), tolerance_(tolerance) {
  bool first = true;
  auto addRing = [&](const Ring& ring) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) edges_.push_back({ring[j], ring[i]});
    if (n == 0) return;
    const Box2 b = bounds(ring);
    if (first) {
      box_ = b;
      first = false;
    } else {
      box_.min = box_.min.cwiseMin(b.min);
      box_.max = box_.max.cwiseMax(b.max);
    }
  };
  for (const PolygonWithHoles& piece : pieces_) {
    addRing(piece.outer);
    for (const Ring& hole : piece.holes) addRing(hole);
  }
  if (edges_.empty()) return;
  // About two edges per band on average: the scanline and containment queries then cost O(1)
  // edges per band crossed instead of O(all edges).
  const std::size_t bandCount = std::clamp<std::size_t>(edges_.size() / 2, 1, 8192);
  const double height = std::max(box_.max.y() - box_.min.y(), tolerance_);
  bandHeight_ = height / static_cast<double>(bandCount);
  bands_.resize(bandCount);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const double lo = std::min(edges_[e].a.y(), edges_[e].b.y()) - tolerance_;
    const double hi = std::max(edges_[e].a.y(), edges_[e].b.y()) + tolerance_;
    const auto first_band = static_cast<std::size_t>(
        std::clamp((lo - box_.min.y()) / bandHeight_, 0.0, static_cast<double>(bandCount - 1)));
    const auto last_band = static_cast<std::size_t>(
        std::clamp((hi - box_.min.y()) / bandHeight_, 0.0, static_cast<double>(bandCount - 1)));
    firstBand_.push_back(first_band);
    for (std::size_t k = first_band; k <= last_band; ++k) bands_[k].push_back(static_cast<int>(e));
  }
}

template <class Visit>
void CoverageRegion::forEdgesInBands(double ylo, double yhi, Visit&& visit) const {
  if (bands_.empty()) return;
  const double last = static_cast<double>(bands_.size() - 1);
  const auto k0 =
      static_cast<std::size_t>(std::clamp((ylo - box_.min.y()) / bandHeight_, 0.0, last));
  const auto k1 =
      static_cast<std::size_t>(std::clamp((yhi - box_.min.y()) / bandHeight_, 0.0, last));
  // An edge spanning several bands is visited only in the first band of the range it sits in.
  for (std::size_t k = k0; k <= k1; ++k)
    for (int e : bands_[k])
      if (k == k0 || firstBand_[static_cast<std::size_t>(e)] == k)
        visit(edges_[static_cast<std::size_t>(e)]);
}

bool CoverageRegion::insideEvenOdd(const Vec2& p) const {
  if (edges_.empty() || !box_.contains(p)) return false;
  bool inside = false;
  forEdgesInBands(p.y(), p.y(), [&](const Segment& s) {
    if ((s.a.y() > p.y()) != (s.b.y() > p.y())) {
      const double x = s.a.x() + (p.y() - s.a.y()) * (s.b.x() - s.a.x()) / (s.b.y() - s.a.y());
      if (p.x() < x) inside = !inside;
    }
  });
  return inside;
}

double CoverageRegion::distanceToBoundary(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : edges_) best = std::min(best, distanceToSegment(p, s.a, s.b));
  return best;
}

bool CoverageRegion::containsPoint(const Vec2& p) const {
  if (insideEvenOdd(p)) return true;
  // Near the boundary only edges in the point's band can be within tolerance.
  bool near = false;
  forEdgesInBands(p.y() - tolerance_, p.y() + tolerance_, [&](const Segment& s) {
    if (!near && distanceToSegment(p, s.a, s.b) <= tolerance_) near = true;
  });
  return near;
}

std::vector<double> CoverageRegion::boundaryContacts(const Vec2& a, const Vec2& b) const {
  std::vector<double> ts{0.0, 1.0};
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return ts;
  const double len = std::sqrt(len2);
  const double tol = tolerance_;
  const double xlo = std::min(a.x(), b.x()) - tol, xhi = std::max(a.x(), b.x()) + tol;
  auto project = [&](const Vec2& p) {
    const double t = (p - a).dot(d) / len2;
    if (t > 0.0 && t < 1.0) ts.push_back(t);
  };
  forEdgesInBands(
      std::min(a.y(), b.y()) - tol, std::max(a.y(), b.y()) + tol, [&](const Segment& s) {
        if (std::max(s.a.x(), s.b.x()) < xlo || std::min(s.a.x(), s.b.x()) > xhi) return;
        const double oa = cross(d, s.a - a) / len;  // signed distances from the line through ab
        const double ob = cross(d, s.b - a) / len;
        if ((oa > tol && ob > tol) || (oa < -tol && ob < -tol)) return;
        if (std::abs(oa) <= tol) project(s.a);
        if (std::abs(ob) <= tol) project(s.b);
        if ((oa > tol && ob < -tol) || (oa < -tol && ob > tol)) {
          const double u = oa / (oa - ob);
          project(s.a + u * (s.b - s.a));
        }
      });
  std::sort(ts.begin(), ts.end());
  return ts;
}

bool CoverageRegion::mayContainSegment(const Vec2& a, const Vec2& b) const {
  // If containsSegment(a, b) holds, the midpoint lies in a sub-segment between boundary
  // contacts whose midpoint is inside (and then so is all of it, away from the boundary), or
  // within a tolerance or so of a contact, itself within a tolerance of the boundary.
  const Vec2 m = 0.5 * (a + b);
  if (insideEvenOdd(m)) return true;
  const double margin = 4.0 * tolerance_;
  bool near = false;
  forEdgesInBands(m.y() - margin, m.y() + margin, [&](const Segment& s) {
    if (!near && distanceToSegment(m, s.a, s.b) <= margin) near = true;
  });
  return near;
}

bool CoverageRegion::containsSegment(const Vec2& a, const Vec2& b) const {
  if (!containsPoint(a) || !containsPoint(b)) return false;
  const std::vector<double> ts = boundaryContacts(a, b);
  const double len = (b - a).norm();
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    if ((ts[i + 1] - ts[i]) * len <= tolerance_) continue;
    if (!containsPoint(a + 0.5 * (ts[i] + ts[i + 1]) * (b - a))) return false;
  }
  return true;
}

std::vector<Interval> CoverageRegion::scanline(double y) const {
  std::vector<double> xs;
  forEdgesInBands(y, y, [&](const Segment& s) {
    if ((s.a.y() > y) != (s.b.y() > y))
      xs.push_back(s.a.x() + (y - s.a.y()) * (s.b.x() - s.a.x()) / (s.b.y() - s.a.y()));
  });
  std::sort(xs.begin(), xs.end());
  std::vector<Interval> out;
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2) out.emplace_back(xs[i], xs[i + 1]);
  return out;
}

}  // namespace swarmplan::coverage
