#pragma once
// Internal to planners/src/partition, and the only header there with CGAL in it: the exact
// kernel (Epeck) and the arrangement and polygon-set types of the partition's two CGAL sources
// (PartitionArrangement.cpp, PartitionCertificate.cpp), with the conversions between them and
// the double rings of the rest.

// GCC 12 with -fsanitize=address,undefined reports -Wmaybe-uninitialized inside CGAL's inlined
// filtered predicates (Epic_converter.h): a false positive, silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <vector>

#include "PartitionDetail.hpp"

namespace swarmplan::partition_detail {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using ExactFT = Kernel::Exact_kernel::FT;
using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegmentTraits, int>;
using Dcel = CGAL::Arr_face_extended_dcel<Traits, int>;
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using Halfedge = Arrangement::Halfedge_const_handle;
using Face = Arrangement::Face_const_handle;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

inline Point toPoint(const Vec2& p) {
  return {p.x(), p.y()};
}
inline Vec2 toVec(const Point& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

/// The double ring of exact points: consecutive repeats and a closing repeat dropped.
inline Ring toRing(const std::vector<Point>& points) {
  Ring ring;
  ring.reserve(points.size());
  for (const Point& p : points) {
    const Vec2 v = toVec(p);
    if (ring.empty() || v != ring.back()) ring.push_back(v);
  }
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

inline Polygon toPolygon(const Ring& ring) {
  Polygon p;
  for (const Vec2& v : ring) p.push_back(toPoint(v));
  return p;
}

inline PolygonHoles toPolygonHoles(const PolygonWithHoles& piece) {
  PolygonHoles p(toPolygon(piece.outer));
  for (const Ring& h : piece.holes) p.add_hole(toPolygon(h));
  return p;
}

}  // namespace swarmplan::partition_detail
