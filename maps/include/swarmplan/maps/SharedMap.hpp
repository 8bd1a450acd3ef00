#pragma once
// SharedMap: the swarm's shared visited and obstacle map, an OctoMap octree (octomap::OcTree)
// used in 2-D, behind the read-only SharedMapView that strategies and the behaviour see.
//
// Layers (docs/MAPS.md): both are saved as one tree so that one .bt/.ot file holds the whole
// map and octovis opens it. A cell of side resolution() is addressed by its (x, y) key; the visited
// layer is the slice of cells whose z spans [0, resolution) and holds them as *free* (observed)
// nodes, the obstacle layer is the slice above, z in [resolution, 2 resolution), and holds them
// as *occupied* nodes. A cell can be both visited and an obstacle. Points are field-frame
// metres; a point maps to the cell that contains it, and queries answer with cell centres.
//
// One writer: queueVisited()/queueObstacle()/queueFree() only queue; apply() applies the queue
// in rover-id order (stable within a rover), so the view changes only in apply() and every
// reader between two apply() calls sees the same map.
//
// Obstacles are not forever: queueFree() (a rover stood there, so nothing blocks that disc)
// clears the obstacle cells it covers, and with an obstacle lifetime set, a cell that no report
// has confirmed for that long is removed by the apply(now) that finds it stale. Either bumps
// obstacleVersion(). The writer that decides which reports are obstacles (and not other rovers)
// is swarm/MapWriter.hpp. In memory the layers are a 2-D index (bit masks of 8 x 8 cells), so
// that a 1.5 m radius query does not walk an octree (figures in docs/PERFORMANCE.md); save()
// builds the octree from it, load() builds it from the file's octree.
//
// Limits (OctoMap's 16-level keys): |x|, |y| < 32768 * resolution (3,276.8 m at 0.1 m); points
// outside, and non-finite points, are dropped and counted (dropped()). Files: save() writes
// OctoMap's binary .bt (free/occupied only) or full .ot (log-odds), chosen by extension,
// atomically; load() reads either. While save() and load() run, the process's stderr is
// redirected to capture OctoMap's messages (they become part of the InputError), so neither
// may run while another thread writes to stderr. Not thread-safe for writing; const queries
// may run concurrently while nobody calls queue*/apply/load.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/RoverId.hpp"
#include "swarmplan/maps/SharedMapView.hpp"

namespace swarmplan {

/// One queued or applied update of the map.
struct MapUpdate {
  /// Visited: a searched point; Obstacle: a sonar hit; Free: the disc of `radius` about
  /// `point` holds no obstacle (its obstacle cells are cleared); Expired: an obstacle cell
  /// that no report confirmed for the map's obstacle lifetime (point: the cell centre).
  enum class Kind { Visited, Obstacle, Free, Expired };
  RoverId from;
  Kind kind = Kind::Visited;
  Vec2 point{0.0, 0.0};     ///< as sent (field frame, m), not snapped to the cell
  double radius = 0.0;      ///< m, Free only
  std::uint64_t batch = 0;  ///< the apply() that applied it (1, 2, ...); 0 while queued
  bool operator==(const MapUpdate&) const = default;
};

class SharedMap final : public SharedMapView {
 public:
  /// `resolution`: side of a cell (m), in [0.001, 100]; InputError otherwise.
  explicit SharedMap(double resolution = 0.1);
  ~SharedMap() override;
  SharedMap(SharedMap&&) noexcept;
  SharedMap& operator=(SharedMap&&) noexcept;
  SharedMap(const SharedMap&) = delete;
  SharedMap& operator=(const SharedMap&) = delete;

  // ------------------------------------------------------------------ the writer
  /// Queues "rover `from` searched `point`"; the view does not change until apply().
  void queueVisited(RoverId from, const Vec2& point);
  /// Queues "rover `from` met an obstacle at `point`".
  void queueObstacle(RoverId from, const Vec2& point);
  /// Queues "nothing blocks the disc of `radius` (m, >= 0) about `point`": clears the obstacle
  /// cells whose centres lie in it.
  void queueFree(RoverId from, const Vec2& point, double radius);
  /// Obstacle cells unconfirmed for `seconds` are removed by apply(now); 0 (the default)
  /// keeps them until a Free update clears them. InputError for a negative or non-finite value.
  void setObstacleLifetime(double seconds);
  /// Applies the queue in rover-id order (stable within a rover) and empties it, stamping
  /// obstacle cells with `now` (s, non-decreasing from call to call); then removes the cells
  /// the lifetime made stale (logged as Expired, from RoverId{-1}). Returns the number of
  /// updates applied (dropped ones excluded). Bumps obstacleVersion() when the obstacle layer
  /// changed.
  std::size_t apply(double now);
  /// apply() at the time of the previous call (0 at first): nothing expires.
  std::size_t apply();
  /// The updates the last apply() applied, in the order applied.
  [[nodiscard]] const std::vector<MapUpdate>& lastApplied() const;
  [[nodiscard]] std::size_t pending() const;
  /// Updates dropped so far: outside the octree's bounds or not finite.
  [[nodiscard]] std::size_t dropped() const;
  /// apply() calls so far.
  [[nodiscard]] std::uint64_t batches() const;

  // ------------------------------------------------------------------ SharedMapView
  void visitedWithin(const Vec2& centre, double radius, std::vector<Vec2>& out) const override;
  [[nodiscard]] std::size_t visitedCount(const Vec2& centre, double radius) const override;
  [[nodiscard]] bool obstacleAlong(const Vec2& a, const Vec2& b, double clearance) const override;
  void obstacles(std::vector<Vec2>& out) const override;
  [[nodiscard]] std::uint64_t obstacleVersion() const override;
  [[nodiscard]] double resolution() const override;

  // ------------------------------------------------------------------ whole-map access
  /// Appends every visited cell centre, ordered by (x, y) key.
  void visited(std::vector<Vec2>& out) const;
  [[nodiscard]] std::size_t visitedCells() const;
  [[nodiscard]] std::size_t obstacleCells() const;
  /// The centre of the cell that holds `p` (p must be within the limits).
  [[nodiscard]] Vec2 cellCentre(const Vec2& p) const;

  // ------------------------------------------------------------------ files
  /// Writes the tree to `path` (.bt: OctoMap binary; .ot: OctoMap full) through a temporary
  /// and a rename. InputError for another extension or when the file cannot be written.
  void save(const std::string& path) const;
  /// Reads a .bt or .ot file (by extension). The layers are the two slices described above;
  /// nodes elsewhere in a foreign map are ignored. InputError naming the path for a missing,
  /// unreadable or malformed file, or an .ot file that does not hold an OcTree.
  [[nodiscard]] static SharedMap load(const std::string& path);
  /// As load(), from the bytes of a file named `path` (its extension says .bt or .ot).
  [[nodiscard]] static SharedMap parse(std::string content, const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan
