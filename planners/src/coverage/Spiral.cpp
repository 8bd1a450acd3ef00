#include "Spiral.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "CoverageRegion.hpp"
#include "VisibilityRouter.hpp"

namespace swarmplan::coverage {

namespace {

struct Node {
  PolygonWithHoles polygon;
  std::vector<std::size_t> children;
};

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
                VisibilityRouter& router, VisibilityRouter& transit)
      : skeleton_(skeleton),
        inset_(insetDistance),
        swath_(swath),
        router_(router),
        transit_(transit) {}

  /// The part's offset at `halfSteps` half swaths inside the inset region, computed once.
  const std::vector<PolygonWithHoles>& level(int halfSteps) {
    auto it = levels_.find(halfSteps);
    if (it == levels_.end())
      it = levels_.emplace(halfSteps, skeleton_.offset(inset_ + 0.5 * swath_ * halfSteps)).first;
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
    // No room for a full step: one last ring half a swath deeper covers the core.
    if (children.empty()) children = childrenOf(parent, halfSteps + 1, true);
    nodes_[index].children = std::move(children);
  }

  std::vector<std::size_t> roots(const std::vector<PolygonWithHoles>& inset) {
    std::vector<std::size_t> out;
    for (const PolygonWithHoles& piece : inset) {
      nodes_.push_back({piece, {}});
      const std::size_t pieceNode = nodes_.size() - 1;
      std::vector<std::size_t> first = childrenOf(piece, 1, false);
      if (first.empty()) {
        out.push_back(pieceNode);  // too thin for a ring: follow its own boundary
      } else {
        out.insert(out.end(), first.begin(), first.end());
      }
    }
    return out;
  }

  void visitRing(const Ring& ring, std::vector<Vec2>& path, const Vec2& position) {
    const std::size_t k = nearestVertex(ring, position);
    appendLink(path, ring[k], router_, &transit_);
    for (std::size_t t = 1; t <= ring.size(); ++t) appendPoint(path, ring[(k + t) % ring.size()]);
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
      visitRing(polygon.outer, path, position);
      position = path.back();
      std::vector<const Ring*> holes;
      for (const Ring& h : polygon.holes) holes.push_back(&h);
      while (!holes.empty()) {
        auto h = std::min_element(holes.begin(), holes.end(), [&](const Ring* a, const Ring* b) {
          return distanceToRing(*a, position) < distanceToRing(*b, position);
        });
        visitRing(**h, path, position);
        position = path.back();
        holes.erase(h);
      }
      visitAll(nodes_[index].children, path, position);
      position = path.back();
    }
  }

 private:
  const InsetSkeleton& skeleton_;
  double inset_;
  double swath_;
  VisibilityRouter& router_;
  VisibilityRouter& transit_;
  std::vector<Node> nodes_;
  std::map<int, std::vector<PolygonWithHoles>> levels_;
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
  SpiralBuilder builder(skeleton, insetDistance, swathWidth, router, transitRouter);
  std::vector<Vec2> path;
  const Vec2 position = start ? *start : insetRegion.box().min;
  builder.visitAll(builder.roots(inset), path, position);
  if (outward) std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace swarmplan::coverage
