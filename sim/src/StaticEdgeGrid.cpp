#include "StaticEdgeGrid.hpp"

#include <algorithm>
#include <cmath>

namespace swarmplan::detail {

StaticEdgeGrid::StaticEdgeGrid(const Field& field, const UniformGrid& grid) : grid_(grid) {
  auto addRing = [&](const Ring& ring, EdgeKind kind) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) edges_.push_back({ring[j], ring[i], kind});
  };
  addRing(field.outer(), EdgeKind::Wall);
  for (const Ring& h : field.holes()) addRing(h, EdgeKind::Rock);

  // A cell lists an edge when the edge passes within the cell's half-diagonal of its centre:
  // conservative (a few extra entries for oblique edges), never misses one.
  std::vector<std::vector<int>> perCell(static_cast<std::size_t>(grid.cellCount()));
  const double halfDiagonal = 0.5 * std::sqrt(2.0) * grid.cellSize();
  for (int e = 0; e < static_cast<int>(edges_.size()); ++e) {
    const Edge& edge = edges_[e];
    const Vec2 lo = edge.a.cwiseMin(edge.b);
    const Vec2 hi = edge.a.cwiseMax(edge.b);
    const CellRange r = grid.cells(lo, hi);
    for (int cy = r.y0; cy <= r.y1; ++cy)
      for (int cx = r.x0; cx <= r.x1; ++cx) {
        const Box2 box = grid.cellBox(cx, cy);
        const Vec2 centre = 0.5 * (box.min + box.max);
        if (distanceToSegment(centre, edge.a, edge.b) <= halfDiagonal + 1e-9)
          perCell[static_cast<std::size_t>(grid.index(cx, cy))].push_back(e);
      }
  }
  start_.assign(perCell.size() + 1, 0);
  for (std::size_t c = 0; c < perCell.size(); ++c)
    start_[c + 1] = start_[c] + static_cast<int>(perCell[c].size());
  items_.reserve(static_cast<std::size_t>(start_.back()));
  for (const auto& list : perCell) items_.insert(items_.end(), list.begin(), list.end());
  mark_.assign(edges_.size(), 0u);
  const int nx = grid.nx(), ny = grid.ny(), w = nx + 1;
  summed_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(ny + 1), 0);
  for (int cy = 0; cy < ny; ++cy)
    for (int cx = 0; cx < nx; ++cx) {
      const int c = grid.index(cx, cy);
      summed_[(cy + 1) * w + cx + 1] = start_[c + 1] - start_[c] + summed_[cy * w + cx + 1] +
                                       summed_[(cy + 1) * w + cx] - summed_[cy * w + cx];
    }
  near_.assign(static_cast<std::size_t>(grid.cellCount()), 0);
  for (int cy = 0; cy < ny; ++cy)
    for (int cx = 0; cx < nx; ++cx) {
      const CellRange around{std::max(0, cx - 1), std::max(0, cy - 1), std::min(nx - 1, cx + 1),
                             std::min(ny - 1, cy + 1)};
      near_[static_cast<std::size_t>(grid.index(cx, cy))] = entriesIn(around) > 0 ? 1 : 0;
    }
}

void StaticEdgeGrid::prepareReach(double h) {
  // A box within h of p spans the cells of p's column and row give or take ceil(h / size),
  // and one more for the rounding of the cell lookups.
  const int reach = static_cast<int>(std::ceil(h / grid_.cellSize())) + 1;
  const int nx = grid_.nx(), ny = grid_.ny();
  within_.assign(static_cast<std::size_t>(grid_.cellCount()), 0);
  for (int cy = 0; cy < ny; ++cy)
    for (int cx = 0; cx < nx; ++cx) {
      const CellRange around{std::max(0, cx - reach), std::max(0, cy - reach),
                             std::min(nx - 1, cx + reach), std::min(ny - 1, cy + reach)};
      within_[static_cast<std::size_t>(grid_.index(cx, cy))] = entriesIn(around) > 0 ? 1 : 0;
    }
}

}  // namespace swarmplan::detail
