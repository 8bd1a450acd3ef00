// Exact regions on CGAL's Polygon_set_2: the partition certificate (disjoint parts whose union
// is the region, checked in exact arithmetic) and what is left of a field once the swept area
// is taken away, for the re-partition (docs/PARTITION.md).
#include "PartitionCgal.hpp"

#include <algorithm>
#include <iterator>
#include <limits>

namespace swarmplan::partition_detail {

namespace {

ExactFT exactTwiceArea(const Ring& ring) {
  ExactFT twice = 0;
  const std::size_t m = ring.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % m];
    twice += ExactFT(a.x()) * ExactFT(b.y()) - ExactFT(a.y()) * ExactFT(b.x());
  }
  return twice;
}

ExactFT exactTwiceArea(const Polygon& polygon) {
  ExactFT twice = 0;
  const std::size_t m = polygon.size();
  for (std::size_t i = 0; i < m; ++i) {
    const auto& a = CGAL::exact(polygon[static_cast<int>(i)]);
    const auto& b = CGAL::exact(polygon[static_cast<int>((i + 1) % m)]);
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return twice;
}

// Exact area of a polygon set (no lazy DAG over the whole sum).
ExactFT exactTwiceArea(const PolygonSet& set) {
  std::vector<PolygonHoles> polys;
  set.polygons_with_holes(std::back_inserter(polys));
  ExactFT twice = 0;
  for (const PolygonHoles& p : polys) {
    twice += exactTwiceArea(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) twice += exactTwiceArea(*h);
  }
  return twice;
}

PolygonSet toPolygonSet(const RingSet& pieces) {
  // rings -> polygons with holes: counter-clockwise rings are outers; holes go to the smallest
  // outer that contains them (as in Field, rings never cross)
  std::vector<PolygonWithHoles> polys;
  std::vector<const Ring*> holes;
  for (const Ring& r : pieces) {
    if (signedArea(r) > 0.0)
      polys.push_back({r, {}});
    else
      holes.push_back(&r);
  }
  for (const Ring* h : holes) {
    std::size_t owner = polys.size();
    for (std::size_t o = 0; o < polys.size(); ++o)
      if (contains(polys[o].outer, 0.5 * ((*h)[0] + (*h)[1])) &&
          (owner == polys.size() || signedArea(polys[o].outer) < signedArea(polys[owner].outer)))
        owner = o;
    if (owner < polys.size()) polys[owner].holes.push_back(*h);
  }
  std::vector<PolygonHoles> exact;
  for (const auto& p : polys) exact.push_back(toPolygonHoles(p));
  PolygonSet set;
  set.join(exact.begin(), exact.end());
  return set;
}

}  // namespace

struct ExactRegion::Set {
  PolygonSet set;
};

ExactRegion::ExactRegion(const RingSet& rings)
    : set_(std::make_unique<Set>(Set{toPolygonSet(rings)})) {}
ExactRegion::~ExactRegion() = default;
ExactRegion::ExactRegion(ExactRegion&&) noexcept = default;
ExactRegion& ExactRegion::operator=(ExactRegion&&) noexcept = default;

void ExactRegion::subtract(const std::vector<PolygonWithHoles>& polygons) {
  if (polygons.empty()) return;
  std::vector<PolygonHoles> exact;
  exact.reserve(polygons.size());
  for (const PolygonWithHoles& p : polygons) exact.push_back(toPolygonHoles(p));
  PolygonSet sweptSet;
  sweptSet.join(exact.begin(), exact.end());
  set_->set.difference(sweptSet);
}

RingSet ExactRegion::rings(double negligibleTwiceArea) const {
  RingSet rings;
  std::vector<PolygonHoles> polys;
  set_->set.polygons_with_holes(std::back_inserter(polys));
  const ExactFT negligible = ExactFT(negligibleTwiceArea);
  for (const PolygonHoles& p : polys) {
    ExactFT twice = exactTwiceArea(p.outer_boundary());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) twice += exactTwiceArea(*h);
    if (twice <= negligible) continue;
    std::vector<Point> outer(p.outer_boundary().vertices_begin(),
                             p.outer_boundary().vertices_end());
    rings.push_back(toRing(outer));
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h)
      rings.push_back(toRing(std::vector<Point>(h->vertices_begin(), h->vertices_end())));
  }
  rings.erase(
      std::remove_if(rings.begin(), rings.end(), [](const Ring& r) { return r.size() < 3; }),
      rings.end());
  return rings;
}

double ExactRegion::area() const {
  return CGAL::to_double(exactTwiceArea(set_->set)) / 2.0;
}

PartitionCertificate certify(const std::vector<Part>& parts, const ExactRegion& exactRegion) {
  const PolygonSet& region = exactRegion.set_->set;
  PartitionCertificate cert;
  std::vector<PolygonHoles> all;
  ExactFT sum = 0;
  for (const Part& part : parts)
    for (const PolygonWithHoles& piece : part.pieces) {
      all.push_back(toPolygonHoles(piece));
      sum += exactTwiceArea(piece.outer);
      for (const Ring& h : piece.holes) sum += exactTwiceArea(h);
    }
  PolygonSet unionSet;
  unionSet.join(all.begin(), all.end());
  // For finitely many sets, area(union) == sum of areas iff every pairwise intersection has
  // zero area: an exact certificate of disjointness in one union instead of n^2 intersections.
  cert.disjoint = exactTwiceArea(unionSet) == sum;
  PolygonSet difference(unionSet);
  difference.symmetric_difference(region);
  const ExactFT regionArea = exactTwiceArea(region);
  cert.unionRelativeError = CGAL::is_positive(regionArea)
                                ? CGAL::to_double(ExactFT(exactTwiceArea(difference) / regionArea))
                                : (difference.is_empty() ? 0.0 : 1.0);
  if (!parts.empty()) {
    double amin = std::numeric_limits<double>::infinity(), amax = 0.0, asum = 0.0;
    double wmin = amin, wmax = 0.0, wsum = 0.0;
    for (const Part& p : parts) {
      amin = std::min(amin, p.area);
      amax = std::max(amax, p.area);
      asum += p.area;
      wmin = std::min(wmin, p.work);
      wmax = std::max(wmax, p.work);
      wsum += p.work;
    }
    const double count = static_cast<double>(parts.size());
    cert.areaImbalancePercent = asum > 0.0 ? 100.0 * (amax - amin) / (asum / count) : 0.0;
    cert.workImbalancePercent = wsum > 0.0 ? 100.0 * (wmax - wmin) / (wsum / count) : 0.0;
  }
  cert.allConnected =
      std::all_of(parts.begin(), parts.end(), [](const Part& p) { return p.connected; });
  cert.allConvex = std::all_of(parts.begin(), parts.end(), [](const Part& p) { return p.convex; });
  return cert;
}

}  // namespace swarmplan::partition_detail
