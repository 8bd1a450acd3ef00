// The exact cut of a region into parts, on CGAL (Epeck). The one-dimensional cut positions
// come from PartitionCuts.cpp (doubles); here the region is cut exactly: one arrangement of the
// region's edges and all cut segments (or grid lines, for `balanced`), faces labelled by
// propagation from the unbounded face (inside/outside, exact) and by the side of the cuts
// (exact orientation for strips), and each part's boundary walked out of the arrangement. So
// no Boolean operation per part (docs/PARTITION.md). The certificate and what is left after
// sweeping are PartitionCertificate.cpp's.
#include "PartitionCgal.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "PartitionCuts.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::partition_detail {

namespace {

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
      do visit(c, inside);
      while (++c != start);
    }
    for (auto inner = f->inner_ccbs_begin(); inner != f->inner_ccbs_end(); ++inner) {
      auto c = *inner;
      const auto start = c;
      do visit(c, inside);
      while (++c != start);
    }
  }
}

template <typename Fn>
void forEachBoundaryHalfedge(Face f, Fn&& fn) {
  if (f->has_outer_ccb()) {
    auto c = f->outer_ccb();
    const auto start = c;
    do fn(Halfedge(c));
    while (++c != start);
  }
  for (auto inner = f->inner_ccbs_begin(); inner != f->inner_ccbs_end(); ++inner) {
    auto c = *inner;
    const auto start = c;
    do fn(Halfedge(c));
    while (++c != start);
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
    for (const Cycle& c : cycles[l])
      (CGAL::is_positive(c.twiceArea) ? outers : holes).push_back(&c);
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

}  // namespace

// Slab k (k = 0..cuts.size()) is normal . p in [cuts[k-1], cuts[k]].
std::vector<std::vector<PolygonWithHoles>> cutIntoSlabs(const RingSet& rings, const Vec2& normal,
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
std::vector<std::vector<PolygonWithHoles>> cutIntoWedges(const RingSet& rings, const Vec2& centre,
                                                         double start,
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
      wedge =
          static_cast<int>(std::upper_bound(sweeps.begin(), sweeps.end(), psi) - sweeps.begin());
    }
    f->set_data(wedge);
  }
  return assemble(ca.arr, n);
}

// `balanced`: grid cells clipped exactly to the region, grown and rebalanced as a graph.
std::vector<std::vector<PolygonWithHoles>> balancedParts(const RingSet& rings, int n, double swath,
                                                         const Vec2& home) {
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
      do ring->push_back(toVec(circ->source()->point()));
      while (++circ != start);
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

// The three methods on any set of rings.
std::vector<Part> partitionRings(const RingSet& rings, int n, PartitionMethod method,
                                 const PartitionOptions& options, const Vec2& home) {
  std::vector<std::vector<PolygonWithHoles>> pieces;
  switch (method) {
    case PartitionMethod::Strips: {
      const double heading = options.heading ? *options.heading
                                             : partition_detail::fewestTurnsHeading(
                                                   rings, n, options.swathWidth, kHeadingSteps);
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

}  // namespace swarmplan::partition_detail
