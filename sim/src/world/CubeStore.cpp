#include "CubeStore.hpp"

#include <sstream>
#include <string>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::detail {

namespace {
std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

CubeStore::CubeStore(const Field& field, const UniformGrid& grid,
                     const std::vector<Vec2>& positions)
    : field_(&field), bins_(grid, static_cast<int>(positions.size())) {
  cubes_.resize(positions.size());
  for (std::size_t c = 0; c < positions.size(); ++c) {
    if (!field.contains(positions[c]))
      throw InputError("world: cube " + std::to_string(c) + " (" + fmt(positions[c].x()) + ", " +
                       fmt(positions[c].y()) + ") is outside the free area");
    setOnGround(static_cast<int>(c), positions[c]);
  }
}

void CubeStore::setOnGround(int c, const Vec2& p) {
  CubeTruth& cube = cubes_[c];
  if (cube.state == CubeState::Collected) --collected_;
  if (cube.state == CubeState::Carried && cube.carrier >= 0) --carried_;
  cube.position = p;
  cube.carrier = -1;
  cube.state = field_->zone().contains(p) ? CubeState::Collected : CubeState::Field;
  if (cube.state == CubeState::Collected) ++collected_;
  if (bins_.contains(c))
    bins_.move(c, p);
  else
    bins_.insert(c, p);
}

void CubeStore::pickUp(int c, int rover, const Vec2& at) {
  CubeTruth& cube = cubes_[c];
  if (cube.state == CubeState::Collected) --collected_;
  bins_.remove(c);
  cube.state = CubeState::Carried;
  cube.carrier = rover;
  cube.position = at;
  ++carried_;
}

bool CubeStore::clearOfOthers(int c, const Vec2& p, double s) const {
  bool clear = true;
  bins_.forEach(p - Vec2(s, s), p + Vec2(s, s), [&](int other, const Vec2& at) {
    if (clear && other != c && (at - p).squaredNorm() < s * s) clear = false;
  });
  return clear;
}

}  // namespace swarmplan::detail
