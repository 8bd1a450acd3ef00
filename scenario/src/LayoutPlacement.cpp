// A layout's objects as geometry (Layout.hpp): rock footprints as holes of the field, cube
// centres checked against the field, the rocks and each other.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/scenario/Layout.hpp"

namespace swarmplan {

namespace {

std::string at(const Vec2& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

std::string metres(double v) {
  std::ostringstream os;
  os << v << " m";
  return os.str();
}

std::string cubeName(const LayoutObject& c) {
  return "cube " + c.name + " at " + at(c.position);
}

/// The first rock whose footprint holds p, or nullptr.
const LayoutObject* rockHolding(const Layout& layout, const LayoutParams& params, const Vec2& p) {
  for (const LayoutObject& r : layout.rocks)
    if (contains(rockFootprint(r, params), p)) return &r;
  return nullptr;
}

void checkSameSpots(const Layout& layout, const LayoutParams& params) {
  // Sorted by x, so that only neighbours within sameSpot in x are compared.
  std::vector<std::size_t> order(layout.cubes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return layout.cubes[a].position.x() < layout.cubes[b].position.x();
  });
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const LayoutObject& a = layout.cubes[order[i]];
      const LayoutObject& b = layout.cubes[order[j]];
      if (b.position.x() - a.position.x() > params.sameSpot) break;
      if ((a.position - b.position).norm() <= params.sameSpot) {
        const LayoutObject& first = order[i] < order[j] ? a : b;
        const LayoutObject& second = order[i] < order[j] ? b : a;
        throw InputError(layout.source + ": cubes " + first.name + " and " + second.name +
                         " are on one spot " + at(first.position) + " (closer than " +
                         "layout.same_spot = " + metres(params.sameSpot) + ")");
      }
    }
}

void checkInsideRocks(const Layout& layout, const LayoutParams& params) {
  for (const LayoutObject& c : layout.cubes)
    if (const LayoutObject* r = rockHolding(layout, params, c.position))
      throw InputError(layout.source + ": " + cubeName(c) + " is inside rock " + r->name);
}

}  // namespace

Ring rockFootprint(const LayoutObject& rock, const LayoutParams& params) {
  const double length = rock.size > 0.0 ? rock.size : params.rockLength;
  const double width =
      rock.size > 0.0 ? rock.size * params.rockWidth / params.rockLength : params.rockWidth;
  const double c = std::cos(rock.yaw), s = std::sin(rock.yaw);
  Ring ring;
  for (const Vec2& corner : {Vec2(-0.5 * width, -0.5 * length), Vec2(0.5 * width, -0.5 * length),
                             Vec2(0.5 * width, 0.5 * length), Vec2(-0.5 * width, 0.5 * length)})
    ring.push_back(rock.position +
                   Vec2(c * corner.x() - s * corner.y(), s * corner.x() + c * corner.y()));
  return ring;
}

Field withLayoutRocks(const Field& field, const Layout& layout, const LayoutParams& params) {
  if (layout.rocks.empty()) return field;
  PolygonWithHoles region = field.region();
  for (const LayoutObject& r : layout.rocks) {
    // A rock must stand inside the walls with its whole footprint.
    for (const Vec2& corner : rockFootprint(r, params))
      if (!contains(field.outer(), corner))
        throw InputError(layout.source + ": rock " + r.name + " at " + at(r.position) +
                         " reaches outside the field " + field.name());
    if (field.hasZone())
      for (const Vec2& corner : rockFootprint(r, params))
        if (field.zone().contains(corner))
          throw InputError(layout.source + ": rock " + r.name + " at " + at(r.position) +
                           " reaches into the collection zone");
    region.holes.push_back(rockFootprint(r, params));
  }
  try {
    return Field::createWithOptionalZone(field.name(), std::move(region), field.optionalZone(),
                                         layout.source);
  } catch (const InputError& e) {
    throw InputError(layout.source + ": its rocks on field " + field.name() + ": " + e.what());
  }
}

std::vector<Vec2> layoutCubes(const Layout& layout, const LayoutParams& params) {
  checkInsideRocks(layout, params);
  checkSameSpots(layout, params);
  std::vector<Vec2> out;
  out.reserve(layout.cubes.size());
  for (const LayoutObject& c : layout.cubes) out.push_back(c.position);
  return out;
}

std::vector<Vec2> layoutCubes(const Layout& layout, const Field& field, const LayoutParams& params,
                              double cubeSize) {
  checkInsideRocks(layout, params);
  for (const LayoutObject& c : layout.cubes) {
    if (!field.contains(c.position))
      throw InputError(layout.source + ": " + cubeName(c) + " is outside the field " +
                       field.name());
    // A cube placed in the zone would count as collected before any rover moved.
    if (field.hasZone() && field.zone().contains(c.position))
      throw InputError(layout.source + ": " + cubeName(c) +
                       " is inside the collection zone (it would count as collected at the start)");
    if (c.size > 0.0 && std::abs(c.size - cubeSize) > 1e-6)
      throw InputError(layout.source + ": " + cubeName(c) + " is " + metres(c.size) +
                       " wide; the world's cubes are " + metres(cubeSize) + " (cubes.size)");
  }
  return layoutCubes(layout, params);
}

}  // namespace swarmplan
