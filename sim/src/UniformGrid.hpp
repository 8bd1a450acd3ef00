#pragma once
// UniformGrid: the cell geometry shared by the World's spatial hashes: square cells of
// `cellSize` metres covering a box in the field frame. Points outside the box clamp to the
// border cells, so every lookup is valid. Value type; thread-safe for reading.

#include <algorithm>
#include <cmath>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan::detail {

struct CellRange {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  ///< inclusive
};

class UniformGrid {
 public:
  UniformGrid() = default;
  UniformGrid(const Box2& box, double cellSize) : origin_(box.min), cellSize_(cellSize) {
    const Vec2 size = box.size();
    nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cellSize)));
    ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cellSize)));
    inverse_ = 1.0 / cellSize;
    nxd_ = nx_;
    nyd_ = ny_;
  }

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] int cellCount() const { return nx_ * ny_; }
  [[nodiscard]] double cellSize() const { return cellSize_; }

  [[nodiscard]] int column(double x) const {
    return clampedFloor((x - origin_.x()) * inverse_, nx_, nxd_);
  }
  [[nodiscard]] int row(double y) const {
    return clampedFloor((y - origin_.y()) * inverse_, ny_, nyd_);
  }
  [[nodiscard]] int cellOf(const Vec2& p) const { return row(p.y()) * nx_ + column(p.x()); }
  [[nodiscard]] int index(int cx, int cy) const { return cy * nx_ + cx; }
  /// The cells overlapping the box [lo, hi].
  [[nodiscard]] CellRange cells(const Vec2& lo, const Vec2& hi) const {
    return {column(lo.x()), row(lo.y()), column(hi.x()), row(hi.y())};
  }
  /// The box of cell (cx, cy).
  [[nodiscard]] Box2 cellBox(int cx, int cy) const {
    const Vec2 lo = origin_ + cellSize_ * Vec2(cx, cy);
    return {lo, lo + Vec2(cellSize_, cellSize_)};
  }

 private:
  /// clamp(floor(v), 0, n - 1) without a call to floor (the hot path of every lookup): within
  /// [0, n) truncation is floor; below and above, the clamp decides. NaN goes to n - 1.
  /// `nd` is n as a double (kept, not converted per call).
  [[nodiscard]] static int clampedFloor(double v, int n, double nd) {
    if (!(v < nd)) return n - 1;
    if (!(v >= 0.0)) return 0;
    return static_cast<int>(v);
  }

  Vec2 origin_{0.0, 0.0};
  double cellSize_ = 1.0;
  double inverse_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  double nxd_ = 1.0, nyd_ = 1.0;
};

}  // namespace swarmplan::detail
