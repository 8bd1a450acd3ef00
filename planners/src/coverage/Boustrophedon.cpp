#include "Boustrophedon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "CoverageRegion.hpp"
#include "VisibilityRouter.hpp"

namespace swarmplan::coverage {

namespace {

struct Swath {
  double y;
  double x0;
  double x1;
};

using Cell = std::vector<Swath>;  // bottom to top

Ring rotateRing(const Ring& ring, double heading) {
  Ring out;
  out.reserve(ring.size());
  for (const Vec2& p : ring) out.push_back(toSweepFrame(p, heading));
  return out;
}

/// Lays the sweep lines of one piece and groups their intervals into cells. The first and last
/// lines sit `edge` inside the piece's extent (the swath's half-width less the inset: the
/// passes reach the part's edges, overlapping their neighbours when the height is not a
/// multiple of the swath, as Fields2Cover's allow-overlap does).
void decompose(const CoverageRegion& piece, double swath, double edge, std::vector<Cell>& cells,
               std::vector<double>& lineY, std::vector<std::vector<std::size_t>>& cellLines) {
  const double ymin = piece.box().min.y(), ymax = piece.box().max.y();
  const double span = ymax - ymin - 2.0 * edge;
  int lines = 1;
  double spacing = 0.0;
  if (span > 1e-9 * swath) {
    lines = static_cast<int>(std::ceil(span / swath - 1e-9)) + 1;
    spacing = span / (lines - 1);
  }
  std::vector<Interval> previous;
  std::vector<std::size_t> previousCell;
  for (int k = 0; k < lines; ++k) {
    const double y = lines == 1 ? 0.5 * (ymin + ymax) : ymin + edge + k * spacing;
    lineY.push_back(y);
    const std::vector<Interval> current = piece.scanline(y);
    std::vector<int> up(current.size(), 0), down(previous.size(), 0), below(current.size(), -1);
    for (std::size_t j = 0; j < current.size(); ++j)
      for (std::size_t i = 0; i < previous.size(); ++i)
        if (std::max(current[j].first, previous[i].first) <=
            std::min(current[j].second, previous[i].second)) {
          ++up[j];
          ++down[i];
          below[j] = static_cast<int>(i);
        }
    std::vector<std::size_t> currentCell(current.size());
    for (std::size_t j = 0; j < current.size(); ++j) {
      if (up[j] == 1 && down[static_cast<std::size_t>(below[j])] == 1) {
        currentCell[j] = previousCell[static_cast<std::size_t>(below[j])];
      } else {
        currentCell[j] = cells.size();
        cells.emplace_back();
        cellLines.emplace_back();
      }
      cells[currentCell[j]].push_back({y, current[j].first, current[j].second});
      cellLines[currentCell[j]].push_back(lineY.size() - 1);
    }
    previous = current;
    previousCell = std::move(currentCell);
  }
}

/// Length of `a` not covered by the intervals of `b` (both sorted and disjoint).
double uncoveredLength(const Interval& a, const std::vector<Interval>& b) {
  double left = a.second - a.first;
  for (const Interval& i : b)
    left -= std::max(0.0, std::min(a.second, i.second) - std::max(a.first, i.first));
  return left;
}

/// Closes the gaps a cell leaves beyond its end swath (direction +1: above its top, -1: below
/// its bottom): where the piece goes on past the reach of the end swath (`edge` past it: the
/// swath reaches that far beyond the inset region) and the neighbouring line does not cover
/// it (a hole's side, the inner corner of an L), one more pass is laid `edge` short of where
/// the piece ends there. Returns the extra swaths in visiting order away from the cell.
std::vector<Swath> gapSwaths(const CoverageRegion& piece, const Swath& end, double nextY,
                             bool hasNext, int direction, double swath, double edge) {
  const double step = swath / 16.0;
  const double reach = hasNext ? std::abs(nextY - end.y) : swath;
  const std::vector<Interval> next = hasNext ? piece.scanline(nextY) : std::vector<Interval>{};
  double gapEnd = 0.0;  // distance from the end swath to the farthest uncovered row
  for (double t = edge + step; t < reach - 1e-9 * swath; t += step) {
    const double y = end.y + direction * t;
    for (const Interval& in : piece.scanline(y)) {
      if (in.second < end.x0 || in.first > end.x1) continue;  // not this cell's side
      if (uncoveredLength(in, next) > step) gapEnd = t;
    }
  }
  if (gapEnd <= 0.0) return {};
  // The farthest row found is within a step of where the piece ends; the pass goes `edge`
  // short of it, never back onto the end swath itself.
  const double t = std::max(0.5 * step, std::min(gapEnd + step, reach) - edge);
  const double y = end.y + direction * std::min(t, reach - 0.5 * step);
  std::vector<Swath> out;
  for (const Interval& in : piece.scanline(y))
    if (in.second >= end.x0 - swath && in.first <= end.x1 + swath)
      out.push_back({y, in.first, in.second});
  return out;
}

/// The swaths of a cell in visiting order, each as (from, to).
std::vector<Segment> traverse(const Cell& cell, bool fromBottom, bool startLeft) {
  std::vector<Segment> out;
  out.reserve(cell.size());
  bool leftToRight = startLeft;
  for (std::size_t k = 0; k < cell.size(); ++k) {
    const Swath& s = fromBottom ? cell[k] : cell[cell.size() - 1 - k];
    const Vec2 left(s.x0, s.y), right(s.x1, s.y);
    out.push_back(leftToRight ? Segment{left, right} : Segment{right, left});
    leftToRight = !leftToRight;
  }
  return out;
}

}  // namespace

std::vector<PolygonWithHoles> toSweepFrame(const std::vector<PolygonWithHoles>& pieces,
                                           double heading) {
  std::vector<PolygonWithHoles> out;
  out.reserve(pieces.size());
  for (const PolygonWithHoles& piece : pieces) {
    PolygonWithHoles r;
    r.outer = rotateRing(piece.outer, heading);
    for (const Ring& h : piece.holes) r.holes.push_back(rotateRing(h, heading));
    out.push_back(std::move(r));
  }
  return out;
}

double fewestTurnsHeading(const std::vector<PolygonWithHoles>& region) {
  std::vector<Vec2> edges;
  auto addRing = [&](const Ring& ring) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
      edges.push_back(ring[i] - ring[j]);
  };
  for (const PolygonWithHoles& piece : region) {
    addRing(piece.outer);
    for (const Ring& h : piece.holes) addRing(h);
  }
  std::vector<double> candidates;
  constexpr int kSweepSteps = 36;  // 5 degree steps over [0, pi)
  for (int k = 0; k < kSweepSteps; ++k) candidates.push_back(kPi * k / kSweepSteps);
  for (const Vec2& e : edges) candidates.push_back(std::atan2(e.y(), e.x()));
  double best = 0.0, bestCost = std::numeric_limits<double>::infinity();
  for (double theta : candidates) {
    const Vec2 d(std::cos(theta), std::sin(theta));
    double cost = 0.0;
    for (const Vec2& e : edges) cost += std::abs(cross(d, e));
    if (cost < bestCost * (1.0 - 1e-9)) {
      bestCost = cost;
      best = theta;
    }
  }
  best = std::fmod(best, kPi);
  if (best < 0.0) best += kPi;
  return best;
}

std::vector<Vec2> planBoustrophedon(const std::vector<PolygonWithHoles>& inset,
                                    const std::vector<PolygonWithHoles>& transit, double swathWidth,
                                    double heading, std::optional<Vec2> start, double tolerance,
                                    double insetDistance) {
  const std::vector<PolygonWithHoles> sweepInset = toSweepFrame(inset, heading);
  const CoverageRegion insetRegion(sweepInset, tolerance);
  const CoverageRegion transitRegion(toSweepFrame(transit, heading), tolerance);
  if (insetRegion.empty()) return {};
  VisibilityRouter router(insetRegion);
  VisibilityRouter transitRouter(transitRegion);

  // How far inside the inset region the end passes lie: half a swath less the inset, so that
  // they reach the part's own edges (none when the inset is wider than half a swath).
  const double edge = std::max(0.0, 0.5 * swathWidth - insetDistance);
  std::vector<Cell> cells;
  for (const PolygonWithHoles& piece : sweepInset) {
    const CoverageRegion region({piece}, tolerance);
    std::vector<Cell> pieceCells;
    std::vector<double> lineY;
    std::vector<std::vector<std::size_t>> cellLines;
    decompose(region, swathWidth, edge, pieceCells, lineY, cellLines);
    for (std::size_t c = 0; c < pieceCells.size(); ++c) {
      Cell& cell = pieceCells[c];
      const std::size_t top = cellLines[c].back(), bottom = cellLines[c].front();
      const bool hasAbove = top + 1 < lineY.size(), hasBelow = bottom > 0;
      const std::vector<Swath> above = gapSwaths(
          region, cell.back(), hasAbove ? lineY[top + 1] : 0.0, hasAbove, +1, swathWidth, edge);
      const std::vector<Swath> below = gapSwaths(
          region, cell.front(), hasBelow ? lineY[bottom - 1] : 0.0, hasBelow, -1, swathWidth, edge);
      cell.insert(cell.end(), above.begin(), above.end());
      cell.insert(cell.begin(), below.rbegin(), below.rend());
    }
    cells.insert(cells.end(), pieceCells.begin(), pieceCells.end());
  }

  Vec2 position = start ? toSweepFrame(*start, heading) : insetRegion.box().min;
  std::vector<bool> done(cells.size(), false);
  std::vector<Vec2> path;
  for (std::size_t visited = 0; visited < cells.size(); ++visited) {
    // Greedy: the unvisited cell whose nearest entry is closest to where the rover stands.
    std::size_t bestCell = 0;
    bool bestBottom = true, bestLeft = true;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (done[c]) continue;
      for (int option = 0; option < 4; ++option) {
        const bool bottom = option < 2, left = option % 2 == 0;
        const Swath& s = bottom ? cells[c].front() : cells[c].back();
        const Vec2 entry(left ? s.x0 : s.x1, s.y);
        const double d = (entry - position).squaredNorm();
        if (d < bestDistance) {
          bestDistance = d;
          bestCell = c;
          bestBottom = bottom;
          bestLeft = left;
        }
      }
    }
    done[bestCell] = true;
    for (const Segment& s : traverse(cells[bestCell], bestBottom, bestLeft)) {
      appendLink(path, s.a, router, &transitRouter);
      appendPoint(path, s.b);
    }
    position = path.back();
  }
  for (Vec2& p : path) p = fromSweepFrame(p, heading);
  return path;
}

void appendBoundaryPasses(std::vector<Vec2>& path, const std::vector<PolygonWithHoles>& inset,
                          const std::vector<PolygonWithHoles>& transit, double tolerance) {
  const CoverageRegion insetRegion(inset, tolerance);
  const CoverageRegion transitRegion(transit, tolerance);
  if (insetRegion.empty()) return;
  VisibilityRouter router(insetRegion);
  VisibilityRouter transitRouter(transitRegion);
  std::vector<const Ring*> rings;
  for (const PolygonWithHoles& piece : inset) {
    rings.push_back(&piece.outer);
    for (const Ring& h : piece.holes) rings.push_back(&h);
  }
  std::vector<bool> done(rings.size(), false);
  for (std::size_t n = 0; n < rings.size(); ++n) {
    // Greedy again: the ring with the vertex nearest to where the rover is.
    std::size_t best = 0, bestVertex = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < rings.size(); ++r) {
      if (done[r]) continue;
      for (std::size_t k = 0; k < rings[r]->size(); ++k) {
        const double d = path.empty() ? 0.0 : ((*rings[r])[k] - path.back()).squaredNorm();
        if (d < bestDistance) {
          bestDistance = d;
          best = r;
          bestVertex = k;
        }
      }
    }
    done[best] = true;
    const Ring& ring = *rings[best];
    if (path.empty())
      appendPoint(path, ring[bestVertex]);
    else
      appendLink(path, ring[bestVertex], router, &transitRouter);
    for (std::size_t j = 1; j <= ring.size(); ++j)
      appendPoint(path, ring[(bestVertex + j) % ring.size()]);
  }
}

}  // namespace swarmplan::coverage
