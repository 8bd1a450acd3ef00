#include "SonarModel.hpp"

#include <algorithm>
#include <cmath>

#include "../SensorModels.hpp"

namespace swarmplan::detail {

SonarModel::SonarModel(const SonarParams& params, double roverRadius)
    : params_(params), roverRadius_(roverRadius) {
  const SonarParams& sp = params_;
  const double aims[3] = {sp.sideAngle, 0.0, -sp.sideAngle};
  for (int k = 0; k < 3; ++k) {
    aims_[k][0] = std::cos(aims[k]);
    aims_[k][1] = std::sin(aims[k]);
    dirs_[k][0] = std::cos(aims[k] + sp.halfCone);
    dirs_[k][1] = std::sin(aims[k] + sp.halfCone);
    dirs_[k][2] = std::cos(aims[k] - sp.halfCone);
    dirs_[k][3] = std::sin(aims[k] - sp.halfCone);
  }
  const double low = -sp.sideAngle - sp.halfCone;
  const double step = 2.0 * (sp.sideAngle + sp.halfCone) / (arc_.size() - 1);
  for (std::size_t k = 0; k < arc_.size(); ++k)
    arc_[k] = {std::cos(low + k * step), std::sin(low + k * step)};
  arcPad_ = sp.maxRange * (1.0 - std::cos(0.5 * step));
  wedgeCos_ = std::cos(sp.sideAngle + sp.halfCone);
}

double SonarModel::queryReach() const {
  return params_.maxRange + arcPad_ + roverRadius_ + 1e-3;
}

void SonarModel::read(int self, const Vec2& position, const Vec2& heading, StaticEdgeGrid& edges,
                      const PointBins& rovers, Rng& rng, SimTime stamp, SonarReadings& out) {
  const SonarParams& sp = params_;
  // No sincos per reading: every direction below is a fixed offset from the heading, rotated.
  const Vec2 fwd = heading;
  auto rotate = [&](double c, double s) {
    return Vec2(fwd.x() * c - fwd.y() * s, fwd.x() * s + fwd.y() * c);
  };
  const Vec2 apex = position + sp.mountOffset * fwd;
  SonarCone cones[3];
  for (int k = 0; k < 3; ++k) {
    cones[k].apex = apex;
    cones[k].aim = rotate(aims_[k][0], aims_[k][1]);
    cones[k].left = rotate(dirs_[k][0], dirs_[k][1]);
    cones[k].right = rotate(dirs_[k][2], dirs_[k][3]);
  }

  const double r = roverRadius_;
  // A rover farther than this from the apex cannot be within range of any cone.
  const double reach2 = (sp.maxRange + r) * (sp.maxRange + r);
  const bool conesFaceForward = sp.sideAngle + sp.halfCone < 0.5 * kPi;
  // With the side cones at +-sideAngle (>= 0) and all cones facing forward, their union lies in
  // the wedge between cone 0's left ray and cone 2's right ray (under 180 degrees).
  const bool wedge = conesFaceForward && sp.sideAngle >= 0.0 && sp.halfCone >= 0.0;
  const Vec2 wedgeLeft = cones[0].left, wedgeRight = cones[2].right;
  // Bounding box of the three sectors, inflated by the arc's sagitta between samples and by a
  // rover body (others are seen as discs). It only culls: every edge and rover that can read
  // maxRange or less lies inside it, and the readings are minima over those, so any such box
  // gives the same readings. Within the wedge, the box of the sector between its outer rays:
  // the apex, the rays' far ends, and the arc's end in each axis direction the wedge spans
  // (the heading within the half-angle of that direction, with a margin far above rounding).
  // Otherwise the apex plus points sampled along the arc.
  Vec2 lo = apex, hi = apex;
  if (wedge) {
    const Vec2 ends[2] = {apex + sp.maxRange * wedgeLeft, apex + sp.maxRange * wedgeRight};
    for (const Vec2& q : ends) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const double spans = wedgeCos_ - 1e-9;
    if (fwd.x() >= spans) hi.x() = std::max(hi.x(), apex.x() + sp.maxRange);
    if (-fwd.x() >= spans) lo.x() = std::min(lo.x(), apex.x() - sp.maxRange);
    if (fwd.y() >= spans) hi.y() = std::max(hi.y(), apex.y() + sp.maxRange);
    if (-fwd.y() >= spans) lo.y() = std::min(lo.y(), apex.y() - sp.maxRange);
  } else {
    for (const auto& off : arc_) {
      const Vec2 q = apex + sp.maxRange * rotate(off[0], off[1]);
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  const double pad = arcPad_ + r + 1e-6;
  lo -= Vec2(pad, pad);
  hi += Vec2(pad, pad);
  const double wedgePad = r + 1e-6;

  double best[3] = {kNoHit, kNoHit, kNoHit};
  if (!edges.noneWithin(apex)) {  // far from walls and rocks: nothing to query
    edges.forEach(lo, hi, [&](const Edge& e) {
      for (int k = 0; k < 3; ++k)
        best[k] = std::min(best[k], coneSegmentDistance(cones[k], e.a, e.b));
    });
  }
  // The bins were rebuilt after this tick's integration and contacts, so their positions are
  // the rovers' current ones.
  const double r2 = r * r;
  auto seeRover = [&](int j, const Vec2& other) {
    if (j == self) return;
    const Vec2 q = other - apex;
    const double d2 = q.squaredNorm();
    if (d2 > reach2) return;
    // cross(cones[2].right, q) and cross(q, cones[0].left), as the wedge test computes them.
    double wedgeRightCross = 0.0, wedgeLeftCross = 0.0;
    if (wedge) {
      wedgeRightCross = cross(wedgeRight, q);
      wedgeLeftCross = cross(q, wedgeLeft);
      // Beyond either outer ray's line by more than a body (plus a margin far above rounding):
      // the disc misses the union of the cones, so every cone would report kNoHit.
      if (wedgeRightCross < -wedgePad || wedgeLeftCross < -wedgePad) return;
    } else if (conesFaceForward && q.dot(fwd) < -r) {
      // Behind the apex by more than a body: outside every cone (they span less than +-90 deg).
      return;
    }
    // No point of this disc is nearer than `lower`: skip cones that already see something nearer.
    const double lower = std::sqrt(d2) - r;
    for (int k = 0; k < 3; ++k) {
      if (!(lower < best[k])) continue;
      // coneDiscDistance(cones[k], other, r), step by step with the values at hand
      // (q, d2, sqrt(d2) - r and the wedge's crosses are its own expressions): bitwise it.
      const SonarCone& cone = cones[k];
      double d;
      if (d2 <= r2) {
        d = 0.0;
      } else if ((wedge && k == 2 ? wedgeRightCross : cross(cone.right, q)) >= 0.0 &&
                 (wedge && k == 0 ? wedgeLeftCross : cross(q, cone.left)) >= 0.0) {
        d = lower;
      } else {
        d = kNoHit;
        for (const Vec2* ray : {&cone.left, &cone.right}) {
          const double tr = q.dot(*ray);
          if (tr <= 0.0) continue;
          const double perp2 = d2 - tr * tr;
          if (perp2 > r2) continue;
          d = std::min(d, tr - std::sqrt(r2 - perp2));
        }
      }
      best[k] = std::min(best[k], d);
    }
  };
  // A few rovers in all: every one of them, without the cells' set-up (the same minima).
  if (rovers.size() <= kScanEveryRover) {
    rovers.forEachPoint(seeRover);
    writeReadings(best, rng, stamp, out);
    return;
  }
  // Nearest cells first. The cells of the box that may hold a rover in range and in the wedge
  // are visited by their distance from the apex; once a cell is farther, less a body, than
  // every cone's nearest hit so far (or than the range), no rover in it or in any later cell
  // can change a reading, so the scan stops. In a crowd that is after a few cells. The
  // readings are the minimum over the same rovers as a full scan: only its cost changes.
  const UniformGrid& grid = rovers.grid();
  const CellRange cr = grid.cells(lo, hi);
  const double halfCell = 0.5 * grid.cellSize();
  const double reach = sp.maxRange + r;
  constexpr double kCellEps = 1e-9;  // far above the rounding of the cell geometry
  const double wedgeSlack = -(wedgePad + kCellEps);
  const double rightSpan = (std::abs(wedgeRight.x()) + std::abs(wedgeRight.y())) * halfCell;
  const double leftSpan = (std::abs(wedgeLeft.x()) + std::abs(wedgeLeft.y())) * halfCell;
  // The cell tests are separable: a cell's centre offset from the apex, its distance terms and
  // the products of the wedge tests depend on its column or on its row alone, so they are
  // computed once per column and per row. Each value is the same expression as per cell
  // (0.5 * (min + max) - apex, max(|c| - halfCell, 0)^2, the two products of each cross()), so
  // every test below gives bitwise what the per-cell geometry gives.
  const std::size_t columns = static_cast<std::size_t>(std::max(0, cr.x1 - cr.x0 + 1));
  const std::size_t rows = static_cast<std::size_t>(std::max(0, cr.y1 - cr.y0 + 1));
  if (columns_.size() < columns) columns_.resize(columns);  // grown once, then reused
  if (rows_.size() < rows) rows_.resize(rows);
  auto axisTerms = [&](double lo, double hi, double apexCoord, bool border, double rightFactor,
                       double leftFactor) {
    Axis a;
    a.border = border;
    a.centre = 0.5 * (lo + hi) - apexCoord;
    const double m = std::max(std::abs(a.centre) - halfCell, 0.0);
    a.square = m * m;
    a.right = rightFactor * a.centre;
    a.left = leftFactor * a.centre;
    return a;
  };
  for (int cx = cr.x0; cx <= cr.x1; ++cx) {
    const Box2 box = grid.cellBox(cx, cr.y0);
    // cross(wedgeRight, c) = wedgeRight.x * c.y - [wedgeRight.y * c.x];
    // cross(c, wedgeLeft) = [c.x * wedgeLeft.y] - c.y * wedgeLeft.x.
    columns_[static_cast<std::size_t>(cx - cr.x0)] =
        axisTerms(box.min.x(), box.max.x(), apex.x(), cx <= 0 || cx >= grid.nx() - 1,
                  wedgeRight.y(), wedgeLeft.y());
  }
  for (int cy = cr.y0; cy <= cr.y1; ++cy) {
    const Box2 box = grid.cellBox(cr.x0, cy);
    rows_[static_cast<std::size_t>(cy - cr.y0)] =
        axisTerms(box.min.y(), box.max.y(), apex.y(), cy <= 0 || cy >= grid.ny() - 1,
                  wedgeRight.x(), wedgeLeft.x());
  }
  if (cells_.size() < columns * rows) cells_.resize(columns * rows);
  std::size_t cellCount = 0;
  // Only the cells that hold a rover: an empty cell changes no reading, and the scan stops
  // where it did (at the first cell too far for the nearest hits so far, which empty cells do
  // not move). Up to 16 cells the order of the others is the one they had among all cells (the
  // sort is stable); beyond, cells at the same distance may come in another order, and the
  // minima do not depend on it (SonarModelTest compares every reading with the brute force).
  for (int cy = cr.y0; cy <= cr.y1; ++cy) {
    const Axis& row = rows_[static_cast<std::size_t>(cy - cr.y0)];
    for (int cx = cr.x0; cx <= cr.x1; ++cx) {
      if (rovers.emptyCell(cx, cy)) continue;
      const Axis& col = columns_[static_cast<std::size_t>(cx - cr.x0)];
      double dist = 0.0;
      // Border cells also hold the points clamped in from outside the grid's box: always
      // scanned, first. (Rover centres stay in the field, inside the box; this is a guard.)
      if (!row.border && !col.border) {
        dist = std::sqrt(col.square + row.square);
        if (dist > reach + kCellEps) continue;
        // The most any point of the cell can score on either wedge test (both are linear).
        if (wedge && ((row.right - col.right) + rightSpan < wedgeSlack ||
                      (col.left - row.left) + leftSpan < wedgeSlack))
          continue;
      }
      cells_[cellCount++] = {dist, cx, cy};
    }
  }
  // By distance. Up to 16 cells std::sort is a plain insertion sort, which is stable: this is
  // the same (stable) order without the call; beyond, std::sort itself.
  if (cellCount <= 16) {
    for (std::size_t k = 1; k < cellCount; ++k) {
      const Cell cell = cells_[k];
      std::size_t at = k;
      for (; at > 0 && cell.dist < cells_[at - 1].dist; --at) cells_[at] = cells_[at - 1];
      cells_[at] = cell;
    }
  } else {
    std::sort(cells_.begin(), cells_.begin() + static_cast<std::ptrdiff_t>(cellCount),
              [](const Cell& a, const Cell& b) { return a.dist < b.dist; });
  }
  for (std::size_t k = 0; k < cellCount; ++k) {
    const Cell& cell = cells_[k];
    const double bound = std::min(std::max({best[0], best[1], best[2]}), sp.maxRange);
    if (cell.dist - r > bound + kCellEps) break;
    rovers.forEachInCell(cell.cx, cell.cy, seeRover);
  }
  writeReadings(best, rng, stamp, out);
}

void SonarModel::writeReadings(const double (&best)[3], Rng& rng, SimTime stamp,
                               SonarReadings& out) const {
  const SonarParams& sp = params_;
  for (int k = 0; k < 3; ++k) {
    if (best[k] > sp.maxRange) {
      out.range[k] = sp.maxRange;  // nothing in the cone
      continue;
    }
    const double noisy = best[k] + (sp.noiseSigma > 0.0 ? rng.normal(0.0, sp.noiseSigma) : 0.0);
    out.range[k] = std::clamp(noisy, sp.minRange, sp.maxRange);
  }
  out.stamp = stamp;
}

}  // namespace swarmplan::detail
