#include "VisibilityRouter.hpp"

#include <limits>
#include <queue>

namespace swarmplan::coverage {

void VisibilityRouter::collectNodes() {
  collected_ = true;
  // Interior lies left of every ring (outer CCW, holes CW): a right turn is a reflex vertex.
  auto addRing = [&](const Ring& ring) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& p = ring[(i + n - 1) % n];
      const Vec2& v = ring[i];
      const Vec2& q = ring[(i + 1) % n];
      if (cross(v - p, q - v) < 0.0) nodes_.push_back(v);
    }
  };
  for (const PolygonWithHoles& piece : region_.pieces()) {
    addRing(piece.outer);
    for (const Ring& hole : piece.holes) addRing(hole);
  }
  adjacency_.assign(nodes_.size(), {});
  expanded_.assign(nodes_.size(), false);
}

const std::vector<std::pair<int, double>>& VisibilityRouter::neighbours(std::size_t node) {
  if (!expanded_[node]) {
    expanded_[node] = true;
    for (std::size_t j = 0; j < nodes_.size(); ++j)
      if (j != node && region_.mayContainSegment(nodes_[node], nodes_[j]) &&
          region_.containsSegment(nodes_[node], nodes_[j]))
        adjacency_[node].emplace_back(static_cast<int>(j), (nodes_[node] - nodes_[j]).norm());
  }
  return adjacency_[node];
}

std::optional<std::vector<Vec2>> VisibilityRouter::route(const Vec2& a, const Vec2& b) {
  if (region_.containsSegment(a, b)) return std::vector<Vec2>{a, b};
  if (!region_.containsPoint(a) || !region_.containsPoint(b)) return std::nullopt;
  if (!collected_) collectNodes();
  const std::size_t n = nodes_.size();
  // A* over the nodes; index n stands for b. The heuristic (distance to b) is consistent.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(n + 1, inf);
  std::vector<int> parent(n + 1, -1);
  std::vector<bool> closed(n + 1, false);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto h = [&](std::size_t i) { return (nodes_[i] - b).norm(); };
  for (std::size_t i = 0; i < n; ++i)
    if (region_.mayContainSegment(a, nodes_[i]) && region_.containsSegment(a, nodes_[i])) {
      g[i] = (a - nodes_[i]).norm();
      open.emplace(g[i] + h(i), static_cast<int>(i));
    }
  while (!open.empty()) {
    const auto u = static_cast<std::size_t>(open.top().second);
    open.pop();
    if (closed[u]) continue;
    closed[u] = true;
    if (u == n) break;
    if (region_.containsSegment(nodes_[u], b)) {
      const double d = g[u] + h(u);
      if (d < g[n]) {
        g[n] = d;
        parent[n] = static_cast<int>(u);
        open.emplace(d, static_cast<int>(n));
      }
    }
    for (const auto& [v, w] : neighbours(u)) {
      const auto vv = static_cast<std::size_t>(v);
      if (!closed[vv] && g[u] + w < g[vv]) {
        g[vv] = g[u] + w;
        parent[vv] = static_cast<int>(u);
        open.emplace(g[vv] + h(vv), v);
      }
    }
  }
  if (!closed[n]) return std::nullopt;
  std::vector<Vec2> reversed{b};
  for (int v = parent[n]; v >= 0; v = parent[static_cast<std::size_t>(v)])
    reversed.push_back(nodes_[static_cast<std::size_t>(v)]);
  reversed.push_back(a);
  return std::vector<Vec2>(reversed.rbegin(), reversed.rend());
}

void appendPoint(std::vector<Vec2>& path, const Vec2& p) {
  if (path.empty() || (path.back() - p).squaredNorm() > 0.0) path.push_back(p);
}

void appendLink(std::vector<Vec2>& path, const Vec2& to, VisibilityRouter& primary,
                VisibilityRouter* fallback) {
  if (path.empty()) {
    path.push_back(to);
    return;
  }
  const Vec2 from = path.back();
  auto way = primary.route(from, to);
  if (!way && fallback) way = fallback->route(from, to);
  if (!way) way = std::vector<Vec2>{from, to};
  for (const Vec2& p : *way) appendPoint(path, p);
}

}  // namespace swarmplan::coverage
