#pragma once
// CubeStore: every cube's truth (on the field, carried, collected) and the cubes on the ground
// binned for the camera, the gripper and the pusher, with the score kept as cubes change state.
// A cube is Collected when its centre is inside the collection zone and it is not carried.
// Keeps a pointer to the field, which must outlive it. Not thread-safe.

#include <vector>

#include "../PackedBins.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/sim/WorldState.hpp"

namespace swarmplan::detail {

class CubeStore {
 public:
  CubeStore() = default;
  /// Cubes on the ground at `positions`, binned in the cells of `grid`; throws InputError for a
  /// cube outside the field's free area.
  CubeStore(const Field& field, const UniformGrid& grid, const std::vector<Vec2>& positions);

  [[nodiscard]] const std::vector<CubeTruth>& cubes() const { return cubes_; }
  [[nodiscard]] const Vec2& position(int c) const { return cubes_[c].position; }
  [[nodiscard]] int collected() const { return collected_; }
  [[nodiscard]] int carried() const { return carried_; }

  /// Puts cube c on the ground at p (dropped, pushed or placed); Collected when p is in the zone.
  void setOnGround(int c, const Vec2& p);
  /// Cube c leaves the ground: carried by `rover`, held at `at`.
  void pickUp(int c, int rover, const Vec2& at);
  /// Moves a carried cube with its carrier's gripper.
  void moveCarried(int c, const Vec2& at) { cubes_[c].position = at; }
  /// True when no other cube on the ground has its centre nearer than `size` to p.
  [[nodiscard]] bool clearOfOthers(int c, const Vec2& p, double size) const;
  /// Calls f(index, position) for every cube on the ground binned in a cell overlapping
  /// [lo, hi], in the bins' deterministic order. f must not move cubes.
  template <class F>
  void forEachOnGround(const Vec2& lo, const Vec2& hi, F&& f) const {
    bins_.forEach(lo, hi, f);
  }

 private:
  const Field* field_ = nullptr;
  std::vector<CubeTruth> cubes_;
  PackedBins bins_;
  int collected_ = 0;
  int carried_ = 0;
};

}  // namespace swarmplan::detail
