#pragma once
// Single-linkage clusters of points: two points are in one cluster when a chain of points, each
// within `linkDistance` of the next, joins them. `swarmplan layout` uses it to show the pile
// structure of a layout (how many piles of which size). O(n^2) in the number of points.

#include <map>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

/// The clusters as lists of point indices, each ascending, ordered by their first index.
/// InputError when `linkDistance` is negative or not finite.
[[nodiscard]] std::vector<std::vector<int>> singleLinkageClusters(const std::vector<Vec2>& points,
                                                                  double linkDistance);
/// How many clusters there are of each size (size -> count).
[[nodiscard]] std::map<int, int> clusterSizeCounts(const std::vector<std::vector<int>>& clusters);

}  // namespace swarmplan
