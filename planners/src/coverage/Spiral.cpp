#include "Spiral.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

#include "CoverageRegion.hpp"
#include "VisibilityRouter.hpp"

namespace swarmplan::coverage {

namespace {

// A closing pass goes into a ring's corner only where the swath's round end leaves more than
// this share of swath^2 between a ring and its neighbour (interior angle up to about 91 deg;
// a right angle leaves 0.054).
constexpr double kCornerGapShare = 0.05;
// Neck probes look this much (share of half a swath) beyond where the inner ring lies, and a
// neck pass needs this many probes in a row without it (probes a quarter swath apart).
constexpr double kNeckProbeMargin = 0.05;
constexpr int kNeckMinProbes = 2;
// A wall pass goes to a sharp corner of the inset region lying farther than this (share of the
// swath) from the outermost ring: its swath then reaches that much farther into the corner.
constexpr double kWallPassMin = 0.1;

struct WallPass {
  std::size_t ring;  ///< 0: the outer ring, h + 1: hole h
  std::size_t edge;  ///< from vertex `edge` to the next
  double t;          ///< where along that edge, 0..1
  Vec2 corner;
};

struct Node {
  PolygonWithHoles polygon;
  std::vector<std::size_t> children;
  /// How far (m) the closing passes may go out of the ring at convex corners (towards the ring
  /// or wall outside it) and in at reflex corners (towards the next ring); 0: no pass.
  double outward = 0.0;
  double inward = 0.0;
  /// Neck passes: pieces of the ring half a swath deeper that no inner ring's swath reaches.
  std::vector<std::vector<Vec2>> necks = {};
  /// Wall passes of an outermost ring: from a point of one of its edges out to a corner of the
  /// inset region and back.
  std::vector<WallPass> wallPasses = {};
};

/// Adds to `out` the runs of `ring` (a ring of the level half a swath inside a node) along
/// which `inner` (the level a swath inside) is absent half a swath in: there the inner ring
/// pinched off (a neck between walls or holes whose width is not a multiple of the swath) and
/// only a pass along this ring reaches the sliver. Probed every `step` along each edge;
/// each run reaches one probe into the shadowed part on both sides.
void appendNeckRuns(const Ring& ring, const CoverageRegion& inner, double swath, double step,
                    std::vector<std::vector<Vec2>>& out) {
  struct Stop {
    Vec2 p;
    int kind;  // -1 a vertex, 0 a probe with the inner ring behind it, 1 a probe without
  };
  std::vector<Stop> stops;
  const std::size_t n = ring.size();
  const double depth = 0.5 * swath * (1.0 + kNeckProbeMargin);
  // Near a convex corner of interior angle t the inner ring's (mitred) corner lies farther in,
  // so probes within (w/2 + depth cos t) / sin t of it miss the inner ring though the corner
  // pass covers the gap: those probes do not count either way.
  std::vector<double> cornerZone(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d1 = (ring[i] - ring[(i + n - 1) % n]).normalized();
    const Vec2 d2 = (ring[(i + 1) % n] - ring[i]).normalized();
    if (cross(d1, d2) <= 0.0) continue;  // reflex or straight: the inner ring is behind
    const double sinT = std::abs(cross(d1, d2)), cosT = -d1.dot(d2);
    cornerZone[i] = sinT > 1e-9 ? std::max(0.0, (0.5 * swath + depth * cosT) / sinT)
                                : std::numeric_limits<double>::infinity();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % n];
    stops.push_back({a, -1});
    const double length = (b - a).norm();
    if (length <= 0.0) continue;
    const Vec2 inwards = Vec2(-(b - a).y(), (b - a).x()) / length;  // region on the left
    const int probes = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 0; k < probes; ++k) {
      const double along = (k + 0.5) / probes * length;
      const Vec2 p = a + along / length * (b - a);
      if (along < cornerZone[i] || length - along < cornerZone[(i + 1) % n])
        stops.push_back({p, -1});
      else
        stops.push_back({p, inner.containsPoint(p + depth * inwards) ? 0 : 1});
    }
  }
  const auto shadowed =
      std::find_if(stops.begin(), stops.end(), [](const Stop& s) { return s.kind == 0; });
  if (shadowed == stops.end()) {  // the inner ring is nowhere behind: the whole ring
    std::vector<Vec2> whole(ring.begin(), ring.end());
    whole.push_back(ring.front());
    out.push_back(std::move(whole));
    return;
  }
  std::rotate(stops.begin(), shadowed, stops.end());
  stops.push_back(stops.front());
  std::vector<Vec2> run;
  int open = 0;  // probes without the inner ring in the current run
  Vec2 lastShadowed = stops.front().p;
  for (const Stop& s : stops) {
    if (s.kind == 0) {
      if (open >= kNeckMinProbes) {
        run.push_back(s.p);
        out.push_back(std::move(run));
      }
      run.clear();
      open = 0;
      lastShadowed = s.p;
    } else if (s.kind == 1) {
      if (open++ == 0) run.push_back(lastShadowed);
      run.push_back(s.p);
    } else if (open > 0) {
      run.push_back(s.p);
    }
  }
}

/// True when a corner of interior angle 2a leaves a gap worth a closing pass between a ring
/// half a swath in and its neighbour's mitre: (w/2)^2 (cot a - (pi/2 - a)) of it.
bool sharpCorner(const Vec2& prev, const Vec2& v, const Vec2& next) {
  const Vec2 d1 = (v - prev).normalized(), d2 = (next - v).normalized();
  const double a = 0.5 * (kPi - std::acos(std::clamp(d1.dot(d2), -1.0, 1.0)));
  return 0.25 * (1.0 / std::tan(a) - (0.5 * kPi - a)) >= kCornerGapShare;
}

/// The mitre point of ring vertex `v` (neighbours `prev`, `next`; region on the left) at `h`
/// outside (h > 0) or inside (h < 0) its edges, if its corner leaves a gap worth a pass: the
/// corner the neighbouring ring's (mitred) coverage reaches and the swath's round end does not.
std::optional<Vec2> cornerPoint(const Vec2& prev, const Vec2& v, const Vec2& next, double h) {
  const Vec2 d1 = (v - prev).normalized(), d2 = (next - v).normalized();
  const double turn = cross(d1, d2);  // > 0: convex corner of the region
  if (h == 0.0 || (turn > 0.0) != (h > 0.0)) return std::nullopt;
  const Vec2 n1(d1.y(), -d1.x()), n2(d2.y(), -d2.x());  // outward normals
  const double denominator = 1.0 + n1.dot(n2);
  if (denominator < 1e-6) return std::nullopt;  // a spike: no mitre
  if (!sharpCorner(prev, v, next)) return std::nullopt;
  return v + h * (n1 + n2) / denominator;
}

std::size_t nearestVertex(const Ring& ring, const Vec2& p) {
  std::size_t best = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const double d = (ring[i] - p).squaredNorm();
    if (d < bestDistance) {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

double distanceToRing(const Ring& ring, const Vec2& p) {
  return (ring[nearestVertex(ring, p)] - p).norm();
}

class SpiralBuilder {
 public:
  SpiralBuilder(const InsetSkeleton& skeleton, double insetDistance, double swath,
                const CoverageRegion& region, VisibilityRouter& router, VisibilityRouter& transit)
      : skeleton_(skeleton),
        inset_(insetDistance),
        swath_(swath),
        // The first ring's swath reaches the wall when the inset allows (as the lawnmower's
        // end passes do): depth max(inset, w/2), then a swath apart.
        firstDepth_(std::max(insetDistance, 0.5 * swath)),
        region_(region),
        router_(router),
        transit_(transit) {}

  /// The part's offset at depth firstDepth + (halfSteps - 1) w/2, computed once.
  const std::vector<PolygonWithHoles>& level(int halfSteps) {
    auto it = levels_.find(halfSteps);
    if (it == levels_.end())
      it =
          levels_.emplace(halfSteps, skeleton_.offset(firstDepth_ + 0.5 * swath_ * (halfSteps - 1)))
              .first;
    return it->second;
  }

  /// Components of a level inside `parent`, each expanded unless `final`.
  std::vector<std::size_t> childrenOf(const PolygonWithHoles& parent, int halfSteps, bool final) {
    std::vector<std::size_t> out;
    for (const PolygonWithHoles& p : level(halfSteps)) {
      if (!contains(parent, p.outer.front())) continue;
      out.push_back(nodes_.size());
      nodes_.push_back({p, {}});
      if (!final) expand(out.back(), halfSteps);
    }
    return out;
  }

  /// Builds the subtree of node `index` sitting `halfSteps` half swaths deep.
  void expand(std::size_t index, int halfSteps) {
    const PolygonWithHoles parent = nodes_[index].polygon;
    std::vector<std::size_t> children = childrenOf(parent, halfSteps + 2, false);
    // A swath apart, the rings' round corners leave gaps that closing passes reach: half a
    // swath out of the inner ring, half a swath in from this one.
    double gap = 0.5 * swath_;
    // No room for a full step: one last ring half a swath deeper covers the core (and overlaps
    // this one: no gap).
    if (children.empty()) {
      children = childrenOf(parent, halfSteps + 1, true);
      gap = 0.0;
    }
    if (!children.empty()) nodes_[index].inward = gap;
    for (std::size_t c : children) nodes_[c].outward = gap;
    nodes_[index].children = std::move(children);
    if (gap > 0.0) nodes_[index].necks = neckPasses(parent, halfSteps);
  }

  /// The neck passes of a node `halfSteps` deep with inner rings a swath deeper.
  std::vector<std::vector<Vec2>> neckPasses(const PolygonWithHoles& parent, int halfSteps) {
    auto it = innerRegions_.find(halfSteps + 2);
    if (it == innerRegions_.end())
      it = innerRegions_
               .emplace(halfSteps + 2, CoverageRegion(level(halfSteps + 2), region_.tolerance()))
               .first;
    std::vector<std::vector<Vec2>> out;
    for (const PolygonWithHoles& half : level(halfSteps + 1)) {
      if (!contains(parent, half.outer.front())) continue;
      appendNeckRuns(half.outer, it->second, swath_, 0.25 * swath_, out);
      for (const Ring& h : half.holes) appendNeckRuns(h, it->second, swath_, 0.25 * swath_, out);
    }
    return out;
  }

  /// Each neck pass once, nearest end first, after the node's rings.
  void visitNecks(std::vector<std::vector<Vec2>> necks, std::vector<Vec2>& path, Vec2 position) {
    while (!necks.empty()) {
      auto distance = [&](const std::vector<Vec2>& run) {
        return std::min((run.front() - position).norm(), (run.back() - position).norm());
      };
      auto next = std::min_element(necks.begin(), necks.end(), [&](const auto& a, const auto& b) {
        return distance(a) < distance(b);
      });
      std::vector<Vec2> run = std::move(*next);
      necks.erase(next);
      if ((run.back() - position).norm() < (run.front() - position).norm())
        std::reverse(run.begin(), run.end());
      appendLink(path, run.front(), router_, &transit_);
      for (const Vec2& p : run) appendPoint(path, p);
      position = path.back();
    }
  }

  std::vector<std::size_t> roots(const std::vector<PolygonWithHoles>& inset) {
    std::vector<std::size_t> out;
    for (const PolygonWithHoles& piece : inset) {
      nodes_.push_back({piece, {}});
      const std::size_t pieceNode = nodes_.size() - 1;
      if (firstDepth_ <= inset_) {  // an inset of half a swath or more: the first ring is the
        expand(pieceNode, 1);       // piece's own boundary (the farthest the rover may go)
        out.push_back(pieceNode);
        continue;
      }
      std::vector<std::size_t> first = childrenOf(piece, 1, false);
      if (first.empty()) {
        out.push_back(pieceNode);  // too thin for a ring: follow its own boundary
      } else {
        addWallPasses(piece, first);
        out.insert(out.end(), first.begin(), first.end());
      }
    }
    return out;
  }

  /// The sharp convex corners of an inset piece away from its outermost rings `first` (mitred
  /// rings cut them; where a ring skipped a notch they are its tips) get a pass from the nearest
  /// point of those rings, straight inside the piece: the farthest the rover may go.
  void addWallPasses(const PolygonWithHoles& piece, const std::vector<std::size_t>& first) {
    std::vector<const Ring*> walls{&piece.outer};
    for (const Ring& h : piece.holes) walls.push_back(&h);
    for (const Ring* wall : walls) {
      const std::size_t n = wall->size();
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2& prev = (*wall)[(i + n - 1) % n];
        const Vec2& c = (*wall)[i];
        const Vec2& next = (*wall)[(i + 1) % n];
        if (cross(c - prev, next - c) <= 0.0 || !sharpCorner(prev, c, next)) continue;
        double best = std::numeric_limits<double>::infinity();
        WallPass pass{0, 0, 0.0, c};
        std::size_t owner = 0;
        for (std::size_t f : first) {
          const PolygonWithHoles& polygon = nodes_[f].polygon;
          for (std::size_t r = 0; r <= polygon.holes.size(); ++r) {
            const Ring& ring = r == 0 ? polygon.outer : polygon.holes[r - 1];
            for (std::size_t e = 0; e < ring.size(); ++e) {
              const Vec2& a = ring[e];
              const Vec2 ab = ring[(e + 1) % ring.size()] - a;
              const double t = std::clamp(
                  ab.squaredNorm() > 0.0 ? (c - a).dot(ab) / ab.squaredNorm() : 0.0, 0.0, 1.0);
              const double d = (a + t * ab - c).norm();
              if (d < best) {
                best = d;
                pass = {r, e, t, c};
                owner = f;
              }
            }
          }
        }
        if (best <= kWallPassMin * swath_) continue;  // the ring's swath reaches as far
        const Ring& ring = pass.ring == 0 ? nodes_[owner].polygon.outer
                                          : nodes_[owner].polygon.holes[pass.ring - 1];
        const Vec2 from =
            ring[pass.edge] + pass.t * (ring[(pass.edge + 1) % ring.size()] - ring[pass.edge]);
        if (region_.containsSegment(from, c)) nodes_[owner].wallPasses.push_back(pass);
      }
    }
    for (std::size_t f : first)
      std::sort(nodes_[f].wallPasses.begin(), nodes_[f].wallPasses.end(),
                [](const WallPass& a, const WallPass& b) {
                  return std::tie(a.ring, a.edge, a.t) < std::tie(b.ring, b.edge, b.t);
                });
  }

  /// Once round ring `ringIndex` of `node` (0 outer, h + 1 hole h) from its vertex nearest
  /// `position`, with a closing pass (there and back) into every corner whose gap is worth it,
  /// as far as it stays inside the inset region.
  void visitRing(const Node& node, std::size_t ringIndex, std::vector<Vec2>& path,
                 const Vec2& position) {
    const Ring& ring = ringIndex == 0 ? node.polygon.outer : node.polygon.holes[ringIndex - 1];
    const std::size_t n = ring.size();
    const std::size_t k = nearestVertex(ring, position);
    appendLink(path, ring[k], router_, &transit_);
    for (std::size_t t = 1; t <= n; ++t) {
      const std::size_t e = (k + t - 1) % n;  // the edge from ring[e] to ring[i]
      const std::size_t i = (k + t) % n;
      for (const WallPass& pass : node.wallPasses) {
        if (pass.ring != ringIndex || pass.edge != e) continue;
        const Vec2 from = ring[e] + pass.t * (ring[i] - ring[e]);
        appendPoint(path, from);
        appendPoint(path, pass.corner);
        appendPoint(path, from);
      }
      const Vec2& v = ring[i];
      appendPoint(path, v);
      for (double h : {node.outward, -node.inward}) {
        const std::optional<Vec2> corner =
            cornerPoint(ring[(i + n - 1) % n], v, ring[(i + 1) % n], h);
        if (!corner) continue;
        // Where the skeleton has an event nearby the mitre may fall outside: shorten the pass.
        Vec2 end = *corner;
        for (int tries = 0; tries < 4 && !region_.containsSegment(v, end); ++tries)
          end = v + 0.5 * (end - v);
        if (!region_.containsSegment(v, end)) continue;
        appendPoint(path, end);
        appendPoint(path, v);
      }
    }
  }

  /// Greedy nearest order over a set of nodes, depth-first.
  void visitAll(std::vector<std::size_t> pending, std::vector<Vec2>& path, Vec2 position) {
    while (!pending.empty()) {
      auto next =
          std::min_element(pending.begin(), pending.end(), [&](std::size_t a, std::size_t b) {
            return distanceToRing(nodes_[a].polygon.outer, position) <
                   distanceToRing(nodes_[b].polygon.outer, position);
          });
      const std::size_t index = *next;
      pending.erase(next);
      const PolygonWithHoles& polygon = nodes_[index].polygon;
      visitRing(nodes_[index], 0, path, position);
      position = path.back();
      std::vector<std::size_t> holes;
      for (std::size_t h = 0; h < polygon.holes.size(); ++h) holes.push_back(h);
      while (!holes.empty()) {
        auto h = std::min_element(holes.begin(), holes.end(), [&](std::size_t a, std::size_t b) {
          return distanceToRing(polygon.holes[a], position) <
                 distanceToRing(polygon.holes[b], position);
        });
        visitRing(nodes_[index], *h + 1, path, position);
        position = path.back();
        holes.erase(h);
      }
      visitNecks(nodes_[index].necks, path, position);
      position = path.back();
      visitAll(nodes_[index].children, path, position);
      position = path.back();
    }
  }

 private:
  const InsetSkeleton& skeleton_;
  double inset_;
  double swath_;
  double firstDepth_;
  const CoverageRegion& region_;
  VisibilityRouter& router_;
  VisibilityRouter& transit_;
  std::vector<Node> nodes_;
  std::map<int, std::vector<PolygonWithHoles>> levels_;
  std::map<int, CoverageRegion> innerRegions_;
};

}  // namespace

std::vector<Vec2> planSpiral(const InsetSkeleton& skeleton, double insetDistance,
                             const std::vector<PolygonWithHoles>& inset,
                             const std::vector<PolygonWithHoles>& transit, double swathWidth,
                             std::optional<Vec2> start, double tolerance, bool outward) {
  const CoverageRegion insetRegion(inset, tolerance);
  const CoverageRegion transitRegion(transit, tolerance);
  if (insetRegion.empty()) return {};
  VisibilityRouter router(insetRegion);
  VisibilityRouter transitRouter(transitRegion);
  SpiralBuilder builder(skeleton, insetDistance, swathWidth, insetRegion, router, transitRouter);
  std::vector<Vec2> path;
  const Vec2 position = start ? *start : insetRegion.box().min;
  builder.visitAll(builder.roots(inset), path, position);
  if (outward) std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace swarmplan::coverage
