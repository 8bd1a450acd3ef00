// Hungarian method (Kuhn-Munkres with row/column potentials, shortest augmenting paths):
// O(n^3) for an n x n cost matrix. Minimises the total cost of a perfect assignment.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {

std::vector<int> hungarianAssignment(const std::vector<std::vector<double>>& cost) {
  const std::size_t n = cost.size();
  for (std::size_t r = 0; r < n; ++r) {
    if (cost[r].size() != n)
      throw InputError("hungarianAssignment: cost row " + std::to_string(r) + " has " +
                       std::to_string(cost[r].size()) + " entries, expected " + std::to_string(n) +
                       " (the matrix must be square)");
    for (std::size_t c = 0; c < n; ++c)
      if (!std::isfinite(cost[r][c]))
        throw InputError("hungarianAssignment: cost[" + std::to_string(r) + "][" +
                         std::to_string(c) + "] is not finite");
  }
  if (n == 0) return {};
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays; column 0 is the virtual start of each augmenting path.
  std::vector<double> u(n + 1, 0.0);
  std::vector<double> v(n + 1, 0.0);
  std::vector<std::size_t> rowOfColumn(n + 1, 0);
  std::vector<std::size_t> way(n + 1, 0);
  for (std::size_t row = 1; row <= n; ++row) {
    rowOfColumn[0] = row;
    std::size_t col0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[col0] = 1;
      const std::size_t r0 = rowOfColumn[col0];
      double delta = inf;
      std::size_t col1 = 0;
      for (std::size_t c = 1; c <= n; ++c) {
        if (used[c]) continue;
        const double reduced = cost[r0 - 1][c - 1] - u[r0] - v[c];
        if (reduced < minv[c]) {
          minv[c] = reduced;
          way[c] = col0;
        }
        if (minv[c] < delta) {
          delta = minv[c];
          col1 = c;
        }
      }
      for (std::size_t c = 0; c <= n; ++c) {
        if (used[c]) {
          u[rowOfColumn[c]] += delta;
          v[c] -= delta;
        } else {
          minv[c] -= delta;
        }
      }
      col0 = col1;
    } while (rowOfColumn[col0] != 0);
    do {  // flip the augmenting path
      const std::size_t col1 = way[col0];
      rowOfColumn[col0] = rowOfColumn[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  std::vector<int> assignment(n, -1);
  for (std::size_t c = 1; c <= n; ++c) assignment[rowOfColumn[c] - 1] = static_cast<int>(c - 1);
  return assignment;
}

}  // namespace swarmplan
