#pragma once
// Internal to planners/src/coverage. Shortest paths inside a CoverageRegion through the
// visibility graph of its reflex vertices (the only places a shortest path bends), searched by
// A* with the straight-line distance as heuristic. A node's visible neighbours are found the
// first time the search expands it and then kept, so local detours never pay for the whole graph.
// Metres, any frame. Holds a reference to the region, which must outlive it. Not thread-safe (lazy
// cache): one per planner call.

#include <optional>
#include <vector>

#include "CoverageRegion.hpp"

namespace swarmplan::coverage {

class VisibilityRouter {
 public:
  explicit VisibilityRouter(const CoverageRegion& region) : region_(region) {}

  /// Polyline from a to b (both included) inside the region, or empty when a or b is outside
  /// or they lie in different pieces.
  [[nodiscard]] std::optional<std::vector<Vec2>> route(const Vec2& a, const Vec2& b);

 private:
  void collectNodes();
  const std::vector<std::pair<int, double>>& neighbours(std::size_t node);

  const CoverageRegion& region_;
  bool collected_ = false;
  std::vector<Vec2> nodes_;
  std::vector<std::vector<std::pair<int, double>>> adjacency_;
  std::vector<bool> expanded_;
};

/// Appends to `path` a way from its last point to `to`: straight or routed inside `primary`,
/// else inside `fallback` (if any), else straight (the certificate then reports the excursion).
void appendLink(std::vector<Vec2>& path, const Vec2& to, VisibilityRouter& primary,
                VisibilityRouter* fallback);

/// Appends p unless it repeats the last point.
void appendPoint(std::vector<Vec2>& path, const Vec2& p);

}  // namespace swarmplan::coverage
