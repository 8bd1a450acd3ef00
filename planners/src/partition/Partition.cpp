// Partition plans on CGAL (Epeck). The one-dimensional cut positions come from
// PartitionCuts.cpp (doubles); here the region is cut exactly: one arrangement of the region's
// edges and all cut segments (or grid lines, for `balanced`), faces labelled by propagation
// from the unbounded face (inside/outside, exact) and by the side of the cuts (exact
// orientation for strips), and each part's boundary walked out of the arrangement. So no
// Boolean operation per part: Polygon_set_2 is used for the certificate and for
// free-minus-swept only. See docs/PARTITION.md.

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

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "PartitionCuts.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {

namespace {

using partition_detail::RingSet;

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

// Face labels in the arrangement.
constexpr int kUnvisited = INT_MIN;
constexpr int kOutside = -1;
constexpr int kInsideUnlabelled = -2;

// Headings tried by the fewest-turns search besides the wall directions: every 5 degrees.
constexpr int kHeadingSteps = 36;
// Target number of grid cells per part for `balanced`, and the bounds on the cell count.
constexpr int kCellsPerPart = 64;
constexpr int kMinCells = 1024;
constexpr int kMaxCells = 16384;
// Sides of the polygon that stands for the disc swept around each path vertex.
constexpr int kPathDiscSides = 16;

Point toPoint(const Vec2& p) { return {p.x(), p.y()}; }
Vec2 toVec(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

// ---------------------------------------------------------------------------------------
// The cut arrangement

struct CutArrangement {
  Arrangement arr;
  std::vector<char> edgeLeftToRight;  // per region edge: its direction in the input ring
};

// Inserts the rings' edges (data = edge index) and the cut segments (data = -1 - k), then marks
// every face kOutside or kInsideUnlabelled by walking from the unbounded face: across a region
// edge the face on the twin's left is inside iff the twin runs the way the ring edge does (the
// interior lies left of every ring edge); across a cut nothing changes.
void buildArrangement(const RingSet& rings, const std::vector<std::pair<Vec2, Vec2>>& cuts,
                      CutArrangement& out) {
  std::vector<Traits::Curve_2> curves;
  int index = 0;
  for (const Ring& ring : rings) {
    const std::size_t m = ring.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Point a = toPoint(ring[i]);
      const Point b = toPoint(ring[(i + 1) % m]);
      if (a == b) {
        out.edgeLeftToRight.push_back(0);
        ++index;
        continue;
      }
      out.edgeLeftToRight.push_back(CGAL::compare_xy(a, b) == CGAL::SMALLER ? 1 : 0);
      curves.emplace_back(SegmentTraits::Curve_2(a, b), index++);
    }
  }
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const Point a = toPoint(cuts[k].first);
    const Point b = toPoint(cuts[k].second);
    if (a != b) curves.emplace_back(SegmentTraits::Curve_2(a, b), -1 - static_cast<int>(k));
  }
  CGAL::insert(out.arr, curves.begin(), curves.end());
  for (auto f = out.arr.faces_begin(); f != out.arr.faces_end(); ++f) f->set_data(kUnvisited);
  std::queue<Arrangement::Face_handle> queue;
  out.arr.unbounded_face()->set_data(kOutside);
  queue.push(out.arr.unbounded_face());
  auto visit = [&](Arrangement::Halfedge_handle h, bool inside) {
    Arrangement::Face_handle g = h->twin()->face();
    if (g->data() != kUnvisited) return;
    bool gInside = inside;
    for (auto it = h->curve().data().begin(); it != h->curve().data().end(); ++it)
      if (*it >= 0) {
        const bool l2r = h->twin()->direction() == CGAL::ARR_LEFT_TO_RIGHT;
        gInside = l2r == (out.edgeLeftToRight[static_cast<std::size_t>(*it)] != 0);
        break;
      }
    g->set_data(gInside ? kInsideUnlabelled : kOutside);
    queue.push(g);
  };
  while (!queue.empty()) {
    Arrangement::Face_handle f = queue.front();
    queue.pop();
    const bool inside = f->data() != kOutside;
    if (f->has_outer_ccb()) {
      auto c = f->outer_ccb();
      const auto start = c;
      do visit(c, inside); while (++c != start);
    }
    for (auto inner = f->inner_ccbs_begin(); inner != f->inner_ccbs_end(); ++inner) {
      auto c = *inner;
      const auto start = c;
      do visit(c, inside); while (++c != start);
    }
  }
}

template <typename Fn>
void forEachBoundaryHalfedge(Face f, Fn&& fn) {
  if (f->has_outer_ccb()) {
    auto c = f->outer_ccb();
    const auto start = c;
    do fn(Halfedge(c)); while (++c != start);
  }
  for (auto inner = f->inner_ccbs_begin(); inner != f->inner_ccbs_end(); ++inner) {
    auto c = *inner;
    const auto start = c;
    do fn(Halfedge(c)); while (++c != start);
  }
}

// The longest halfedge of f that lies on the region boundary only (never on a cut): its
// midpoint is strictly inside f's slab or wedge.
std::optional<Halfedge> longestPureRegionHalfedge(Face f) {
  std::optional<Halfedge> best;
  double bestLength = -1.0;
  forEachBoundaryHalfedge(f, [&](Halfedge h) {
    for (auto it = h->curve().data().begin(); it != h->curve().data().end(); ++it)
      if (*it < 0) return;
    const double l = (toVec(h->source()->point()) - toVec(h->target()->point())).squaredNorm();
    if (l > bestLength) {
      bestLength = l;
      best = h;
    }
  });
  return best;
}

// Drops vertices where the boundary runs straight on (exact test).
std::vector<Point> dropCollinear(const std::vector<Point>& ring) {
  std::vector<Point> s;
  for (const Point& p : ring) {
    while (s.size() >= 2 && CGAL::collinear(s[s.size() - 2], s.back(), p)) s.pop_back();
    s.push_back(p);
  }
  bool changed = true;
  while (changed && s.size() >= 3) {
    changed = false;
    if (CGAL::collinear(s[s.size() - 2], s.back(), s.front())) {
      s.pop_back();
      changed = true;
    } else if (CGAL::collinear(s.back(), s.front(), s[1])) {
      s.erase(s.begin());
      changed = true;
    }
  }
  return s;
}

Ring toRing(const std::vector<Point>& points) {
  Ring ring;
  ring.reserve(points.size());
  for (const Point& p : points) {
    const Vec2 v = toVec(p);
    if (ring.empty() || v != ring.back()) ring.push_back(v);
  }
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

// Walks the boundary of every label's union of faces. At a vertex the walk turns into the
// next boundary halfedge around it inside the part, so parts touching themselves at a vertex
// come out as separate rings. Counter-clockwise rings are pieces, clockwise ones holes; a hole
// goes to the smallest piece that contains it.
std::vector<std::vector<PolygonWithHoles>> assemble(const Arrangement& arr, int labels) {
  struct Cycle {
    std::vector<Point> points;
    ExactFT twiceArea;
  };
  std::vector<std::vector<Cycle>> cycles(static_cast<std::size_t>(labels));
  std::unordered_set<const void*> done;
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h) {
    const int label = h->face()->data();
    if (label < 0 || h->twin()->face()->data() == label) continue;
    if (done.count(&*h)) continue;
    Cycle cycle;
    Halfedge e = h;
    do {
      done.insert(&*e);
      cycle.points.push_back(e->source()->point());
      Halfedge next = e->next();
      while (next->twin()->face()->data() == label) next = next->twin()->next();
      e = next;
    } while (e != Halfedge(h));
    cycle.points = dropCollinear(cycle.points);
    if (cycle.points.size() < 3) continue;
    ExactFT twice = 0;
    const std::size_t m = cycle.points.size();
    for (std::size_t i = 0; i < m; ++i) {
      const auto& a = CGAL::exact(cycle.points[i]);
      const auto& b = CGAL::exact(cycle.points[(i + 1) % m]);
      twice += a.x() * b.y() - a.y() * b.x();
    }
    cycle.twiceArea = twice;
    cycles[static_cast<std::size_t>(label)].push_back(std::move(cycle));
  }
  std::vector<std::vector<PolygonWithHoles>> out(static_cast<std::size_t>(labels));
  for (std::size_t l = 0; l < cycles.size(); ++l) {
    std::vector<const Cycle*> outers;
    std::vector<const Cycle*> holes;
    for (const Cycle& c : cycles[l]) (CGAL::is_positive(c.twiceArea) ? outers : holes).push_back(&c);
    std::vector<Polygon> outerPolygons;
    for (const Cycle* c : outers) {
      outerPolygons.emplace_back(c->points.begin(), c->points.end());
      out[l].push_back({toRing(c->points), {}});
    }
    for (const Cycle* h : holes) {
      const Point probe = CGAL::midpoint(h->points[0], h->points[1]);
      std::size_t owner = outers.size();
      for (std::size_t o = 0; o < outers.size(); ++o) {
        if (outerPolygons[o].bounded_side(probe) != CGAL::ON_BOUNDED_SIDE) continue;
        if (owner == outers.size() || outers[o]->twiceArea < outers[owner]->twiceArea) owner = o;
      }
      if (owner < outers.size()) out[l][owner].holes.push_back(toRing(h->points));
    }
    for (auto& piece : out[l]) {
      // rounding to doubles can collapse a sliver: keep only real rings
      piece.holes.erase(std::remove_if(piece.holes.begin(), piece.holes.end(),
                                       [](const Ring& r) { return r.size() < 3; }),
                        piece.holes.end());
    }
    out[l].erase(std::remove_if(out[l].begin(), out[l].end(),
                                [](const PolygonWithHoles& p) { return p.outer.size() < 3; }),
                 out[l].end());
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Cutting a region into slabs, wedges or grid cells

double regionRadius(const RingSet& rings, const Vec2& centre) {
  double r = 0.0;
  for (const Ring& ring : rings)
    for (const Vec2& p : ring) r = std::max(r, (p - centre).norm());
  return r;
}

// Slab k (k = 0..cuts.size()) is normal . p in [cuts[k-1], cuts[k]].
std::vector<std::vector<PolygonWithHoles>> cutIntoSlabs(const RingSet& rings,
                                                        const Vec2& normal,
                                                        const std::vector<double>& cuts) {
  const Vec2 tangent(-normal.y(), normal.x());
  const partition_detail::Extent along = partition_detail::projectionExtent(rings, tangent);
  const double margin = 1.0 + (along.max - along.min);
  std::vector<std::pair<Vec2, Vec2>> segments;
  for (double c : cuts)  // directed along -tangent: the slab above the cut is on the left
    segments.emplace_back(c * normal + (along.max + margin) * tangent,
                          c * normal + (along.min - margin) * tangent);
  CutArrangement ca;
  buildArrangement(rings, segments, ca);
  std::vector<std::pair<Point, Point>> exactCuts;
  for (const auto& s : segments) exactCuts.emplace_back(toPoint(s.first), toPoint(s.second));
  for (auto f = ca.arr.faces_begin(); f != ca.arr.faces_end(); ++f) {
    if (f->data() == kOutside) continue;
    int slab = 0;
    if (!exactCuts.empty()) {
      const auto h = longestPureRegionHalfedge(f);
      const Point mid = h ? CGAL::midpoint((*h)->source()->point(), (*h)->target()->point())
                          : f->outer_ccb()->source()->point();
      // number of cuts with `mid` on their left (above them); monotone in k
      std::size_t lo = 0;
      std::size_t hi = exactCuts.size();
      while (lo < hi) {
        const std::size_t m = (lo + hi) / 2;
        if (CGAL::orientation(exactCuts[m].first, exactCuts[m].second, mid) == CGAL::LEFT_TURN)
          lo = m + 1;
        else
          hi = m;
      }
      slab = static_cast<int>(lo);
    }
    f->set_data(slab);
  }
  return assemble(ca.arr, static_cast<int>(cuts.size()) + 1);
}

// Wedge k lies between the rays at start + sweeps[k-1] and start + sweeps[k] (sweeps[-1] = 0,
// sweeps[n-1] = 2 pi), counter-clockwise about the centre.
std::vector<std::vector<PolygonWithHoles>> cutIntoWedges(const RingSet& rings,
                                                         const Vec2& centre, double start,
                                                         const std::vector<double>& sweeps) {
  const int n = static_cast<int>(sweeps.size()) + 1;
  std::vector<std::pair<Vec2, Vec2>> segments;
  if (n > 1) {
    const double radius = 2.0 * regionRadius(rings, centre) + 1.0;
    segments.emplace_back(centre, centre + radius * Vec2(std::cos(start), std::sin(start)));
    for (double s : sweeps)
      segments.emplace_back(centre,
                            centre + radius * Vec2(std::cos(start + s), std::sin(start + s)));
  }
  CutArrangement ca;
  buildArrangement(rings, segments, ca);
  for (auto f = ca.arr.faces_begin(); f != ca.arr.faces_end(); ++f) {
    if (f->data() == kOutside) continue;
    int wedge = 0;
    if (n > 1) {
      const auto h = longestPureRegionHalfedge(f);
      const Vec2 mid = h ? 0.5 * (toVec((*h)->source()->point()) + toVec((*h)->target()->point()))
                         : toVec(f->outer_ccb()->source()->point());
      const Vec2 d = mid - centre;
      double psi = std::fmod(std::atan2(d.y(), d.x()) - start, 2.0 * kPi);
      if (psi < 0.0) psi += 2.0 * kPi;
      wedge = static_cast<int>(std::upper_bound(sweeps.begin(), sweeps.end(), psi) - sweeps.begin());
    }
    f->set_data(wedge);
  }
  return assemble(ca.arr, n);
}

double distanceToPieces(const std::vector<PolygonWithHoles>& pieces, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const PolygonWithHoles& piece : pieces) {
    if (contains(piece, p)) return 0.0;
    best = std::min(best, distanceToBoundary(piece, p));
  }
  return best;
}

// `balanced`: grid cells clipped exactly to the region, grown and rebalanced as a graph.
std::vector<std::vector<PolygonWithHoles>> balancedParts(const RingSet& rings, int n,
                                                         double swath, const Vec2& home) {
  const double freeArea = partition_detail::totalSignedArea(rings);
  const int target = std::clamp(kCellsPerPart * n, kMinCells, std::max(kMaxCells, 16 * n));
  const double side = std::sqrt(freeArea / target);
  Box2 box;
  box.min = box.max = rings.front().front();
  for (const Ring& r : rings)
    for (const Vec2& p : r) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
  const Vec2 size = box.size();
  const int nx = std::max(1, static_cast<int>(std::ceil(size.x() / side)));
  const int ny = std::max(1, static_cast<int>(std::ceil(size.y() / side)));
  const double margin = side;
  std::vector<std::pair<Vec2, Vec2>> segments;
  for (int i = 1; i < nx; ++i) {
    const double x = box.min.x() + size.x() * i / nx;
    segments.emplace_back(Vec2(x, box.min.y() - margin), Vec2(x, box.max.y() + margin));
  }
  for (int j = 1; j < ny; ++j) {
    const double y = box.min.y() + size.y() * j / ny;
    segments.emplace_back(Vec2(box.min.x() - margin, y), Vec2(box.max.x() + margin, y));
  }
  CutArrangement ca;
  buildArrangement(rings, segments, ca);
  std::vector<Arrangement::Face_handle> cells;
  for (auto f = ca.arr.faces_begin(); f != ca.arr.faces_end(); ++f)
    if (f->data() != kOutside) {
      f->set_data(static_cast<int>(cells.size()));
      cells.push_back(f);
    }
  partition_detail::CellGraph graph;
  graph.neighbours.resize(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    PolygonWithHoles poly;
    Ring* ring = &poly.outer;
    auto collect = [&](Arrangement::Ccb_halfedge_const_circulator circ) {
      const auto start = circ;
      do ring->push_back(toVec(circ->source()->point())); while (++circ != start);
    };
    collect(cells[c]->outer_ccb());
    for (auto inner = cells[c]->inner_ccbs_begin(); inner != cells[c]->inner_ccbs_end(); ++inner) {
      poly.holes.emplace_back();
      ring = &poly.holes.back();
      collect(*inner);
    }
    double a = signedArea(poly.outer);
    Vec2 moment(0.0, 0.0);
    auto addMoment = [&](const Ring& r) {
      for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
        const double w = cross(r[j], r[i]);
        moment += w * (r[j] + r[i]) / 6.0;
      }
    };
    addMoment(poly.outer);
    for (const Ring& h : poly.holes) {
      a += signedArea(h);
      addMoment(h);
    }
    graph.area.push_back(a);
    graph.centroid.push_back(a > 0.0 ? Vec2(moment / a) : poly.outer.front());
    graph.travel.push_back(distanceToPieces({poly}, home));
    std::vector<int>& nb = graph.neighbours[c];
    forEachBoundaryHalfedge(cells[c], [&](Halfedge h) {
      const int other = h->twin()->face()->data();
      if (other >= 0 && other != static_cast<int>(c)) nb.push_back(other);
    });
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  const partition_detail::BalanceResult result = partition_detail::balanceCells(graph, n, swath);
  for (std::size_t c = 0; c < cells.size(); ++c) cells[c]->set_data(result.label[c]);
  return assemble(ca.arr, n);
}

// ---------------------------------------------------------------------------------------
// Parts, assignment and certificate

Polygon toPolygon(const Ring& ring) {
  Polygon p;
  for (const Vec2& v : ring) p.push_back(toPoint(v));
  return p;
}

PolygonHoles toPolygonHoles(const PolygonWithHoles& piece) {
  PolygonHoles p(toPolygon(piece.outer));
  for (const Ring& h : piece.holes) p.add_hole(toPolygon(h));
  return p;
}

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
    if (signedArea(r) > 0.0) polys.push_back({r, {}});
    else holes.push_back(&r);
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

PartitionCertificate certify(const std::vector<Part>& parts, const PolygonSet& region) {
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
  cert.unionRelativeError =
      CGAL::is_positive(regionArea)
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
  cert.allConnected = std::all_of(parts.begin(), parts.end(), [](const Part& p) { return p.connected; });
  cert.allConvex = std::all_of(parts.begin(), parts.end(), [](const Part& p) { return p.convex; });
  return cert;
}

std::vector<Part> makeParts(std::vector<std::vector<PolygonWithHoles>> pieces, double swath,
                            const Vec2& home) {
  std::vector<Part> parts;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    Part part;
    part.index = static_cast<int>(k);
    part.rover = static_cast<int>(k);
    part.pieces = std::move(pieces[k]);
    for (const PolygonWithHoles& p : part.pieces) part.area += area(p);
    part.connected = part.pieces.size() == 1;
    part.convex = part.connected && part.pieces.front().holes.empty() &&
                  toPolygon(part.pieces.front().outer).is_convex();
    const double travel = part.pieces.empty() ? 0.0 : distanceToPieces(part.pieces, home);
    part.work = part.area / swath + 2.0 * travel;
    parts.push_back(std::move(part));
  }
  return parts;
}

// Rovers (rows) to parts (columns) by least total distance from the rover's start to the
// nearest point of the part; extra rovers get dummy columns (no part).
void assignRovers(std::vector<Part>& parts, const std::vector<Pose2>& starts) {
  if (starts.empty()) return;
  const std::size_t size = std::max(parts.size(), starts.size());
  std::vector<std::vector<double>> cost(size, std::vector<double>(size, 0.0));
  for (std::size_t r = 0; r < starts.size(); ++r)
    for (std::size_t p = 0; p < parts.size(); ++p)
      cost[r][p] = distanceToPieces(parts[p].pieces, starts[r].position);
  const std::vector<int> assignment = hungarianAssignment(cost);
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const auto p = static_cast<std::size_t>(assignment[r]);
    if (p < parts.size()) parts[p].rover = static_cast<int>(r);
  }
}

RingSet ringsOf(const PolygonWithHoles& p) {
  RingSet rings{p.outer};
  for (const Ring& h : p.holes) rings.push_back(h);
  return rings;
}

void checkOptions(const PartitionOptions& options, const std::string& where) {
  if (!(options.swathWidth > 0.0) || !std::isfinite(options.swathWidth))
    throw InputError(where + ": swathWidth must be a positive number of metres, got " +
                     formatNumber(options.swathWidth));
  if (options.heading && !std::isfinite(*options.heading))
    throw InputError(where + ": heading must be finite");
}

void checkCount(int n, double freeArea, double swath, const std::string& fieldName) {
  if (n < 1)
    throw InputError("--rovers " + std::to_string(n) + ": at least one rover is needed");
  const double swath2 = swath * swath;
  if (freeArea / n < swath2) {
    const double most = std::floor(freeArea / swath2);
    throw InputError("--rovers " + std::to_string(n) + " is too many for a field of " +
                     formatNumber(freeArea) + " m^2 (" + fieldName + "): each part would be " +
                     formatNumber(freeArea / n) + " m^2, less than a swath squared (" +
                     formatNumber(swath2) + " m^2); use at most " + formatNumber(most) +
                     " rovers");
  }
}

// The three methods on any set of rings.
std::vector<Part> partitionRings(const RingSet& rings, int n, PartitionMethod method,
                                 const PartitionOptions& options, const Vec2& home) {
  std::vector<std::vector<PolygonWithHoles>> pieces;
  switch (method) {
    case PartitionMethod::Strips: {
      const double heading =
          options.heading ? *options.heading
                          : partition_detail::fewestTurnsHeading(rings, n, options.swathWidth,
                                                                 kHeadingSteps);
      const Vec2 normal = partition_detail::stripNormal(heading);
      pieces = cutIntoSlabs(rings, normal, partition_detail::equalAreaCuts(rings, normal, n));
      break;
    }
    case PartitionMethod::Sectors: {
      const double start = options.heading.value_or(0.0);
      pieces = cutIntoWedges(rings, home, start,
                             partition_detail::equalAreaSweeps(rings, home, start, n));
      break;
    }
    case PartitionMethod::Balanced:
      pieces = balancedParts(rings, n, options.swathWidth, home);
      break;
  }
  return makeParts(std::move(pieces), options.swathWidth, home);
}

}  // namespace

PartitionPlan partitionField(const Field& field, int n, const PartitionOptions& options) {
  checkOptions(options, "partition of " + field.name());
  checkCount(n, field.area(), options.swathWidth, field.name());
  if (!options.starts.empty() && options.starts.size() != static_cast<std::size_t>(n))
    throw InputError("partition of " + field.name() + ": " + std::to_string(options.starts.size()) +
                     " start poses for " + std::to_string(n) + " rovers");
  const RingSet rings = ringsOf(field.region());
  PartitionPlan plan;
  plan.method = options.method;
  plan.parts = partitionRings(rings, n, options.method, options, field.home());
  assignRovers(plan.parts, options.starts);
  plan.certificate = certify(plan.parts, toPolygonSet(rings));
  return plan;
}

PartitionPlan repartition(const Field& field, const SweptArea& swept,
                          const std::vector<Pose2>& freeRovers, const PartitionOptions& options) {
  const std::string where = "repartition of " + field.name();
  checkOptions(options, where);
  if (freeRovers.empty()) throw InputError(where + ": no free rovers");
  if (!swept.paths.empty() && (!(swept.pathWidth > 0.0) || !std::isfinite(swept.pathWidth)))
    throw InputError(where + ": pathWidth must be a positive number of metres, got " +
                     formatNumber(swept.pathWidth));
  std::vector<PolygonHoles> sweptPolygons;
  for (std::size_t i = 0; i < swept.polygons.size(); ++i) {
    PolygonWithHoles p = swept.polygons[i];
    const std::string what = where + ": swept polygon " + std::to_string(i + 1);
    removeRepeatedVertices(p.outer);
    if (p.outer.size() < 3 || !isSimple(p.outer) || std::abs(signedArea(p.outer)) <= 0.0)
      throw InputError(what + " is not a simple polygon");
    if (signedArea(p.outer) < 0.0) std::reverse(p.outer.begin(), p.outer.end());
    for (Ring& h : p.holes) {
      removeRepeatedVertices(h);
      if (h.size() < 3 || !isSimple(h)) throw InputError(what + " has a hole that is not simple");
      if (signedArea(h) > 0.0) std::reverse(h.begin(), h.end());
    }
    sweptPolygons.push_back(toPolygonHoles(p));
  }
  // Paths are buffered a hair wider than half the width: neighbouring swaths of a lawnmower
  // (spacing = width) abut exactly only in exact arithmetic; from rotated doubles they leave
  // hairline gaps (~1e-15 m) that would become slivers and spikes of the remainder.
  const double half =
      0.5 * swept.pathWidth * (1.0 + 1e-9) + 1e-12 * std::sqrt(field.area());
  // The polygon about each vertex circumscribes the disc (so it covers the rectangles' end
  // edges and the outside of every turn, leaving no notches), with a vertex on the normal of
  // the incoming segment (so no polygon edge runs along a rectangle side).
  const double discRadius = half / std::cos(kPi / kPathDiscSides);
  for (const auto& path : swept.paths) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (!std::isfinite(path[i].x()) || !std::isfinite(path[i].y()))
        throw InputError(where + ": swept path point is not finite");
    }
    for (std::size_t i = 0; i < path.size(); ++i) {
      double phase = 0.0;
      for (std::size_t j : {i, i + 1}) {  // incoming segment, else outgoing
        if (j == 0 || j >= path.size()) continue;
        const Vec2 d = path[j] - path[j - 1];
        if (d.norm() <= 0.0) continue;
        phase = std::atan2(d.y(), d.x()) + 0.5 * kPi;
        break;
      }
      sweptPolygons.emplace_back(
          toPolygon(regularPolygon(path[i], discRadius, kPathDiscSides, phase)));
      if (i + 1 == path.size()) continue;
      const Vec2 d = path[i + 1] - path[i];
      if (d.norm() <= 0.0) continue;
      const Vec2 side = half * Vec2(-d.y(), d.x()) / d.norm();
      sweptPolygons.emplace_back(toPolygon(
          Ring{path[i] - side, path[i + 1] - side, path[i + 1] + side, path[i] + side}));
    }
  }
  PolygonSet remaining = toPolygonSet(ringsOf(field.region()));
  if (!sweptPolygons.empty()) {
    PolygonSet sweptSet;
    sweptSet.join(sweptPolygons.begin(), sweptPolygons.end());
    remaining.difference(sweptSet);
  }
  RingSet rings;
  {
    std::vector<PolygonHoles> polys;
    remaining.polygons_with_holes(std::back_inserter(polys));
    // Pieces of negligible area are dropped: swaths that abut in exact arithmetic rarely do
    // in rotated doubles, and the hairline gaps between them would otherwise become pieces
    // (of ~1e-15 m^2) of some part. The certificate below still compares with the exact
    // remainder, so what is dropped shows in unionRelativeError.
    const ExactFT negligible = ExactFT(2e-12 * field.area());
    for (const PolygonHoles& p : polys) {
      ExactFT twice = exactTwiceArea(p.outer_boundary());
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h) twice += exactTwiceArea(*h);
      if (twice <= negligible) continue;
      std::vector<Point> outer(p.outer_boundary().vertices_begin(), p.outer_boundary().vertices_end());
      rings.push_back(toRing(outer));
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h)
        rings.push_back(toRing(std::vector<Point>(h->vertices_begin(), h->vertices_end())));
    }
    rings.erase(std::remove_if(rings.begin(), rings.end(), [](const Ring& r) { return r.size() < 3; }),
                rings.end());
  }
  const double left = CGAL::to_double(exactTwiceArea(remaining)) / 2.0;
  PartitionPlan plan;
  plan.method = options.method;
  if (rings.empty() || !(left > 1e-12 * field.area())) {  // nothing left to search
    plan.certificate = certify(plan.parts, remaining);
    plan.certificate.unionRelativeError = 0.0;
    return plan;
  }
  const double swath2 = options.swathWidth * options.swathWidth;
  const int n = static_cast<int>(std::clamp(std::floor(left / swath2), 1.0,
                                            static_cast<double>(freeRovers.size())));
  const Vec2 home = field.home();
  PartitionMethod method = options.method;
  if (method == PartitionMethod::Sectors) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const Ring& r : rings) clearance = std::min(clearance, distanceToBoundary(r, home));
    if (!(clearance > 1e-9 * std::sqrt(field.area()))) method = PartitionMethod::Balanced;
  }
  plan.parts = partitionRings(rings, n, method, options, home);
  const bool empty = std::any_of(plan.parts.begin(), plan.parts.end(),
                                 [](const Part& p) { return p.pieces.empty() || !(p.area > 0.0); });
  if (empty && method != PartitionMethod::Balanced) {
    method = PartitionMethod::Balanced;
    plan.parts = partitionRings(rings, n, method, options, home);
  }
  plan.method = method;
  assignRovers(plan.parts, freeRovers);
  plan.certificate = certify(plan.parts, remaining);
  return plan;
}

std::vector<Part> splitBand(const Field& field, const PolygonWithHoles& band, int dropoffRovers) {
  if (dropoffRovers < 0)
    throw InputError("splitBand: dropoffRovers must not be negative, got " +
                     std::to_string(dropoffRovers));
  if (dropoffRovers == 0 || band.outer.size() < 3) return {};
  const PartitionOptions defaults;
  const RingSet rings = ringsOf(band);
  const Vec2 home = field.home();
  // Sectors about home, so that every drop-off rover's part touches home; equal-area strips
  // across the band when home is not inside it.
  const bool homeInside = contains(band, home) && distanceToBoundary(band, home) > 0.0;
  PartitionOptions options = defaults;
  options.method = homeInside ? PartitionMethod::Sectors : PartitionMethod::Strips;
  options.heading = 0.0;
  return partitionRings(rings, dropoffRovers, options.method, options, home);
}

RelayLayout relayLayout(const Field& field, int n, const RelayOptions& options) {
  const std::string where = "relay layout of " + field.name();
  const PartitionOptions defaults;
  checkCount(n, field.area(), defaults.swathWidth, field.name());
  if (!(options.bandFraction > 0.0 && options.bandFraction < 1.0))
    throw InputError(where + ": bandFraction must lie in (0, 1), got " +
                     formatNumber(options.bandFraction));
  if (options.dropoffRovers < 0 || (n >= 2 && options.dropoffRovers >= n) ||
      (n == 1 && options.dropoffRovers > 0))
    throw InputError(where + ": dropoffRovers = " + std::to_string(options.dropoffRovers) +
                     " leaves no search rover among " + std::to_string(n));
  if (!options.starts.empty() && options.starts.size() != static_cast<std::size_t>(n))
    throw InputError(where + ": " + std::to_string(options.starts.size()) + " start poses for " +
                     std::to_string(n) + " rovers");
  const RingSet rings = ringsOf(field.region());
  const Vec2 home = field.home();
  const double halfBand =
      std::max(0.5 * options.bandFraction * field.bounds().size().x(), 0.5 * field.zone().side);

  RelayLayout layout;
  layout.dropoffRovers = n == 1 ? 0 : (options.dropoffRovers > 0 ? options.dropoffRovers
                                                                  : std::max(1, (n + 1) / 3));
  layout.searchRovers = n - layout.dropoffRovers;
  // slabs: 0 west of the band, 1 the band, 2 east of it
  auto slabs = cutIntoSlabs(rings, Vec2(1.0, 0.0), {home.x() - halfBand, home.x() + halfBand});
  RingSet west;
  RingSet east;
  auto addRings = [](RingSet& to, const PolygonWithHoles& p) {
    const RingSet r = ringsOf(p);
    to.insert(to.end(), r.begin(), r.end());
  };
  for (const auto& p : slabs[0]) addRings(west, p);
  for (const auto& p : slabs[2]) addRings(east, p);
  for (const auto& p : slabs[1]) {  // band pieces cut off from home belong to a search side
    if (layout.band.outer.empty() && contains(p, home)) {
      layout.band = p;
      continue;
    }
    Vec2 mean(0.0, 0.0);
    for (const Vec2& v : p.outer) mean += v;
    addRings(mean.x() / static_cast<double>(p.outer.size()) < home.x() ? west : east, p);
  }
  const PartitionOptions stripOptions = [&] {
    PartitionOptions o;
    o.method = PartitionMethod::Strips;
    o.heading = 0.0;  // cuts along x: every search strip reaches the band
    return o;
  }();
  if (n == 1) {  // one rover searches everything and carries its own cubes home
    layout.searchParts = partitionRings(rings, 1, PartitionMethod::Strips, stripOptions, home);
  } else {
    const double aw = west.empty() ? 0.0 : partition_detail::totalSignedArea(west);
    const double ae = east.empty() ? 0.0 : partition_detail::totalSignedArea(east);
    const int s = layout.searchRovers;
    int nw = 0;
    if (aw > 0.0 && ae > 0.0 && s >= 2)
      nw = std::clamp(static_cast<int>(std::lround(s * aw / (aw + ae))), 1, s - 1);
    else if (aw > 0.0 && (ae <= 0.0 || s == 1))
      nw = s;
    const int ne = s - nw;
    if (s == 1 && aw > 0.0 && ae > 0.0) {  // a single search rover takes both sides
      RingSet both = west;
      both.insert(both.end(), east.begin(), east.end());
      layout.searchParts = partitionRings(both, 1, PartitionMethod::Strips, stripOptions, home);
    } else {
      if (nw > 0)
        layout.searchParts = partitionRings(west, nw, PartitionMethod::Strips, stripOptions, home);
      if (ne > 0) {
        auto eastParts = partitionRings(east, ne, PartitionMethod::Strips, stripOptions, home);
        for (auto& p : eastParts) layout.searchParts.push_back(std::move(p));
      }
    }
    layout.bandParts = splitBand(field, layout.band, layout.dropoffRovers);
  }
  for (std::size_t i = 0; i < layout.searchParts.size(); ++i) {
    layout.searchParts[i].index = static_cast<int>(i);
    layout.searchParts[i].rover = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < layout.bandParts.size(); ++i) {
    layout.bandParts[i].index = static_cast<int>(i);
    layout.bandParts[i].rover = layout.searchRovers + static_cast<int>(i);
  }
  if (!options.starts.empty()) {  // roles by least total travel over all parts
    std::vector<Part> all = layout.searchParts;
    all.insert(all.end(), layout.bandParts.begin(), layout.bandParts.end());
    assignRovers(all, options.starts);
    for (std::size_t i = 0; i < layout.searchParts.size(); ++i)
      layout.searchParts[i].rover = all[i].rover;
    for (std::size_t i = 0; i < layout.bandParts.size(); ++i)
      layout.bandParts[i].rover = all[layout.searchParts.size() + i].rover;
  }
  return layout;
}

}  // namespace swarmplan
