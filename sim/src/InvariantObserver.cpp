#include "swarmplan/sim/InvariantObserver.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "UniformGrid.hpp"
#include "swarmplan/maps/SinCos.hpp"
#include "world/StaticObstacles.hpp"

namespace swarmplan {

namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

std::string point(const Vec2& p) {
  std::ostringstream os;
  os.precision(17);
  os << '(' << p.x() << ", " << p.y() << ')';
  return os.str();
}

bool finite(const Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

const char* stateName(CubeState s) {
  switch (s) {
    case CubeState::Field:
      return "on the field";
    case CubeState::Carried:
      return "carried";
    case CubeState::Collected:
      return "collected";
  }
  return "in no state";
}

}  // namespace

/// The field's walls and rocks as the World's components see them, over the World's own grid
/// (1 m cells over the field's bounds padded by 1 m, World.cpp).
struct InvariantObserver::Geometry {
  const Field* source;
  Field field;
  detail::StaticObstacles statics;

  explicit Geometry(const Field& f)
      : source(&f),
        field(f),
        statics(field, detail::UniformGrid(Box2{field.bounds().min - Vec2(1.0, 1.0),
                                                field.bounds().max + Vec2(1.0, 1.0)},
                                           1.0)) {}
};

std::string describeViolation(const InvariantViolation& v) {
  std::string s = "tick " + std::to_string(v.tick) + " (t = " + fmt(v.time) + " s)";
  if (v.rover >= 0) s += " rover " + std::to_string(v.rover);
  if (v.cube >= 0) s += " cube " + std::to_string(v.cube);
  return s + ": " + v.what;
}

TickTruth TickTruth::of(const World& world) {
  return TickTruth{world.tickCount(), world.now().seconds, &world.rovers(),
                   &world.cubes(),    world.collected(),   world.carried()};
}

InvariantObserver::InvariantObserver(InvariantOptions options) : options_(options) {}
InvariantObserver::~InvariantObserver() = default;

void InvariantObserver::afterTick(const World& world) {
  check(world.field(), world.params(), TickTruth::of(world));
}

void InvariantObserver::fail(const TickTruth& truth, int rover, int cube, std::string what) {
  ++violationCount_;
  if (violations_.size() < options_.maxRecorded)
    violations_.push_back(InvariantViolation{truth.tick, truth.time, rover, cube, std::move(what)});
}

void InvariantObserver::check(const Field& field, const WorldParams& params,
                              const TickTruth& truth) {
  if (!geometry_ || geometry_->source != &field) geometry_ = std::make_unique<Geometry>(field);
  const std::vector<RoverTruth>& rovers = *truth.rovers;
  const std::vector<CubeTruth>& cubes = *truth.cubes;
  const int nRovers = static_cast<int>(rovers.size());
  const int nCubes = static_cast<int>(cubes.size());
  const double radius = params.body.contactRadius;
  ++ticks_;
  roverTicks_ += nRovers;

  // Cubes conserved, each in one state.
  if (cubesTotal_ < 0) cubesTotal_ = nCubes;
  if (nCubes != cubesTotal_)
    fail(truth, -1, -1,
         std::to_string(nCubes) + " cubes, " + std::to_string(cubesTotal_) + " at the start");
  int onField = 0, carried = 0, collected = 0;
  const CollectionZone& zone = geometry_->field.zone();
  for (int c = 0; c < nCubes; ++c) {
    const CubeTruth& cube = cubes[static_cast<std::size_t>(c)];
    if (!finite(cube.position)) {
      fail(truth, -1, c, "position " + point(cube.position) + " is not finite");
      continue;
    }
    switch (cube.state) {
      case CubeState::Carried: {
        ++carried;
        if (cube.carrier < 0 || cube.carrier >= nRovers) {
          fail(truth, -1, c,
               "carried by rover " + std::to_string(cube.carrier) + ", which does not exist");
          break;
        }
        const RoverTruth& r = rovers[static_cast<std::size_t>(cube.carrier)];
        if (r.carriedCube != c)
          fail(truth, cube.carrier, c,
               "carried by this rover, which holds cube " + std::to_string(r.carriedCube));
        const Vec2 gripper = r.pose.position + params.body.gripperReach * headingVector(r.pose.yaw);
        const double off = (cube.position - gripper).norm();
        if (!(off <= options_.gripperTolerance))
          fail(truth, cube.carrier, c,
               "carried at " + point(cube.position) + ", " + fmt(off) +
                   " m from the rover's gripper point " + point(gripper));
        break;
      }
      case CubeState::Field:
      case CubeState::Collected: {
        if (cube.state == CubeState::Field)
          ++onField;
        else
          ++collected;
        if (cube.carrier != -1)
          fail(truth, cube.carrier, c,
               std::string(stateName(cube.state)) + " but names carrier " +
                   std::to_string(cube.carrier));
        if (!geometry_->field.contains(cube.position))
          fail(truth, -1, c,
               std::string(stateName(cube.state)) + " at " + point(cube.position) +
                   ", outside the field's free area (beyond a wall or in a rock)");
        if ((cube.state == CubeState::Collected) != zone.contains(cube.position))
          fail(truth, -1, c,
               std::string(stateName(cube.state)) + " at " + point(cube.position) + ", which is " +
                   (zone.contains(cube.position) ? "inside" : "outside") + " the zone");
        break;
      }
      default:
        fail(truth, -1, c,
             "in no known state (" + std::to_string(static_cast<int>(cube.state)) + ")");
    }
  }
  if (onField + carried + collected != nCubes)
    fail(truth, -1, -1,
         std::to_string(onField) + " on the field + " + std::to_string(carried) + " carried + " +
             std::to_string(collected) + " collected != " + std::to_string(nCubes) + " cubes");
  if (collected != truth.collected)
    fail(truth, -1, -1,
         std::to_string(collected) + " cubes collected, the World counts " +
             std::to_string(truth.collected));
  if (carried != truth.carried)
    fail(truth, -1, -1,
         std::to_string(carried) + " cubes carried, the World counts " +
             std::to_string(truth.carried));

  // Rovers: finite, in the free area, clear of walls and rocks, holding only their own cube.
  for (int i = 0; i < nRovers; ++i) {
    const RoverTruth& r = rovers[static_cast<std::size_t>(i)];
    if (!finite(r.pose.position) || !std::isfinite(r.pose.yaw) ||
        !std::isfinite(r.linearVelocity) || !std::isfinite(r.angularVelocity)) {
      fail(truth, i, -1,
           "pose " + point(r.pose.position) + " yaw " + fmt(r.pose.yaw) + " velocities (" +
               fmt(r.linearVelocity) + ", " + fmt(r.angularVelocity) + ") are not finite");
      continue;
    }
    if (!geometry_->field.contains(r.pose.position))
      fail(truth, i, -1, "centre " + point(r.pose.position) + " is outside the field's free area");
    else if (!geometry_->statics.clearOf(r.pose.position, radius - options_.contactTolerance))
      fail(truth, i, -1,
           "disc at " + point(r.pose.position) + " reaches more than " +
               fmt(options_.contactTolerance) + " m into a wall or rock");
    if (r.carriedCube >= 0) {
      if (r.carriedCube >= nCubes)
        fail(truth, i, r.carriedCube, "holds a cube that does not exist");
      else if (cubes[static_cast<std::size_t>(r.carriedCube)].state != CubeState::Carried ||
               cubes[static_cast<std::size_t>(r.carriedCube)].carrier != i)
        fail(truth, i, r.carriedCube,
             std::string("holds a cube that is ") +
                 stateName(cubes[static_cast<std::size_t>(r.carriedCube)].state) + " by rover " +
                 std::to_string(cubes[static_cast<std::size_t>(r.carriedCube)].carrier));
    }
  }
}

}  // namespace swarmplan
