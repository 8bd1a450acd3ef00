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

void decompose(const CoverageRegion& piece, double swath, std::vector<Cell>& cells) {
  const double ymin = piece.box().min.y(), ymax = piece.box().max.y();
  const double height = ymax - ymin;
  int lines = 1;
  double spacing = 0.0;
  if (height > swath) {
    lines = static_cast<int>(std::ceil((height - swath) / swath - 1e-9)) + 1;
    spacing = (height - swath) / (lines - 1);
  }
  std::vector<Interval> previous;
  std::vector<std::size_t> previousCell;
  for (int k = 0; k < lines; ++k) {
    const double y = lines == 1 ? 0.5 * (ymin + ymax) : ymin + 0.5 * swath + k * spacing;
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
      }
      cells[currentCell[j]].push_back({y, current[j].first, current[j].second});
    }
    previous = current;
    previousCell = std::move(currentCell);
  }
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
                                    double heading, std::optional<Vec2> start, double tolerance) {
  const std::vector<PolygonWithHoles> sweepInset = toSweepFrame(inset, heading);
  const CoverageRegion insetRegion(sweepInset, tolerance);
  const CoverageRegion transitRegion(toSweepFrame(transit, heading), tolerance);
  if (insetRegion.empty()) return {};
  VisibilityRouter router(insetRegion);
  VisibilityRouter transitRouter(transitRegion);

  std::vector<Cell> cells;
  for (const PolygonWithHoles& piece : sweepInset)
    decompose(CoverageRegion({piece}, tolerance), swathWidth, cells);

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

}  // namespace swarmplan::coverage
