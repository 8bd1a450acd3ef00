#include "CoverageCertificate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Boustrophedon.hpp"
#include "CoverageRegion.hpp"

namespace swarmplan::coverage {

namespace {

double maxExcursion(const CoverageRegion& part, const std::vector<Vec2>& path, double swath) {
  double worst = 0.0;
  auto outside = [&](const Vec2& p) {
    return part.containsPoint(p) ? 0.0 : part.distanceToBoundary(p);
  };
  if (path.size() == 1) return outside(path.front());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2& a = path[i];
    const Vec2& b = path[i + 1];
    const std::vector<double> ts = part.boundaryContacts(a, b);
    const double len = (b - a).norm();
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
      const Vec2 mid = a + 0.5 * (ts[k] + ts[k + 1]) * (b - a);
      if (part.containsPoint(mid)) continue;
      const double pieceLength = (ts[k + 1] - ts[k]) * len;
      const int samples =
          std::max(16, static_cast<int>(std::min(1e5, pieceLength / (0.1 * swath))));
      for (int s = 0; s <= samples; ++s) {
        const double t = ts[k] + (ts[k + 1] - ts[k]) * s / samples;
        worst = std::max(worst, outside(a + t * (b - a)));
      }
      // The piece is outside: never report zero for it, however close it runs.
      worst = std::max(worst, std::max(outside(mid), part.tolerance()));
    }
  }
  return worst;
}

/// x-interval of the row y within distance r of segment ab, if any.
bool capsuleChord(const Vec2& a, const Vec2& b, double r, double y, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  auto disc = [&](const Vec2& c) {
    const double dy = y - c.y();
    if (std::abs(dy) > r) return;
    const double h = std::sqrt(r * r - dy * dy);
    lo = std::min(lo, c.x() - h);
    hi = std::max(hi, c.x() + h);
  };
  disc(a);
  disc(b);
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len > 0.0) {
    const Vec2 u = d / len;
    // Rectangle {0 <= (p-a).u <= len, |cross(u, p-a)| <= r} on the row: two slabs in x.
    double xlo = -std::numeric_limits<double>::infinity(), xhi = -xlo;
    bool empty = false;
    auto slab = [&](double coef, double offset, double lower, double upper) {
      // lower <= coef * x + offset <= upper
      if (std::abs(coef) < 1e-15) {
        if (offset < lower || offset > upper) empty = true;
        return;
      }
      double x1 = (lower - offset) / coef, x2 = (upper - offset) / coef;
      if (x1 > x2) std::swap(x1, x2);
      xlo = std::max(xlo, x1);
      xhi = std::min(xhi, x2);
    };
    const double dy = y - a.y();
    slab(u.x(), -a.x() * u.x() + dy * u.y(), 0.0, len);
    slab(-u.y(), u.x() * dy + a.x() * u.y(), -r, r);
    if (!empty && xlo <= xhi) {
      lo = std::min(lo, xlo);
      hi = std::max(hi, xhi);
    }
  }
  return lo <= hi;
}

/// Sorts `chords` and merges the overlapping ones.
std::vector<Interval> mergeIntervals(std::vector<Interval>& chords) {
  std::sort(chords.begin(), chords.end());
  std::vector<Interval> merged;
  for (const Interval& c : chords) {
    if (!merged.empty() && c.first <= merged.back().second)
      merged.back().second = std::max(merged.back().second, c.second);
    else
      merged.push_back(c);
  }
  return merged;
}

double coveredFraction(const CoverageRegion& part, const std::vector<Vec2>& path, double swath) {
  const double r = 0.5 * swath;
  const double y0 = part.box().min.y(), y1 = part.box().max.y();
  const double rowStep = swath / 5.0;
  const auto rows = static_cast<long>(std::ceil((y1 - y0) / rowStep));
  // Segments sorted by their lowest y so that each row sees only the ones reaching it.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) order.push_back(i);
  if (path.size() == 1) order.push_back(0);
  auto segB = [&](std::size_t i) { return path.size() == 1 ? path[0] : path[i + 1]; };
  auto lowY = [&](std::size_t i) { return std::min(path[i].y(), segB(i).y()) - r; };
  auto highY = [&](std::size_t i) { return std::max(path[i].y(), segB(i).y()) + r; };
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return lowY(a) < lowY(b); });
  std::vector<std::size_t> active;
  std::size_t nextSegment = 0;
  double total = 0.0, covered = 0.0;
  std::vector<Interval> chords;
  for (long row = 0; row < rows; ++row) {
    const double y = y0 + (static_cast<double>(row) + 0.5) * rowStep;
    const std::vector<Interval> inside = part.scanline(y);
    if (inside.empty()) continue;
    while (nextSegment < order.size() && lowY(order[nextSegment]) <= y)
      active.push_back(order[nextSegment++]);
    std::erase_if(active, [&](std::size_t i) { return highY(i) < y; });
    chords.clear();
    for (std::size_t i : active) {
      double lo, hi;
      if (capsuleChord(path[i], segB(i), r, y, lo, hi)) chords.emplace_back(lo, hi);
    }
    // Merge the chords, then intersect with the inside intervals (both sorted).
    const std::vector<Interval> merged = mergeIntervals(chords);
    std::size_t m = 0;
    for (const Interval& in : inside) {
      total += in.second - in.first;
      while (m < merged.size() && merged[m].second < in.first) ++m;
      for (std::size_t k = m; k < merged.size() && merged[k].first < in.second; ++k)
        covered += std::max(
            0.0, std::min(in.second, merged[k].second) - std::max(in.first, merged[k].first));
    }
  }
  return total > 0.0 ? std::min(1.0, covered / total) : 0.0;
}

double reachableFraction(const CoverageRegion& part, const CoverageRegion& reach, double swath) {
  const double r = 0.5 * swath;
  const double y0 = part.box().min.y(), y1 = part.box().max.y();
  const double rowStep = swath / 5.0;
  const auto rows = static_cast<long>(std::ceil((y1 - y0) / rowStep));
  constexpr int kOffsets = 17;
  double total = 0.0, reachable = 0.0;
  std::vector<Interval> chords;
  for (long row = 0; row < rows; ++row) {
    const double y = y0 + (static_cast<double>(row) + 0.5) * rowStep;
    const std::vector<Interval> inside = part.scanline(y);
    if (inside.empty()) continue;
    chords.clear();
    for (int k = 0; k < kOffsets; ++k) {
      const double dy = -r + 2.0 * r * k / (kOffsets - 1);
      const double h = std::sqrt(std::max(0.0, r * r - dy * dy));
      for (const Interval& in : reach.scanline(y + dy))
        chords.emplace_back(in.first - h, in.second + h);
    }
    const std::vector<Interval> merged = mergeIntervals(chords);
    for (const Interval& in : inside) {
      total += in.second - in.first;
      for (const Interval& m : merged)
        reachable += std::max(0.0, std::min(in.second, m.second) - std::max(in.first, m.first));
    }
  }
  return total > 0.0 ? std::min(1.0, reachable / total) : 0.0;
}

}  // namespace

CoverageCertificate certifyCoverage(const std::vector<PolygonWithHoles>& part,
                                    const std::vector<PolygonWithHoles>& reach,
                                    const std::vector<Vec2>& path, double swathWidth,
                                    double sweepHeading, double tolerance) {
  CoverageCertificate certificate;
  const CoverageRegion fieldPart(part, tolerance);
  if (fieldPart.empty()) return certificate;
  certificate.maxExcursion = path.empty() ? 0.0 : maxExcursion(fieldPart, path, swathWidth);
  if (path.empty()) return certificate;
  // Coverage in the sweep frame: swaths then run along the rows, so few segments reach a row.
  const CoverageRegion sweptPart(toSweepFrame(part, sweepHeading), tolerance);
  std::vector<Vec2> sweptPath;
  sweptPath.reserve(path.size());
  for (const Vec2& p : path) sweptPath.push_back(toSweepFrame(p, sweepHeading));
  certificate.coveredFraction = coveredFraction(sweptPart, sweptPath, swathWidth);
  const CoverageRegion sweptReach(toSweepFrame(reach, sweepHeading), tolerance);
  certificate.reachableFraction =
      sweptReach.empty() ? 0.0 : reachableFraction(sweptPart, sweptReach, swathWidth);
  // Sampling puts both estimates within a row's error of each other; covered never exceeds
  // what can be reached.
  certificate.reachableFraction =
      std::max(certificate.reachableFraction, certificate.coveredFraction);
  return certificate;
}

}  // namespace swarmplan::coverage
