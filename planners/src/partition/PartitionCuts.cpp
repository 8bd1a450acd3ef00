#include "PartitionCuts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

namespace swarmplan::partition_detail {

namespace {

constexpr double kTwoPi = 2.0 * kPi;

// Shoelace contribution -int v du of the part of edge (ua, va) -> (ub, vb) with u < c.
double belowContribution(double ua, double va, double ub, double vb, double c) {
  const bool aIn = ua < c;
  const bool bIn = ub < c;
  if (aIn && bIn) return -0.5 * (va + vb) * (ub - ua);
  if (!aIn && !bIn) return 0.0;
  const double t = (c - ua) / (ub - ua);
  const double vc = va + t * (vb - va);
  if (aIn) return -0.5 * (va + vc) * (c - ua);
  return -0.5 * (vc + vb) * (ub - c);
}

}  // namespace

double totalSignedArea(const RingSet& rings) {
  double total = 0.0;
  for (const Ring& r : rings) total += signedArea(r);
  return total;
}

Vec2 stripNormal(double heading) {
  return {-std::sin(heading), std::cos(heading)};
}

double areaBelow(const RingSet& rings, const Vec2& normal, double c) {
  const Vec2 tangent(-normal.y(), normal.x());
  double a = 0.0;
  for (const Ring& ring : rings) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Vec2& p = ring[j];
      const Vec2& q = ring[i];
      a += belowContribution(normal.dot(p), tangent.dot(p), normal.dot(q), tangent.dot(q), c);
    }
  }
  return a;
}

Extent projectionExtent(const RingSet& rings, const Vec2& normal) {
  Extent e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Ring& ring : rings)
    for (const Vec2& p : ring) {
      const double u = normal.dot(p);
      e.min = std::min(e.min, u);
      e.max = std::max(e.max, u);
    }
  return e;
}

std::vector<double> equalAreaCuts(const RingSet& rings, const Vec2& normal, int n, bool polish) {
  std::vector<double> cuts;
  if (n <= 1) return cuts;
  const double total = totalSignedArea(rings);
  std::vector<double> breaks;
  for (const Ring& ring : rings)
    for (const Vec2& p : ring) breaks.push_back(normal.dot(p));
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  const std::size_t m = breaks.size() - 1;  // intervals
  // A at the breakpoints, evaluated on demand (bisection touches O(n log m) of them).
  std::vector<double> cache(breaks.size(), std::numeric_limits<double>::quiet_NaN());
  cache.front() = 0.0;
  cache.back() = total;
  auto areaAt = [&](std::size_t i) {
    if (std::isnan(cache[i])) cache[i] = areaBelow(rings, normal, breaks[i]);
    return cache[i];
  };
  cuts.reserve(static_cast<std::size_t>(n - 1));
  std::size_t lo = 0;
  for (int k = 1; k < n; ++k) {
    const double target = total * static_cast<double>(k) / static_cast<double>(n);
    // Largest i in [lo, m) with A(b_i) <= target.
    std::size_t a = lo;
    std::size_t b = m;
    while (b - a > 1) {
      const std::size_t mid = a + (b - a) / 2;
      if (areaAt(mid) <= target)
        a = mid;
      else
        b = mid;
    }
    lo = a;
    const double left = breaks[a];
    const double right = breaks[a + 1];
    const double width = right - left;
    const double a0 = areaAt(a);
    const double a1 = areaAt(a + 1);
    const double am = areaBelow(rings, normal, 0.5 * (left + right));
    // A(left + s * width) = a0 + B s + C s^2 on this interval (exact interpolation).
    const double qc = 2.0 * (a1 + a0 - 2.0 * am);
    const double qb = a1 - a0 - qc;
    const double rhs = target - a0;
    double s = 0.0;
    if (a1 - a0 > 0.0) {
      const double disc = std::max(0.0, qb * qb + 4.0 * qc * rhs);
      const double denom = qb + std::sqrt(disc);
      s = denom > 0.0 ? 2.0 * rhs / denom : rhs / (a1 - a0);
    }
    s = std::clamp(s, 0.0, 1.0);
    double c = left + s * width;
    if (polish && width > 0.0) {
      for (int it = 0; it < 3; ++it) {
        const double f = areaBelow(rings, normal, c) - target;
        if (std::abs(f) <= 1e-15 * std::abs(total)) break;
        const double sc = (c - left) / width;
        const double slope = (qb + 2.0 * qc * sc) / width;  // cross-section length at c
        if (!(slope > 0.0)) break;
        const double next = std::clamp(c - f / slope, left, right);
        if (next == c) break;
        c = next;
      }
    }
    cuts.push_back(c);
  }
  return cuts;
}

long estimatedTurns(const RingSet& rings, double heading, int n, double swath) {
  const Vec2 normal = stripNormal(heading);
  const Extent e = projectionExtent(rings, normal);
  std::vector<double> edges{e.min};
  for (double c : equalAreaCuts(rings, normal, n, false)) edges.push_back(c);
  edges.push_back(e.max);
  long turns = 0;
  for (std::size_t i = 1; i < edges.size(); ++i)
    turns += std::max(1L, static_cast<long>(std::ceil((edges[i] - edges[i - 1]) / swath - 1e-9)));
  return turns;
}

double fewestTurnsHeading(const RingSet& rings, int n, double swath, int steps) {
  std::vector<double> candidates;
  for (int i = 0; i < steps; ++i) candidates.push_back(kPi * i / steps);
  for (const Ring& ring : rings) {
    if (signedArea(ring) <= 0.0) continue;  // holes do not set the wall directions
    const std::size_t m = ring.size();
    for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
      const Vec2 d = ring[i] - ring[j];
      double h = std::atan2(d.y(), d.x());
      h = std::fmod(h + kTwoPi, kPi);
      if (h >= kPi) h -= kPi;
      candidates.push_back(h);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end(),
                               [](double a, double b) { return b - a < 1e-12; }),
                   candidates.end());
  double best = candidates.front();
  long bestTurns = std::numeric_limits<long>::max();
  for (double h : candidates) {
    const long t = estimatedTurns(rings, h, n, swath);
    if (t < bestTurns) {
      bestTurns = t;
      best = h;
    }
  }
  return best;
}

namespace {

// One edge seen from the centre: relative endpoints, start angle relative to the wedge start
// (in [0, 2 pi)) and the signed angle it subtends (|delta| < pi).
struct FanEdge {
  Vec2 a;
  Vec2 b;
  double alpha;
  double delta;
};

std::vector<FanEdge> fanEdges(const RingSet& rings, const Vec2& centre, double start) {
  std::vector<FanEdge> edges;
  for (const Ring& ring : rings) {
    const std::size_t m = ring.size();
    for (std::size_t i = 0, j = m - 1; i < m; j = i++) {
      const Vec2 a = ring[j] - centre;
      const Vec2 b = ring[i] - centre;
      const double delta = std::atan2(cross(a, b), a.dot(b));
      if (delta == 0.0) continue;  // radial edge: no area in any wedge
      double alpha = std::fmod(std::atan2(a.y(), a.x()) - start, kTwoPi);
      if (alpha < 0.0) alpha += kTwoPi;
      edges.push_back({a, b, alpha, delta});
    }
  }
  return edges;
}

// Point of the edge's line at relative angle psi (from the wedge start).
Vec2 pointAtAngle(const FanEdge& e, double start, double psi) {
  const Vec2 d(std::cos(start + psi), std::sin(start + psi));
  const Vec2 ab = e.b - e.a;
  const double s = -cross(d, e.a) / cross(d, ab);
  return e.a + std::clamp(s, 0.0, 1.0) * ab;
}

double fanArea(const std::vector<FanEdge>& edges, double start, double sweep) {
  double total = 0.0;
  for (const FanEdge& e : edges) {
    const double lo = std::min(e.alpha, e.alpha + e.delta);
    const double hi = std::max(e.alpha, e.alpha + e.delta);
    const Vec2& atLo = e.delta > 0.0 ? e.a : e.b;
    const Vec2& atHi = e.delta > 0.0 ? e.b : e.a;
    for (int k = -1; k <= 1; ++k) {
      const double wlo = kTwoPi * k;
      const double whi = wlo + sweep;
      const double olo = std::max(lo, wlo);
      const double ohi = std::min(hi, whi);
      if (!(ohi > olo)) continue;
      const Vec2 p = olo == lo ? atLo : pointAtAngle(e, start, olo);
      const Vec2 q = ohi == hi ? atHi : pointAtAngle(e, start, ohi);
      total += e.delta > 0.0 ? 0.5 * cross(p, q) : 0.5 * cross(q, p);
    }
  }
  return total;
}

// dA/dsweep at `sweep`: half the signed squared radius of every crossing of the ray.
double fanDensity(const std::vector<FanEdge>& edges, double start, double sweep) {
  double total = 0.0;
  for (const FanEdge& e : edges) {
    const double lo = std::min(e.alpha, e.alpha + e.delta);
    const double hi = std::max(e.alpha, e.alpha + e.delta);
    for (int k = -1; k <= 1; ++k) {
      const double psi = sweep + kTwoPi * k;
      if (psi < lo || psi > hi) continue;
      const Vec2 p = pointAtAngle(e, start, sweep);
      total += (e.delta > 0.0 ? 0.5 : -0.5) * p.squaredNorm();
    }
  }
  return total;
}

}  // namespace

double wedgeArea(const RingSet& rings, const Vec2& centre, double start, double sweep) {
  return fanArea(fanEdges(rings, centre, start), start, sweep);
}

std::vector<double> equalAreaSweeps(const RingSet& rings, const Vec2& centre, double start, int n) {
  std::vector<double> sweeps;
  if (n <= 1) return sweeps;
  const std::vector<FanEdge> edges = fanEdges(rings, centre, start);
  const double total = totalSignedArea(rings);
  const double tolerance = 1e-13 * std::abs(total);
  double previous = 0.0;
  double previousArea = 0.0;
  for (int k = 1; k < n; ++k) {
    const double target = total * static_cast<double>(k) / static_cast<double>(n);
    double lo = previous;
    double hi = kTwoPi;
    double s = lo + (hi - lo) * (target - previousArea) / (total - previousArea);
    double f = 0.0;
    for (int it = 0; it < 200; ++it) {
      f = fanArea(edges, start, s) - target;
      if (std::abs(f) <= tolerance) break;
      if (f < 0.0)
        lo = s;
      else
        hi = s;
      if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * kTwoPi) break;
      const double d = fanDensity(edges, start, s);
      const double newton = d > 0.0 ? s - f / d : lo - 1.0;
      s = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
    }
    sweeps.push_back(s);
    previous = s;
    previousArea = f + target;
  }
  return sweeps;
}

double cellWork(const CellGraph& graph, const std::vector<int>& cells, double swath) {
  double a = 0.0;
  double t = std::numeric_limits<double>::infinity();
  for (int c : cells) {
    a += graph.area[static_cast<std::size_t>(c)];
    t = std::min(t, graph.travel[static_cast<std::size_t>(c)]);
  }
  return cells.empty() ? 0.0 : a / swath + 2.0 * t;
}

namespace {

struct PartState {
  std::vector<int> members;
  double area = 0.0;
  Vec2 weighted{0.0, 0.0};  // sum of area x centroid
  double minTravel = std::numeric_limits<double>::infinity();
};

class Balancer {
 public:
  Balancer(const CellGraph& g, int n, double swath)
      : g_(g),
        n_(n),
        swath_(swath),
        label_(g.area.size(), -1),
        position_(g.area.size(), 0),
        parts_(static_cast<std::size_t>(n)) {}

  BalanceResult run() {
    const std::vector<std::vector<int>> components = findComponents();
    std::vector<int> seeds = placeSeeds(components);
    grow(seeds);
    for (const auto& comp : components)  // components without a seed: the lightest part
      if (label_[static_cast<std::size_t>(comp.front())] < 0) {
        const int p = lightestPart();
        for (int c : comp) add(c, p);
      }
    BalanceResult result;
    result.moves = rebalance();
    result.label = label_;
    return result;
  }

 private:
  double work(const PartState& p) const {
    return p.members.empty() ? 0.0 : p.area / swath_ + 2.0 * p.minTravel;
  }
  double work(int p) const { return work(parts_[static_cast<std::size_t>(p)]); }

  int lightestPart() const {
    int best = 0;
    for (int p = 1; p < n_; ++p)
      if (work(p) < work(best)) best = p;
    return best;
  }

  void add(int cell, int p) {
    const auto c = static_cast<std::size_t>(cell);
    PartState& s = parts_[static_cast<std::size_t>(p)];
    label_[c] = p;
    position_[c] = static_cast<int>(s.members.size());
    s.members.push_back(cell);
    s.area += g_.area[c];
    s.weighted += g_.area[c] * g_.centroid[c];
    s.minTravel = std::min(s.minTravel, g_.travel[c]);
  }

  void remove(int cell) {
    const auto c = static_cast<std::size_t>(cell);
    PartState& s = parts_[static_cast<std::size_t>(label_[c])];
    const int last = s.members.back();
    s.members[static_cast<std::size_t>(position_[c])] = last;
    position_[static_cast<std::size_t>(last)] = position_[c];
    s.members.pop_back();
    s.area -= g_.area[c];
    s.weighted -= g_.area[c] * g_.centroid[c];
    s.minTravel = std::numeric_limits<double>::infinity();
    for (int m : s.members)
      s.minTravel = std::min(s.minTravel, g_.travel[static_cast<std::size_t>(m)]);
    label_[c] = -1;
  }

  double edgeLength(int a, int b) const {
    return (g_.centroid[static_cast<std::size_t>(a)] - g_.centroid[static_cast<std::size_t>(b)])
        .norm();
  }

  std::vector<std::vector<int>> findComponents() const {
    std::vector<std::vector<int>> comps;
    std::vector<char> seen(g_.area.size(), 0);
    for (std::size_t s = 0; s < g_.area.size(); ++s) {
      if (seen[s]) continue;
      std::vector<int> comp{static_cast<int>(s)};
      seen[s] = 1;
      for (std::size_t i = 0; i < comp.size(); ++i)
        for (int nb : g_.neighbours[static_cast<std::size_t>(comp[i])])
          if (!seen[static_cast<std::size_t>(nb)]) {
            seen[static_cast<std::size_t>(nb)] = 1;
            comp.push_back(nb);
          }
      comps.push_back(std::move(comp));
    }
    return comps;
  }

  // Seeds per component in proportion to area (each seeded component gets at least one; the
  // next seed goes where the area per seed is largest), then farthest-point sampling.
  std::vector<int> placeSeeds(const std::vector<std::vector<int>>& comps) const {
    std::vector<double> compArea(comps.size(), 0.0);
    for (std::size_t c = 0; c < comps.size(); ++c)
      for (int cell : comps[c]) compArea[c] += g_.area[static_cast<std::size_t>(cell)];
    std::vector<std::size_t> order(comps.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return compArea[a] > compArea[b]; });
    std::vector<int> count(comps.size(), 0);
    int left = n_;
    for (std::size_t c : order)
      if (left > 0) {
        count[c] = 1;
        --left;
      }
    while (left > 0) {
      std::size_t best = comps.size();
      double bestShare = -1.0;
      for (std::size_t c : order) {
        if (count[c] == 0 || count[c] >= static_cast<int>(comps[c].size())) continue;
        const double share = compArea[c] / count[c];
        if (share > bestShare) {
          bestShare = share;
          best = c;
        }
      }
      if (best == comps.size()) break;  // more parts than cells: caller prevents this
      ++count[best];
      --left;
    }
    std::vector<int> seeds;
    std::vector<double> dist(g_.area.size(), std::numeric_limits<double>::infinity());
    for (std::size_t c = 0; c < comps.size(); ++c) {
      if (count[c] == 0) continue;
      int first = comps[c].front();
      for (int cell : comps[c])
        if (g_.travel[static_cast<std::size_t>(cell)] > g_.travel[static_cast<std::size_t>(first)])
          first = cell;
      int next = first;
      for (int k = 0; k < count[c]; ++k) {
        seeds.push_back(next);
        relaxFrom(next, dist);
        next = comps[c].front();
        for (int cell : comps[c])
          if (dist[static_cast<std::size_t>(cell)] > dist[static_cast<std::size_t>(next)])
            next = cell;
      }
    }
    return seeds;
  }

  // Dijkstra from `source`, lowering only the distances it improves (multi-source FPS).
  void relaxFrom(int source, std::vector<double>& dist) const {
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[static_cast<std::size_t>(source)] = 0.0;
    queue.push({0.0, source});
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[static_cast<std::size_t>(v)]) continue;
      for (int nb : g_.neighbours[static_cast<std::size_t>(v)]) {
        const double nd = d + edgeLength(v, nb);
        if (nd < dist[static_cast<std::size_t>(nb)]) {
          dist[static_cast<std::size_t>(nb)] = nd;
          queue.push({nd, nb});
        }
      }
    }
  }

  // Lightest part first takes its nearest free frontier cell.
  void grow(const std::vector<int>& seeds) {
    using Item = std::pair<double, int>;
    using Heap = std::priority_queue<Item, std::vector<Item>, std::greater<>>;
    std::vector<Heap> frontier(static_cast<std::size_t>(n_));
    Heap active;  // (work, part)
    for (std::size_t p = 0; p < seeds.size(); ++p) {
      add(seeds[p], static_cast<int>(p));
      frontier[p].push({0.0, seeds[p]});
    }
    for (std::size_t p = 0; p < seeds.size(); ++p) {
      auto& f = frontier[p];
      const int s = seeds[p];
      f.pop();
      for (int nb : g_.neighbours[static_cast<std::size_t>(s)]) f.push({edgeLength(s, nb), nb});
      active.push({work(static_cast<int>(p)), static_cast<int>(p)});
    }
    while (!active.empty()) {
      const auto [w, p] = active.top();
      active.pop();
      if (w != work(p)) continue;  // stale entry
      auto& f = frontier[static_cast<std::size_t>(p)];
      while (!f.empty() && label_[static_cast<std::size_t>(f.top().second)] >= 0) f.pop();
      if (f.empty()) continue;  // this part is boxed in
      const auto [d, cell] = f.top();
      f.pop();
      add(cell, p);
      for (int nb : g_.neighbours[static_cast<std::size_t>(cell)])
        if (label_[static_cast<std::size_t>(nb)] < 0) f.push({d + edgeLength(cell, nb), nb});
      active.push({work(p), p});
    }
  }

  // Articulation points of part p's induced subgraph (iterative Tarjan).
  std::vector<char> articulation(int p) {
    const auto& members = parts_[static_cast<std::size_t>(p)].members;
    std::vector<char> cut(members.size(), 0);
    std::vector<int> disc(members.size(), -1);
    std::vector<int> low(members.size(), 0);
    std::vector<int> parent(members.size(), -1);
    std::vector<std::size_t> next(members.size(), 0);
    auto local = [&](int cell) {
      return static_cast<std::size_t>(position_[static_cast<std::size_t>(cell)]);
    };
    int time = 0;
    for (std::size_t root = 0; root < members.size(); ++root) {
      if (disc[root] >= 0) continue;
      int rootChildren = 0;
      std::vector<std::size_t> stack{root};
      disc[root] = low[root] = time++;
      while (!stack.empty()) {
        const std::size_t v = stack.back();
        const auto& nbs = g_.neighbours[static_cast<std::size_t>(members[v])];
        if (next[v] < nbs.size()) {
          const int nbCell = nbs[next[v]++];
          if (label_[static_cast<std::size_t>(nbCell)] != p) continue;
          const std::size_t w = local(nbCell);
          if (disc[w] < 0) {
            parent[w] = static_cast<int>(v);
            disc[w] = low[w] = time++;
            if (v == root) ++rootChildren;
            stack.push_back(w);
          } else if (static_cast<int>(w) != parent[v]) {
            low[v] = std::min(low[v], disc[w]);
          }
        } else {
          stack.pop_back();
          if (parent[v] >= 0) {
            const auto u = static_cast<std::size_t>(parent[v]);
            low[u] = std::min(low[u], low[v]);
            if (u != root && low[v] >= disc[u]) cut[u] = 1;
          }
        }
      }
      if (rootChildren > 1) cut[root] = 1;
    }
    return cut;
  }

  // One move per part per sweep, heaviest part first; a move must lower the larger of the
  // two works involved, so the sorted work vector falls lexicographically and this ends.
  int rebalance() {
    int moves = 0;
    const int maxSweeps = 400;
    for (int sweep = 0; sweep < maxSweeps; ++sweep) {
      std::vector<int> order(static_cast<std::size_t>(n_));
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return work(a) > work(b); });
      int sweepMoves = 0;
      for (int p : order) {
        const PartState& ps = parts_[static_cast<std::size_t>(p)];
        if (ps.members.size() <= 1) continue;
        const double wp = work(p);
        const std::vector<char> cut = articulation(p);
        // min travel without one cell: the second smallest when that cell is the smallest
        double min1 = std::numeric_limits<double>::infinity();
        double min2 = min1;
        int argmin = -1;
        for (int m : ps.members) {
          const double t = g_.travel[static_cast<std::size_t>(m)];
          if (t < min1) {
            min2 = min1;
            min1 = t;
            argmin = m;
          } else if (t < min2) {
            min2 = t;
          }
        }
        double bestScore = wp * (1.0 - 1e-12);
        double bestSpread = std::numeric_limits<double>::infinity();
        int bestCell = -1;
        int bestTo = -1;
        for (std::size_t i = 0; i < ps.members.size(); ++i) {
          if (cut[i]) continue;
          const int cell = ps.members[i];
          const auto c = static_cast<std::size_t>(cell);
          const double wpAfter =
              (ps.area - g_.area[c]) / swath_ + 2.0 * (cell == argmin ? min2 : min1);
          for (int nb : g_.neighbours[c]) {
            const int q = label_[static_cast<std::size_t>(nb)];
            if (q == p) continue;
            const PartState& qs = parts_[static_cast<std::size_t>(q)];
            const double wqAfter =
                (qs.area + g_.area[c]) / swath_ + 2.0 * std::min(qs.minTravel, g_.travel[c]);
            const double score = std::max(wpAfter, wqAfter);
            const double spread = (g_.centroid[c] - qs.weighted / qs.area).norm();
            if (score < bestScore || (score == bestScore && bestCell >= 0 && spread < bestSpread)) {
              bestScore = score;
              bestSpread = spread;
              bestCell = cell;
              bestTo = q;
            }
          }
        }
        if (bestCell < 0) continue;
        remove(bestCell);
        add(bestCell, bestTo);
        ++sweepMoves;
      }
      moves += sweepMoves;
      if (sweepMoves == 0) break;
    }
    return moves;
  }

  const CellGraph& g_;
  int n_;
  double swath_;
  std::vector<int> label_;
  std::vector<int> position_;
  std::vector<PartState> parts_;
};

}  // namespace

BalanceResult balanceCells(const CellGraph& graph, int n, double swath) {
  return Balancer(graph, n, swath).run();
}

}  // namespace swarmplan::partition_detail
