#include "InsetSkeleton.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/arrange_offset_polygons_2.h>
#include <CGAL/create_offset_polygons_2.h>
#include <CGAL/create_straight_skeleton_from_polygon_with_holes_2.h>

#include <algorithm>
#include <string>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::coverage {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using Skeleton = CGAL::Straight_skeleton_2<Kernel>;

CgalPolygon toCgal(const Ring& ring) {
  CgalPolygon polygon;
  for (const Vec2& p : ring) polygon.push_back(Kernel::Point_2(p.x(), p.y()));
  return polygon;
}

Ring fromCgal(const CgalPolygon& polygon, bool counterClockwise) {
  Ring ring;
  ring.reserve(polygon.size());
  for (auto it = polygon.vertices_begin(); it != polygon.vertices_end(); ++it)
    ring.emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
  if ((signedArea(ring) > 0.0) != counterClockwise) std::reverse(ring.begin(), ring.end());
  return ring;
}
}  // namespace

struct InsetSkeleton::Impl {
  std::vector<PolygonWithHoles> pieces;
  std::vector<boost::shared_ptr<Skeleton>> skeletons;
};

InsetSkeleton::InsetSkeleton(const std::vector<PolygonWithHoles>& pieces)
    : impl_(std::make_unique<Impl>()) {
  impl_->pieces = pieces;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    CgalPolygonWithHoles polygon(toCgal(pieces[i].outer));
    for (const Ring& hole : pieces[i].holes) polygon.add_hole(toCgal(hole));
    auto skeleton = CGAL::create_interior_straight_skeleton_2(polygon, Kernel());
    if (!skeleton)
      throw InputError("coverage: cannot build the straight skeleton of part piece " +
                       std::to_string(i) + " (is it a simple polygon with disjoint holes?)");
    impl_->skeletons.push_back(std::move(skeleton));
  }
}

InsetSkeleton::~InsetSkeleton() = default;
InsetSkeleton::InsetSkeleton(InsetSkeleton&&) noexcept = default;
InsetSkeleton& InsetSkeleton::operator=(InsetSkeleton&&) noexcept = default;

std::vector<PolygonWithHoles> InsetSkeleton::offset(double distance) const {
  if (distance <= 0.0) return impl_->pieces;
  std::vector<PolygonWithHoles> result;
  for (const auto& skeleton : impl_->skeletons) {
    const auto contours =
        CGAL::create_offset_polygons_2<CgalPolygon>(distance, *skeleton, Kernel());
    bool arranged = true;
    const auto polygons = CGAL::arrange_offset_polygons_2<CgalPolygonWithHoles>(contours, arranged);
    for (const auto& polygon : polygons) {
      PolygonWithHoles piece;
      piece.outer = fromCgal(polygon->outer_boundary(), true);
      if (piece.outer.size() < 3 || signedArea(piece.outer) <= 0.0) continue;
      for (auto h = polygon->holes_begin(); h != polygon->holes_end(); ++h) {
        Ring hole = fromCgal(*h, false);
        if (hole.size() >= 3) piece.holes.push_back(std::move(hole));
      }
      result.push_back(std::move(piece));
    }
  }
  return result;
}

}  // namespace swarmplan::coverage
