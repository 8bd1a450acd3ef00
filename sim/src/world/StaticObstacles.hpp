#pragma once
// StaticObstacles: the field's walls and rocks as the World's components query them: is a disc
// clear of them, can a disc travel a segment, push a disc out of them. Field frame, metres.
// Free space is the field's free area (left of every edge). Keeps a pointer to the field, which
// must outlive it. Not thread-safe (the edge grid's visit marks).

#include "../StaticEdgeGrid.hpp"
#include "../UniformGrid.hpp"
#include "swarmplan/maps/Field.hpp"

namespace swarmplan::detail {

class StaticObstacles {
 public:
  StaticObstacles() = default;
  /// Buckets the field's edges into the cells of `grid`.
  StaticObstacles(const Field& field, const UniformGrid& grid);

  [[nodiscard]] const Field& field() const { return *field_; }
  [[nodiscard]] StaticEdgeGrid& edges() { return edges_; }
  [[nodiscard]] bool contains(const Vec2& p) const { return field_->contains(p); }
  /// True when surely no wall or rock is within h of p (h up to half a cell; false: maybe).
  [[nodiscard]] bool noneNear(const Vec2& p, double h) const { return edges_.noneNear(p, h); }

  /// True when the disc (p, radius) overlaps no wall or rock edge.
  [[nodiscard]] bool clearOf(const Vec2& p, double radius);
  /// True when a disc of `radius` moving from `from` to `to` crosses no edge and ends clear.
  [[nodiscard]] bool freeSegment(const Vec2& from, const Vec2& to, double radius);
  /// Pushes the disc (p, radius) out of the walls and rocks it overlaps, along their normals,
  /// in up to a few passes; sets `wall` or `rock` for each kind it touched. Returns whether p
  /// ends inside the field and clear.
  bool resolve(Vec2& p, double radius, bool& wall, bool& rock);

 private:
  const Field* field_ = nullptr;
  StaticEdgeGrid edges_;
};

}  // namespace swarmplan::detail
