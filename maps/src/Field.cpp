#include "swarmplan/maps/Field.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "swarmplan/maps/Errors.hpp"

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

}  // namespace

Field Field::create(std::string name, PolygonWithHoles region, CollectionZone zone,
                    const std::string& source) {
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

  if (!(zone.side > 0.0) || !std::isfinite(zone.side))
    throw InputError(where(source) + ": collection zone side must be positive");
  const Ring zoneRing = zone.ring();
  if (!ringInside(zoneRing, region.outer))
    throw InputError(where(source) + ": collection zone is not inside the field");
  for (std::size_t i = 0; i < region.holes.size(); ++i) {
    const Ring& hole = region.holes[i];
    if (ringsIntersect(zoneRing, hole) || swarmplan::contains(hole, zone.centre) ||
        swarmplan::contains(zoneRing, hole.front()))
      throw InputError(where(source) + ": collection zone overlaps hole " + std::to_string(i + 1));
  }

  Field f;
  f.name_ = std::move(name);
  f.region_ = std::move(region);
  f.zone_ = zone;
  f.area_ = free;
  f.bounds_ = swarmplan::bounds(f.region_.outer);
  return f;
}

}  // namespace swarmplan
