#include "swarmplan/maps/Field.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/WorkLimits.hpp"

namespace swarmplan {

void removeRepeatedVertices(Ring& ring, double tolerance) {
  Ring out;
  out.reserve(ring.size());
  for (const Vec2& p : ring)
    // Written so that a NaN vertex is kept (every comparison with NaN is false) for the check.
    if (out.empty() || !((p - out.back()).norm() <= tolerance)) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= tolerance) out.pop_back();
  ring = std::move(out);
}

namespace {

std::string where(const std::string& source) {
  return source.empty() ? "field" : source;
}

void checkRing(Ring& ring, const std::string& what, const std::string& source) {
  // Checked before the repair, which must never be what hides a NaN vertex.
  for (const Vec2& p : ring)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw InputError(where(source) + ": " + what + " has a non-finite coordinate");
  removeRepeatedVertices(ring);
  if (ring.size() < 3)
    throw InputError(where(source) + ": " + what + " has fewer than 3 distinct vertices");
  if (!isSimple(ring)) throw InputError(where(source) + ": " + what + " is self-intersecting");
  if (std::abs(signedArea(ring)) <= 1e-12)
    throw InputError(where(source) + ": " + what + " has zero area");
}

bool ringInside(const Ring& inner, const Ring& outer) {
  if (ringsIntersect(inner, outer)) return false;
  return contains(outer, inner.front());
}

Vec2 ringCentroid(const Ring& ring) {
  double a = 0.0;
  Vec2 c(0.0, 0.0);
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const double w = cross(ring[j], ring[i]);
    a += w;
    c += w * (ring[j] + ring[i]);
  }
  return std::abs(a) > 0.0 ? Vec2(c / (3.0 * a)) : ring.front();
}

/// A point of the free area for a field without a zone (see Field::home).
Vec2 interiorPoint(const PolygonWithHoles& region, const Box2& box) {
  // The area-weighted centroid of the free area (outer minus holes).
  double total = 0.0;
  Vec2 sum(0.0, 0.0);
  auto add = [&](const Ring& r) {
    const double a = signedArea(r);  // holes are clockwise: they subtract
    total += a;
    sum += a * ringCentroid(r);
  };
  add(region.outer);
  for (const Ring& h : region.holes) add(h);
  if (total > 0.0) {
    const Vec2 c = sum / total;
    if (swarmplan::contains(region, c) && distanceToBoundary(region, c) > 1e-9) return c;
  }
  // Else the middle of the longest free chord over a few rows (C- and L-shaped fields).
  Vec2 best = region.outer.front();
  double bestLength = -1.0;
  constexpr int kRows = 15;
  for (int k = 0; k < kRows; ++k) {
    const double y = box.min.y() + (k + 0.5) / kRows * (box.max.y() - box.min.y());
    std::vector<double> xs;
    auto crossings = [&](const Ring& r) {
      for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
        if ((r[i].y() > y) != (r[j].y() > y))
          xs.push_back(r[j].x() + (y - r[j].y()) / (r[i].y() - r[j].y()) * (r[i].x() - r[j].x()));
    };
    crossings(region.outer);
    for (const Ring& h : region.holes) crossings(h);
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
      if (xs[i + 1] - xs[i] > bestLength) {
        bestLength = xs[i + 1] - xs[i];
        best = Vec2(0.5 * (xs[i] + xs[i + 1]), y);
      }
  }
  return best;
}

}  // namespace

Field Field::create(std::string name, PolygonWithHoles region, CollectionZone zone,
                    const std::string& source) {
  return createWithOptionalZone(std::move(name), std::move(region), zone, source);
}

const CollectionZone& Field::zone() const {
  if (!zone_)
    throw InputError("field '" + name_ +
                     "' has no collection zone (a Swarmathon round needs one inside the field: "
                     "properties.zone in GeoJSON, zone: in YAML)");
  return *zone_;
}

Field Field::createWithOptionalZone(std::string name, PolygonWithHoles region,
                                    std::optional<CollectionZone> optionalZone,
                                    const std::string& source) {
  // Before any check: the simplicity and containment checks are quadratic in the vertices.
  std::size_t vertices = region.outer.size();
  for (const Ring& hole : region.holes) vertices += hole.size();
  if (vertices > static_cast<std::size_t>(limits::kMaxFieldVertices))
    throw InputError(where(source) + ": " + std::to_string(vertices) + " vertices in " +
                     std::to_string(1 + region.holes.size()) + " rings; a field has at most " +
                     std::to_string(limits::kMaxFieldVertices));
  checkRing(region.outer, "outer ring", source);
  if (signedArea(region.outer) < 0.0) std::reverse(region.outer.begin(), region.outer.end());
  for (std::size_t i = 0; i < region.holes.size(); ++i) {
    Ring& hole = region.holes[i];
    const std::string what = "hole " + std::to_string(i + 1);
    checkRing(hole, what, source);
    if (signedArea(hole) > 0.0) std::reverse(hole.begin(), hole.end());
    if (!ringInside(hole, region.outer))
      throw InputError(where(source) + ": " + what + " is not inside the outer ring");
    for (std::size_t j = 0; j < i; ++j) {
      const Ring& other = region.holes[j];
      if (ringsIntersect(hole, other) || swarmplan::contains(other, hole.front()) ||
          swarmplan::contains(hole, other.front()))
        throw InputError(where(source) + ": holes " + std::to_string(j + 1) + " and " +
                         std::to_string(i + 1) + " overlap");
    }
  }
  const double free = swarmplan::area(region);
  if (!(free > 1e-12)) throw InputError(where(source) + ": field has zero free area");

  if (optionalZone) {
    const CollectionZone& zone = *optionalZone;
    if (!(zone.side > 0.0) || !std::isfinite(zone.side))
      throw InputError(where(source) + ": collection zone side must be positive");
    if (!std::isfinite(zone.centre.x()) || !std::isfinite(zone.centre.y()))
      throw InputError(where(source) + ": collection zone centre is not finite");
    const Ring zoneRing = zone.ring();
    if (!ringInside(zoneRing, region.outer)) {
      std::ostringstream s;
      s << where(source) << ": collection zone is not inside the field (side " << zone.side
        << " m at " << zone.centre.x() << ", " << zone.centre.y() << ")";
      throw InputError(s.str());
    }
    for (std::size_t i = 0; i < region.holes.size(); ++i) {
      const Ring& hole = region.holes[i];
      if (ringsIntersect(zoneRing, hole) || swarmplan::contains(hole, zone.centre) ||
          swarmplan::contains(zoneRing, hole.front()))
        throw InputError(where(source) + ": collection zone overlaps hole " +
                         std::to_string(i + 1));
    }
  }

  Field f;
  f.name_ = std::move(name);
  f.region_ = std::move(region);
  f.zone_ = optionalZone;
  f.area_ = free;
  f.bounds_ = swarmplan::bounds(f.region_.outer);
  f.home_ = optionalZone ? optionalZone->centre : interiorPoint(f.region_, f.bounds_);
  return f;
}

}  // namespace swarmplan
