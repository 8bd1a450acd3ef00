#include "ContactSolver.hpp"

#include <algorithm>

#include "Tolerances.hpp"

namespace swarmplan::detail {

namespace {
constexpr int kContactIterations = 8;
}  // namespace

ContactSolver::ContactSolver(const Box2& box, double contactRadius, int rovers,
                             int testEveryPairUpTo)
    : radius_(contactRadius),
      testEveryPairUpTo_(testEveryPairUpTo),
      // 1 % above the candidate distance of resolve() (2.5 contact radii) absorbs rounding;
      // coarser in a huge field so that the grid stays within about a million cells.
      grid_(box, std::max(2.5 * contactRadius * 1.01, box.size().maxCoeff() / 1024.0)) {
  const auto n = static_cast<std::size_t>(rovers);
  head_.assign(static_cast<std::size_t>(grid_.cellCount()), -1);
  next_.assign(n, -1);
  cell_.assign(n, 0);
  column_.assign(n, 0);
  row_.assign(n, 0);
  touchedWall_.assign(n, 0);
  touchedRock_.assign(n, 0);
}

void ContactSolver::resolve(std::vector<RoverTruth>& truth, const std::vector<Pose2>& previous,
                            const PointBins& bins, StaticObstacles& statics) {
  const int n = static_cast<int>(truth.size());
  const double r = radius_;
  const double reach = 2.0 * r;
  // Candidate pairs from the bins of the tick's start, padded by how far rovers moved since.
  double maxMove = 0.0;
  for (int i = 0; i < n; ++i)
    maxMove = std::max(maxMove, (truth[i].pose.position - previous[i].position).norm());
  // Pairs up to half a radius apart are candidates too: pushes inside a crowd close gaps.
  const double slack = 0.5 * r;
  const double pad = reach + 2.0 * maxMove + slack;
  // The pairs are those of a scan of the bins of the tick's start over the padded box around
  // each rover: for rover i, every j > i binned in a cell of that box and nearer than
  // reach + slack, in the scan's order (bin cell index, then j). Each rover's candidates (the
  // j > i nearer than that) come from testing every later rover when there are few, else from
  // a finer grid of the current positions (cells of at least reach + slack, so every such j is
  // in the 3 x 3 cells around i); keep() passes them through the scan's own box test and puts
  // them in the scan's order: the same list, cheaper.
  const double near2 = (reach + slack) * (reach + slack);
  const UniformGrid& binGrid = bins.grid();
  pairs_.clear();
  auto keep = [&](int i, const Vec2& p) {
    if (found_.empty()) return;
    const CellRange box = binGrid.cells(p - Vec2(pad, pad), p + Vec2(pad, pad));
    std::sort(found_.begin(), found_.end());
    for (const auto& [cell, j] : found_) {
      const int cx = cell % binGrid.nx(), cy = cell / binGrid.nx();
      if (cx >= box.x0 && cx <= box.x1 && cy >= box.y0 && cy <= box.y1) pairs_.emplace_back(i, j);
    }
  };
  if (n <= testEveryPairUpTo_) {
    for (int i = 0; i < n; ++i) {
      const Vec2 p = truth[i].pose.position;
      found_.clear();
      for (int j = i + 1; j < n; ++j)
        if ((truth[j].pose.position - p).squaredNorm() < near2)
          found_.emplace_back(bins.cellOfItem(j), j);
      keep(i, p);
    }
  } else {
    findPairsInGrid(truth, bins, near2, keep);
  }
  resolvePairs(truth, previous, statics);
}

template <class Keep>
void ContactSolver::findPairsInGrid(const std::vector<RoverTruth>& truth, const PointBins& bins,
                                    double near2, Keep& keep) {
  const int n = static_cast<int>(truth.size());
  for (int i = n - 1; i >= 0; --i) {  // each list in ascending index order
    const Vec2& p = truth[i].pose.position;
    const int cx = grid_.column(p.x()), cy = grid_.row(p.y());
    const int c = grid_.index(cx, cy);
    cell_[i] = c;
    column_[i] = cx;
    row_[i] = cy;
    next_[i] = head_[c];
    head_[c] = i;
  }
  const int fnx = grid_.nx(), fny = grid_.ny();
  for (int i = 0; i < n; ++i) {
    // Rovers leave the lists in index order, so i heads its list and the lists hold only j > i.
    const int fc = cell_[i];
    head_[fc] = next_[i];
    const Vec2 p = truth[i].pose.position;
    const int fx = column_[i], fy = row_[i];
    const int x0 = std::max(0, fx - 1), x1 = std::min(fnx - 1, fx + 1);
    const int y0 = std::max(0, fy - 1), y1 = std::min(fny - 1, fy + 1);
    found_.clear();
    for (int y = y0; y <= y1; ++y) {
      const int* row = head_.data() + grid_.index(0, y);
      for (int x = x0; x <= x1; ++x)
        for (int j = row[x]; j >= 0; j = next_[j])
          if ((truth[j].pose.position - p).squaredNorm() < near2)
            found_.emplace_back(bins.cellOfItem(j), j);
    }
    keep(i, p);
  }
}

void ContactSolver::resolvePairs(std::vector<RoverTruth>& truth, const std::vector<Pose2>& previous,
                                 StaticObstacles& statics) {
  const int n = static_cast<int>(truth.size());
  const double r = radius_;
  const double reach = 2.0 * r;
  std::fill(touchedWall_.begin(), touchedWall_.end(), 0);
  std::fill(touchedRock_.begin(), touchedRock_.end(), 0);
  for (int iteration = 0; iteration < kContactIterations; ++iteration) {
    bool overlapped = false;
    for (const auto& [i, j] : pairs_) {
      Vec2& a = truth[i].pose.position;
      Vec2& b = truth[j].pose.position;
      Vec2 v = b - a;
      double d = v.norm();
      if (d >= reach - kContactEps) continue;
      overlapped = true;
      if (iteration == 0) ++counts_.rover;
      // Coincident centres: split along the x axis, the lower index to the west.
      if (d < 1e-12) {
        v = Vec2(1.0, 0.0);
        d = 0.0;
      } else {
        v /= d;
      }
      // A stopped rover is an immovable obstacle: the other takes the whole push.
      const bool fixedA = truth[i].stopped, fixedB = truth[j].stopped;
      if (fixedA && fixedB) continue;
      const double push = reach - d;
      if (fixedA) {
        b += push * v;
      } else if (fixedB) {
        a -= push * v;
      } else {
        a -= 0.5 * push * v;
        b += 0.5 * push * v;
      }
    }
    if (!overlapped) break;  // the final wall and rock pass below is all that is left
    for (int i = 0; i < n; ++i) {
      bool wall = false, rock = false;
      // Far from walls and rocks resolveStatic() finds nothing to do: skip the call.
      if (!statics.noneNear(truth[i].pose.position, r))
        statics.resolve(truth[i].pose.position, r, wall, rock);
      touchedWall_[i] |= static_cast<std::uint8_t>(wall);
      touchedRock_[i] |= static_cast<std::uint8_t>(rock);
    }
  }
  // Walls and rocks have the last word: a rover that still cannot be cleared (a pinch between
  // rovers and a rock) goes back to where it started the tick, which was clear.
  for (int i = 0; i < n; ++i) {
    bool wall = false, rock = false;
    Vec2& p = truth[i].pose.position;
    if (!statics.noneNear(p, r) && !statics.resolve(p, r, wall, rock)) p = previous[i].position;
    counts_.wall += touchedWall_[i] | static_cast<std::uint8_t>(wall);
    const long rockContact = touchedRock_[i] | static_cast<std::uint8_t>(rock);
    counts_.rock += rockContact;
    if (truth[i].carriedCube >= 0) counts_.rockWhileCarrying += rockContact;
  }
}

}  // namespace swarmplan::detail
