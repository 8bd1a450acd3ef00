#pragma once
// HomeEstimator: where the rover believes the centre of the collection zone is (field frame, m).
// It starts at the field origin (the rules put home there) and is re-estimated from the zone's
// edge tags (TagKind::Zone) that the camera sees. The zone is an axis-aligned square of side
// `zoneSide` with tags along its edges, so tags that share an x (or y) within `tagTolerance`
// lie on one vertical (or horizontal) edge:
//   - an edge's line fixes the centre's coordinate across it, half a side from the line: on
//     the far side from the viewer when the viewer is more than a side from the estimate
//     (surely outside the zone), else on the side where the current estimate lies (the viewer
//     may be over the zone; the prior must then be within half a side, which one far sighting
//     with gain >= 0.5 ensures for a prior that was within a side);
//   - the tags' extent along the edge bounds the centre's coordinate along it (the edge is one
//     side long, so it must cover every tag seen on it);
//   - lone (or scattered) tags only say that they lie on the zone's boundary: the estimate is
//     moved the least that puts each of them on the boundary of its square.
// The measurement is blended in with `gain` (1: replace). Sightings are in the rover frame
// from the viewer's estimated pose at capture, so the estimate is only as good as that pose.
// Allocation-free; not thread-safe.

#include <cmath>
#include <span>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan {

struct HomeEstimatorOptions {
  double zoneSide = 1.0;      ///< m
  double gain = 0.5;          ///< share of one sighting, 0..1
  double tagTolerance = 0.1;  ///< m
};

class HomeEstimator {
 public:
  explicit HomeEstimator(const HomeEstimatorOptions& options, const Vec2& initial = {0.0, 0.0});

  [[nodiscard]] const Vec2& estimate() const { return estimate_; }
  /// True when `p` lies within the estimated zone square grown by `margin` on each side.
  [[nodiscard]] bool contains(const Vec2& p, double margin = 0.0) const {
    const double h = 0.5 * options_.zoneSide + margin;
    return std::abs(p.x() - estimate_.x()) <= h && std::abs(p.y() - estimate_.y()) <= h;
  }
  /// Folds in the zone tags among `tags` seen from `viewer`; returns false when there were none.
  bool update(const Pose2& viewer, std::span<const TagDetection> tags);
  [[nodiscard]] int updates() const { return updates_; }

 private:
  HomeEstimatorOptions options_;
  Vec2 estimate_;
  int updates_ = 0;
};

}  // namespace swarmplan
