#include "swarmplan/scenario/LayoutClusters.hpp"

#include <cmath>
#include <numeric>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

}  // namespace

std::vector<std::vector<int>> singleLinkageClusters(const std::vector<Vec2>& points,
                                                    double linkDistance) {
  if (!(linkDistance >= 0.0) || !std::isfinite(linkDistance))
    throw InputError("link distance " + std::to_string(linkDistance) +
                     ": must be a finite number >= 0 m");
  const int n = static_cast<int>(points.size());
  std::vector<int> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((points[static_cast<std::size_t>(i)] - points[static_cast<std::size_t>(j)]).norm() <=
          linkDistance) {
        const int a = findRoot(parent, i), b = findRoot(parent, j);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
  // Roots are each cluster's smallest index, so clusters come out ordered by first index.
  std::vector<std::vector<int>> clusters;
  std::vector<int> slot(points.size(), -1);
  for (int i = 0; i < n; ++i) {
    const int root = findRoot(parent, i);
    if (slot[static_cast<std::size_t>(root)] < 0) {
      slot[static_cast<std::size_t>(root)] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[static_cast<std::size_t>(slot[static_cast<std::size_t>(root)])].push_back(i);
  }
  return clusters;
}

std::map<int, int> clusterSizeCounts(const std::vector<std::vector<int>>& clusters) {
  std::map<int, int> counts;
  for (const std::vector<int>& c : clusters) ++counts[static_cast<int>(c.size())];
  return counts;
}

}  // namespace swarmplan
