#include "swarmplan/sim/World.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#if defined(__GLIBC__)
#include <math.h>  // sincos
#endif
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "LinkedBins.hpp"
#include "PointBins.hpp"
#include "SensorModels.hpp"
#include "SonarRays.hpp"
#include "StaticEdgeGrid.hpp"
#include "UniformGrid.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/sim/PinholeCamera.hpp"
#include "swarmplan/sim/SimBus.hpp"
#include "swarmplan/sim/SimRoverIO.hpp"

namespace swarmplan {

namespace {

using detail::EdgeKind;

// Tolerances: time comparisons absorb the rounding of k * tick; geometric ones absorb the
// rounding of a push-out so that "touching" is not counted as a new contact.
constexpr double kTimeEps = 1e-9;
constexpr double kContactEps = 1e-9;
constexpr int kContactIterations = 8;
constexpr int kStaticPasses = 4;
// Spots tried on each side of a pushed cube's exit point before it may touch another cube.
constexpr int kPushLanes = 8;

/// (cos, sin) of yaw. glibc's sincos runs the code of its sin and cos, so one call gives
/// bitwise their values (GCC merges such pairs itself where it sees both).
Vec2 heading(double yaw) {
#if defined(__GLIBC__)
  double s, c;
  ::sincos(yaw, &s, &c);
  return Vec2(c, s);
#else
  return Vec2(std::cos(yaw), std::sin(yaw));
#endif
}
/// A pose's frame with its cosine and sine computed once, for many points.
struct RoverFrame {
  Vec2 origin;
  double c, s;
  explicit RoverFrame(const Pose2& pose)
      : origin(pose.position), c(std::cos(pose.yaw)), s(std::sin(pose.yaw)) {}
  /// From a heading already known as a unit vector (saves a sincos).
  RoverFrame(const Vec2& position, const Vec2& unitHeading)
      : origin(position), c(unitHeading.x()), s(unitHeading.y()) {}
  [[nodiscard]] Vec2 toLocal(const Vec2& p) const {
    const Vec2 d = p - origin;
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }
};

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void requireNonNegative(double v, const char* name) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw InputError(std::string(name) + ": must be a finite value >= 0, got " + fmt(v));
}
void requirePositive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(std::string(name) + ": must be a finite value > 0, got " + fmt(v));
}

// Messages name the parameters as ParameterTable does (WorldParams::describe).
void validate(const WorldParams& p) {
  requirePositive(p.tick, "world.tick");
  requireNonNegative(p.traceInterval, "world.trace_interval");
  requirePositive(p.body.length, "body.length");
  requirePositive(p.body.width, "body.width");
  requirePositive(p.body.wheelbase, "body.wheelbase");
  requirePositive(p.body.contactRadius, "body.contact_radius");
  requireNonNegative(p.body.maxSpeed, "body.max_speed");
  requireNonNegative(p.body.maxTurnRate, "body.max_turn_rate");
  requireNonNegative(p.body.gripperReach, "body.gripper_reach");
  requireNonNegative(p.body.graspRadius, "body.grasp_radius");
  requireNonNegative(p.sonar.minRange, "sonar.min_range");
  requirePositive(p.sonar.maxRange, "sonar.max_range");
  if (p.sonar.minRange > p.sonar.maxRange)
    throw InputError("sonar.min_range: must not exceed sonar.max_range (" +
                     fmt(p.sonar.minRange) + " > " + fmt(p.sonar.maxRange) + ")");
  if (!(p.sonar.halfCone > 0.0 && p.sonar.halfCone < 0.5 * kPi))
    throw InputError("sonar.half_cone: must be in (0, pi/2), got " + fmt(p.sonar.halfCone));
  requireNonNegative(p.sonar.noiseSigma, "sonar.noise_sigma");
  requireNonNegative(p.sonar.rate, "sonar.rate");
  requireNonNegative(p.camera.rate, "camera.rate");
  requireNonNegative(p.camera.latency, "camera.latency");
  requireNonNegative(p.camera.nearRange, "camera.near_range");
  if (p.camera.farRange < p.camera.nearRange)
    throw InputError("camera.far_range: must not be below camera.near_range, got " +
                     fmt(p.camera.farRange));
  if (!(p.camera.horizontalFov > 0.0 && p.camera.horizontalFov < kPi))
    throw InputError("camera.horizontal_fov: must be in (0, pi), got " +
                     fmt(p.camera.horizontalFov));
  requirePositive(p.camera.zoneTagSpacing, "camera.zone_tag_spacing");
  requireNonNegative(p.gripper.closeTime, "gripper.close_time");
  requireNonNegative(p.gripper.liftTime, "gripper.lift_time");
  requireNonNegative(p.gripper.openTime, "gripper.open_time");
  if (!(p.gripper.successProbability >= 0.0 && p.gripper.successProbability <= 1.0))
    throw InputError("gripper.success_probability: must be in [0, 1], got " +
                     fmt(p.gripper.successProbability));
  requireNonNegative(p.gps.rate, "gps.rate");
  requireNonNegative(p.gps.noiseSigma, "gps.noise_sigma");
  requireNonNegative(p.gps.driftSigma, "gps.drift_sigma");
  requireNonNegative(p.gps.driftTau, "gps.drift_tau");
  requireNonNegative(p.imu.rate, "imu.rate");
  requireNonNegative(p.imu.yawNoiseSigma, "imu.yaw_noise_sigma");
  requireNonNegative(p.imu.yawDriftRate, "imu.yaw_drift_rate");
  requireNonNegative(p.odometry.linearNoise, "odometry.linear_noise");
  requireNonNegative(p.odometry.angularNoise, "odometry.angular_noise");
  requirePositive(p.cubes.size, "cubes.size");
}

const BusParams& validatedBus(const WorldParams& p) {
  validate(p);
  return p.bus;
}

/// A sensor that fires at `rate` Hz from t = 0; rate 0 never fires.
struct Schedule {
  double period = 0.0;
  double next = 0.0;
  explicit Schedule(double rate = 0.0)
      : period(rate > 0.0 ? 1.0 / rate : 0.0),
        next(rate > 0.0 ? 0.0 : std::numeric_limits<double>::infinity()) {}
  bool due(double now) {
    if (now + kTimeEps < next) return false;
    next += period;
    if (next <= now + kTimeEps) next = now + period;  // never fall behind by more than a period
    return true;
  }
};

/// The simulator-side state of one rover besides its truth and its RoverIO.
struct RoverSim {
  Rng sensorRng;
  Rng gripperRng;
  Rng hazardRng;
  double yawRateBias = 0.0;  ///< imu.yaw_rate_bias_rate's walk
  bool onPile = false;       ///< a pile was under the body at the last push
  double gpsOutageUntil = -1.0;  ///< s, no fixes before this
  double stuckSince = 0.0;       ///< s stuck on the current pile
  Schedule sonar, camera, gps, imu;
  detail::GpsDrift gpsDrift;
  detail::ImuBias imuBias;
  Pose2 odometryPose;
  Pose2 previous;  ///< pose at the start of this tick's integration
  // Camera frames captured and not yet delivered: a ring reused frame after frame.
  std::vector<CameraFrame> pending;
  std::size_t pendingHead = 0, pendingCount = 0;
  // Gripper.
  GripperState gripper = GripperState::Open;
  double gripperSince = 0.0;
  bool grabDecided = false;

  RoverSim(std::uint64_t seed, int index, const WorldParams& p)
      : sensorRng(seed, RngCategory::Sensors, static_cast<std::uint64_t>(index)),
        gripperRng(seed, RngCategory::Gripper, static_cast<std::uint64_t>(index)),
        hazardRng(seed, RngCategory::Hazards, static_cast<std::uint64_t>(index)),
        sonar(p.sonar.rate),
        camera(p.camera.rate),
        gps(p.gps.rate),
        imu(p.imu.rate) {}
};

}  // namespace

struct World::Impl {
  Field field;
  WorldParams params;
  std::uint64_t seed;
  std::vector<RoverTruth> truth;
  std::vector<CubeTruth> cubes;
  std::vector<RoverSim> sim;
  // (cos, sin) of each rover's true yaw (truth[i].pose.yaw) and of its yaw at the start of the
  // tick's integration (sim[i].previous.yaw), kept in step with them: bitwise what heading()
  // would return, computed once instead of in every phase.
  std::vector<Vec2> fwd, prevFwd;
  SimBus bus;
  std::vector<SimRoverIO> io;
  std::vector<std::unique_ptr<Controller>> controllers;
  std::vector<WorldObserver*> observers;
  std::vector<RoverFailure> failures;  ///< sorted by time; applied from the front
  std::size_t nextFailure = 0;

  detail::UniformGrid staticGrid;
  detail::StaticEdgeGrid edges;
  detail::PointBins roverBins;
  detail::LinkedBins cubeBins;
  // Contact candidates: rovers by current position in cells of at least the candidate distance,
  // as per-cell lists (head per cell, next per rover), emptied again after each use.
  detail::UniformGrid contactGrid;
  std::vector<int> contactHead, contactNext, contactCell, contactColumn, contactRow;
  std::vector<std::pair<int, int>> contactFound;  ///< (bin cell, j) for one rover
  std::vector<Vec2> zoneTags;
  // Sonar geometry relative to the heading (cos, sin pairs), fixed for a run.
  double sonarDirs[3][4] = {};  ///< per cone: left ray (cos, sin), right ray (cos, sin)
  std::array<std::array<double, 2>, 9> sonarArc{};  ///< samples along the outer arc
  double sonarArcPad = 0.0;     ///< sagitta between arc samples
  double sonarAims[3][2] = {};  ///< per cone: aim (cos, sin)
  /// The ray model (sonar.rays > 0): per sonar, each ray's direction relative to the heading.
  std::array<std::vector<Vec2>, 3> sonarRays;
  double cameraTanHalfFov = 0.0;
  // The pinhole model (camera.pinhole): the camera, and what it covers in the rover frame on
  // the plane of the cubes' tops (the coverage footprint) and the box of candidate tags.
  std::optional<PinholeCamera> pinhole;
  std::array<Vec2, 4> pinholeFootprint{};
  Vec2 pinholeLo{0.0, 0.0}, pinholeHi{0.0, 0.0};
  double cameraZoneReach = 0.0;  ///< a frame may see a zone tag only this near the zone's centre
  detail::GpsDrift::Step gpsStep;  ///< the drift's factors over one GPS period

  long ticks = 0;
  int collected = 0;
  int carried = 0;
  ContactCounts contacts;

  // Scratch buffers reused every tick (no allocation once warm).
  std::vector<std::pair<int, int>> pairs;
  std::vector<int> scratchCubes;
  std::vector<std::uint8_t> touchedWall, touchedRock;
  struct SonarCell {
    double dist;  ///< from the sonar apex to the cell
    int cx, cy;
  };
  std::vector<SonarCell> sonarCells;
  /// Per column (x) or row (y) of a sonar query: the terms of its cells' tests.
  struct SonarAxis {
    double centre;  ///< cell centre minus the apex along this axis
    double square;  ///< max(|centre| - halfCell, 0)^2
    double right;   ///< this axis's product in cross(wedgeRight, centre)
    double left;    ///< this axis's product in cross(centre, wedgeLeft)
    bool border;    ///< a border column or row of the grid
  };
  std::vector<SonarAxis> sonarCols, sonarRows;
  std::vector<CameraCapture> captures;  ///< this tick's camera footprints

  Impl(Field f, const WorldParams& p, std::vector<Pose2> starts, std::vector<Vec2> cubePositions,
       std::uint64_t s);

  [[nodiscard]] double now() const { return static_cast<double>(ticks) * params.tick; }
  [[nodiscard]] Vec2 gripperPoint(int i) const {
    const Pose2& pose = truth[i].pose;
    return pose.position + params.body.gripperReach * fwd[static_cast<std::size_t>(i)];
  }

  void tick();
  void applyFailures(double t);
  void sense(double t);
  void senseSonar(int i, double t);
  void captureFrame(int i, double t);
  void capturePinholeFrame(int i, CameraFrame& f);
  void senseSonarRays(int i, double t);
  bool detected(int i);
  void control(double t);
  void act(double t, double tEnd);
  void decideGrab(int i);
  void release(int i);
  void integrate(double dt);
  void resolveContacts();
  bool resolveStatic(Vec2& p, bool& wall, bool& rock);
  bool clearOfStatic(const Vec2& p, double radius);
  bool freeSegment(const Vec2& from, const Vec2& to, double radius);
  void pushCubes();
  void moveGroundCube(int c, const Vec2& p);
  bool clearOfCubes(int c, const Vec2& p);
  void updateOdometryAndCarried();
  void setCubeOnGround(int c, const Vec2& p);
};

World::Impl::Impl(Field f, const WorldParams& p, std::vector<Pose2> starts,
                  std::vector<Vec2> cubePositions, std::uint64_t s)
    : field(std::move(f)),
      params(p),
      seed(s),
      bus(validatedBus(p), s, static_cast<int>(starts.size())) {
  const int n = static_cast<int>(starts.size());
  const Box2 box{field.bounds().min - Vec2(1.0, 1.0), field.bounds().max + Vec2(1.0, 1.0)};
  // Static edges and cubes: 1 m cells (a contact touches <= 4, the camera footprint <= 4).
  // Rovers: cells of at least 4 contact radii so a contact query spans at most 2 x 2 cells
  // and the per-tick rebuild stays cheap at low density.
  staticGrid = detail::UniformGrid(box, 1.0);
  {
    const SonarParams& sp = params.sonar;
    const double aims[3] = {sp.sideAngle, 0.0, -sp.sideAngle};
    cameraTanHalfFov = std::tan(0.5 * params.camera.horizontalFov);
    cameraZoneReach = params.camera.farRange * std::sqrt(1.0 + cameraTanHalfFov * cameraTanHalfFov) +
                      0.75 * field.zone().side;
    if (sp.rays > 0) {
      for (int k = 0; k < 3; ++k)
        for (int ray = 0; ray < sp.rays; ++ray) {
          const double offset =
              sp.rays == 1 ? 0.0
                           : sp.raySpread * (2.0 * ray / static_cast<double>(sp.rays - 1) - 1.0);
          sonarRays[static_cast<std::size_t>(k)].push_back(
              Vec2(std::cos(aims[k] + offset), std::sin(aims[k] + offset)));
        }
    }
    if (params.camera.pinhole) {
      pinhole.emplace(params.camera);
      pinholeFootprint = pinhole->footprint(0.5 * params.cubes.size);
      // Candidates: the footprints on the ground (nest tags) and on the cubes' tops, padded by a
      // tag's half-diagonal.
      const std::array<Vec2, 4> ground = pinhole->footprint(0.0);
      pinholeLo = pinholeHi = ground[0];
      const std::array<const std::array<Vec2, 4>*, 2> rings = {&ground, &pinholeFootprint};
      for (const auto* ring : rings)
        for (const Vec2& c : *ring) {
          pinholeLo = pinholeLo.cwiseMin(c);
          pinholeHi = pinholeHi.cwiseMax(c);
        }
      const double pad = std::max(params.camera.cubeTagSize, params.camera.zoneTagSize);
      pinholeLo -= Vec2(pad, pad);
      pinholeHi += Vec2(pad, pad);
      cameraZoneReach = std::max(pinholeHi.norm(), pinholeLo.norm()) + 0.75 * field.zone().side;
    }
    gpsStep = detail::GpsDrift::step(Schedule(params.gps.rate).period, params.gps.driftSigma,
                                     params.gps.driftTau);
    for (int k = 0; k < 3; ++k) {
      sonarAims[k][0] = std::cos(aims[k]);
      sonarAims[k][1] = std::sin(aims[k]);
      sonarDirs[k][0] = std::cos(aims[k] + sp.halfCone);
      sonarDirs[k][1] = std::sin(aims[k] + sp.halfCone);
      sonarDirs[k][2] = std::cos(aims[k] - sp.halfCone);
      sonarDirs[k][3] = std::sin(aims[k] - sp.halfCone);
    }
    const double low = -sp.sideAngle - sp.halfCone;
    const double step = 2.0 * (sp.sideAngle + sp.halfCone) / (sonarArc.size() - 1);
    for (std::size_t k = 0; k < sonarArc.size(); ++k)
      sonarArc[k] = {std::cos(low + k * step), std::sin(low + k * step)};
    sonarArcPad = sp.maxRange * (1.0 - std::cos(0.5 * step));
  }
  edges = detail::StaticEdgeGrid(field, staticGrid);
  // The sonar's box reaches maxRange plus its pad from the apex (senseSonar).
  edges.prepareReach(params.sonar.maxRange + sonarArcPad + params.body.contactRadius + 1e-3);
  roverBins = detail::PointBins(
      detail::UniformGrid(box, std::max(2.0, 4.0 * params.body.contactRadius)));
  cubeBins = detail::LinkedBins(staticGrid, static_cast<int>(cubePositions.size()));
  // 1 % above the candidate distance of resolveContacts (2.5 contact radii) absorbs rounding;
  // coarser in a huge field so that the grid stays within about a million cells.
  contactGrid = detail::UniformGrid(
      box, std::max(2.5 * params.body.contactRadius * 1.01, box.size().maxCoeff() / 1024.0));
  contactHead.assign(static_cast<std::size_t>(contactGrid.cellCount()), -1);
  contactNext.assign(starts.size(), -1);
  contactCell.assign(starts.size(), 0);
  contactColumn.assign(starts.size(), 0);
  contactRow.assign(starts.size(), 0);

  truth.resize(static_cast<std::size_t>(n));
  sim.reserve(static_cast<std::size_t>(n));
  io.reserve(static_cast<std::size_t>(n));
  const std::size_t ring =
      static_cast<std::size_t>(std::ceil(params.camera.latency * params.camera.rate)) + 2;
  for (int i = 0; i < n; ++i) {
    const Pose2& start = starts[static_cast<std::size_t>(i)];
    if (!field.contains(start.position) ||
        !clearOfStatic(start.position, params.body.contactRadius - kContactEps))
      throw InputError("world: start pose " + std::to_string(i) + " (" + fmt(start.position.x()) +
                       ", " + fmt(start.position.y()) + ") overlaps a wall or rock or is outside");
    truth[i].pose = Pose2{start.position, wrapAngle(start.yaw)};
    sim.emplace_back(seed, i, params);
    RoverSim& r = sim.back();
    r.odometryPose = truth[i].pose;
    r.previous = truth[i].pose;
    fwd.push_back(heading(truth[i].pose.yaw));
    prevFwd.push_back(fwd.back());
    r.pending.resize(ring);
    r.gpsDrift.start(r.sensorRng, params.gps.driftSigma);
    if (params.imu.yawOffsetSigma > 0.0)  // the calibration error: a constant part of the bias
      r.imuBias.value = r.hazardRng.normal(0.0, params.imu.yawOffsetSigma);
    io.emplace_back(RoverId{i}, n, &bus);
  }
  touchedWall.assign(static_cast<std::size_t>(n), 0);
  touchedRock.assign(static_cast<std::size_t>(n), 0);

  cubes.resize(cubePositions.size());
  for (std::size_t c = 0; c < cubePositions.size(); ++c) {
    if (!field.contains(cubePositions[c]))
      throw InputError("world: cube " + std::to_string(c) + " (" + fmt(cubePositions[c].x()) +
                       ", " + fmt(cubePositions[c].y()) + ") is outside the free area");
    setCubeOnGround(static_cast<int>(c), cubePositions[c]);
  }

  // Zone tags every zoneTagSpacing along the zone's four edges, starting at each corner; or
  // (zoneTagRows > 0) the cells of a zoneTagSpacing grid within zoneTagRows cells of the edge.
  const Ring zoneRing = field.zone().ring();
  if (params.camera.zoneTagRows > 0) {
    const CollectionZone& zone = field.zone();
    const double pitch = params.camera.zoneTagSpacing;
    const int cells = std::max(1, static_cast<int>(std::floor(zone.side / pitch + 1e-9)));
    const int rows = params.camera.zoneTagRows;
    const double first = -0.5 * (cells - 1) * pitch;
    for (int a = 0; a < cells; ++a)
      for (int b = 0; b < cells; ++b) {
        const int edgeDistance = std::min({a, b, cells - 1 - a, cells - 1 - b});
        if (edgeDistance < rows)
          zoneTags.push_back(zone.centre + Vec2(first + a * pitch, first + b * pitch));
      }
  }
  for (std::size_t k = 0; k < zoneRing.size() && params.camera.zoneTagRows == 0; ++k) {
    const Vec2& a = zoneRing[k];
    const Vec2& b = zoneRing[(k + 1) % zoneRing.size()];
    const double len = (b - a).norm();
    for (double s = 0.0; s < len - 1e-9; s += params.camera.zoneTagSpacing)
      zoneTags.push_back(a + (s / len) * (b - a));
  }
  roverBins.rebuild(n, [&](int i) { return truth[i].pose.position; });
}

void World::Impl::setCubeOnGround(int c, const Vec2& p) {
  CubeTruth& cube = cubes[c];
  if (cube.state == CubeState::Collected) --collected;
  if (cube.state == CubeState::Carried && cube.carrier >= 0) --carried;
  cube.position = p;
  cube.carrier = -1;
  cube.state = field.zone().contains(p) ? CubeState::Collected : CubeState::Field;
  if (cube.state == CubeState::Collected) ++collected;
  if (cubeBins.contains(c)) cubeBins.move(c, p);
  else cubeBins.insert(c, p);
}

void World::Impl::tick() {
  if (controllers.size() != truth.size())
    throw InputError("world: setControllers() must give one controller per rover (" +
                     std::to_string(truth.size()) + ") before the first tick");
  const double t = now();
  const double dt = params.tick;
  captures.clear();
  applyFailures(t);
  sense(t);
  control(t);
  act(t, t + dt);
  integrate(dt);
  resolveContacts();
  if (params.pushCubes) pushCubes();
  updateOdometryAndCarried();
  ++ticks;
  applyFailures(now());  // so that the state at time `at` already shows the rover stopped
  roverBins.rebuild(static_cast<int>(truth.size()), [&](int i) { return truth[i].pose.position; });
}

void World::Impl::applyFailures(double t) {
  while (nextFailure < failures.size() && failures[nextFailure].at <= t + kTimeEps) {
    const int i = failures[nextFailure++].rover;
    RoverTruth& rt = truth[static_cast<std::size_t>(i)];
    if (rt.stopped) continue;
    rt.stopped = true;
    rt.linearVelocity = 0.0;
    rt.angularVelocity = 0.0;
    io[static_cast<std::size_t>(i)].drive(VelocityCommand{});
    (void)io[static_cast<std::size_t>(i)].takeGripCommand();
  }
}

// ---------------------------------------------------------------------------------- sense

void World::Impl::sense(double t) {
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i) {
    RoverSim& r = sim[i];
    SimRoverIO& rio = io[i];
    const RoverTruth& rt = truth[i];
    rio.setNow(SimTime{t});
    if (rt.stopped) {
      rio.beginInbox(SimTime{t});  // unread, so the bus can drop what it holds for this rover
      continue;
    }

    OdometryReading& odo = rio.odometryReading();
    odo.pose = r.odometryPose;
    odo.stamp = SimTime{t};

    if (r.imu.due(t)) {
      // The bias starts at 0 on the first reading and walks between readings.
      if (t > 0.0) r.imuBias.advance(r.sensorRng, r.imu.period, params.imu.yawDriftRate);
      ImuReading& imu = rio.imuReading();
      imu.yaw = wrapAngleFast(rt.pose.yaw + r.imuBias.value +
                        (params.imu.yawNoiseSigma > 0.0
                             ? r.sensorRng.normal(0.0, params.imu.yawNoiseSigma)
                             : 0.0));
      imu.yawRate = rt.angularVelocity;
      if (params.imu.yawRateBiasRate > 0.0) {
        if (t > 0.0) r.yawRateBias += r.sensorRng.normal(0.0, params.imu.yawRateBiasRate *
                                                                  std::sqrt(r.imu.period));
        imu.yawRate += r.yawRateBias;
      }
      if (params.imu.yawRateNoiseSigma > 0.0)
        imu.yawRate += r.sensorRng.normal(0.0, params.imu.yawRateNoiseSigma);
      imu.stamp = SimTime{t};
    }
    // An outage (gps.outage_rate) starts at a due fix and lasts outage_duration: no fixes.
    const bool gpsDue = r.gps.due(t);
    if (gpsDue && params.gps.outageRate > 0.0 && t >= r.gpsOutageUntil &&
        r.hazardRng.bernoulli(1.0 - std::exp(-params.gps.outageRate * r.gps.period)))
      r.gpsOutageUntil = t + params.gps.outageDuration;
    if (gpsDue) {
      if (t > 0.0) r.gpsDrift.advance(r.sensorRng, gpsStep);
    }
    if (gpsDue && t >= r.gpsOutageUntil) {
      const double s = params.gps.noiseSigma;
      const double sy = params.gps.noiseSigmaY >= 0.0 ? params.gps.noiseSigmaY : s;
      Vec2 noise(0.0, 0.0);
      if (sy == s) {
        if (s > 0.0) noise = Vec2(r.sensorRng.normal(0.0, s), r.sensorRng.normal(0.0, s));
      } else {
        if (s > 0.0) noise.x() = r.sensorRng.normal(0.0, s);
        if (sy > 0.0) noise.y() = r.sensorRng.normal(0.0, sy);
      }
      rio.setGps(GpsFix{rt.pose.position + r.gpsDrift.value + noise, SimTime{t}});
    }
    if (r.sonar.due(t)) {
      if (params.sonar.rays > 0) senseSonarRays(i, t);
      else senseSonar(i, t);
    }
    if (r.camera.due(t)) captureFrame(i, t);
    // Deliver the frames whose latency has passed, oldest first.
    while (r.pendingCount > 0) {
      CameraFrame& f = r.pending[r.pendingHead];
      if (f.captured.seconds + params.camera.latency > t + kTimeEps) break;
      rio.cameraFrame().captured = f.captured;
      // A swap, not a copy: the slot is free now and the next capture into it clears it.
      rio.cameraFrame().tags.swap(f.tags);
      if (++r.pendingHead == r.pending.size()) r.pendingHead = 0;
      --r.pendingCount;
    }
    rio.setGripper(r.gripper);
    rio.beginInbox(SimTime{t});
  }
}

void World::Impl::senseSonar(int i, double t) {
  const SonarParams& sp = params.sonar;
  const Pose2& pose = truth[i].pose;
  // One sincos per reading: every direction below is a fixed offset from the heading, rotated.
  const Vec2 fwd = this->fwd[static_cast<std::size_t>(i)];
  auto rotate = [&](double c, double s) {
    return Vec2(fwd.x() * c - fwd.y() * s, fwd.x() * s + fwd.y() * c);
  };
  const Vec2 apex = pose.position + sp.mountOffset * fwd;
  detail::SonarCone cones[3];
  for (int k = 0; k < 3; ++k) {
    cones[k].apex = apex;
    cones[k].aim = rotate(sonarAims[k][0], sonarAims[k][1]);
    cones[k].left = rotate(sonarDirs[k][0], sonarDirs[k][1]);
    cones[k].right = rotate(sonarDirs[k][2], sonarDirs[k][3]);
  }

  // Bounding box of the three sectors: the apex plus points sampled along the arc, inflated by
  // the arc's sagitta between samples and by a rover body (others are seen as discs).
  Vec2 lo = apex, hi = apex;
  for (const auto& off : sonarArc) {
    const Vec2 q = apex + sp.maxRange * rotate(off[0], off[1]);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double r = params.body.contactRadius;
  const double pad = sonarArcPad + r + 1e-6;
  lo -= Vec2(pad, pad);
  hi += Vec2(pad, pad);
  // A rover farther than this from the apex cannot be within range of any cone.
  const double reach2 = (sp.maxRange + r) * (sp.maxRange + r);
  const bool conesFaceForward = sp.sideAngle + sp.halfCone < 0.5 * kPi;
  // With the side cones at +-sideAngle (>= 0) and all cones facing forward, their union lies in
  // the wedge between cone 0's left ray and cone 2's right ray (under 180 degrees).
  const bool wedge = conesFaceForward && sp.sideAngle >= 0.0 && sp.halfCone >= 0.0;
  const Vec2 wedgeLeft = cones[0].left, wedgeRight = cones[2].right;
  const double wedgePad = r + 1e-6;

  double best[3] = {detail::kNoHit, detail::kNoHit, detail::kNoHit};
  if (!edges.noneWithin(apex)) {  // far from walls and rocks: nothing to query
    edges.forEach(lo, hi, [&](const detail::Edge& e) {
      for (int k = 0; k < 3; ++k)
        best[k] = std::min(best[k], detail::coneSegmentDistance(cones[k], e.a, e.b));
    });
  }
  // The bins were rebuilt after this tick's integration and contacts, so their positions are
  // the rovers' current ones.
  const double r2 = r * r;
  auto seeRover = [&](int j, const Vec2& other) {
    if (j == i) return;
    const Vec2 q = other - apex;
    const double d2 = q.squaredNorm();
    if (d2 > reach2) return;
    // cross(cones[2].right, q) and cross(q, cones[0].left), as the wedge test computes them.
    double wedgeRightCross = 0.0, wedgeLeftCross = 0.0;
    if (wedge) {
      wedgeRightCross = cross(wedgeRight, q);
      wedgeLeftCross = cross(q, wedgeLeft);
      // Beyond either outer ray's line by more than a body (plus a margin far above rounding):
      // the disc misses the union of the cones, so every cone would report kNoHit.
      if (wedgeRightCross < -wedgePad || wedgeLeftCross < -wedgePad) return;
    } else if (conesFaceForward && q.dot(fwd) < -r) {
      // Behind the apex by more than a body: outside every cone (they span less than +-90 deg).
      return;
    }
    // No point of this disc is nearer than `lower`: skip cones that already see something nearer.
    const double lower = std::sqrt(d2) - r;
    for (int k = 0; k < 3; ++k) {
      if (!(lower < best[k])) continue;
      // detail::coneDiscDistance(cones[k], other, r), step by step with the values at hand
      // (q, d2, sqrt(d2) - r and the wedge's crosses are its own expressions): bitwise it.
      const detail::SonarCone& cone = cones[k];
      double d;
      if (d2 <= r2) {
        d = 0.0;
      } else if ((wedge && k == 2 ? wedgeRightCross : cross(cone.right, q)) >= 0.0 &&
                 (wedge && k == 0 ? wedgeLeftCross : cross(q, cone.left)) >= 0.0) {
        d = lower;
      } else {
        d = detail::kNoHit;
        for (const Vec2* ray : {&cone.left, &cone.right}) {
          const double tr = q.dot(*ray);
          if (tr <= 0.0) continue;
          const double perp2 = d2 - tr * tr;
          if (perp2 > r2) continue;
          d = std::min(d, tr - std::sqrt(r2 - perp2));
        }
      }
      best[k] = std::min(best[k], d);
    }
  };
  // Nearest cells first. The cells of the box that may hold a rover in range and in the wedge
  // are visited by their distance from the apex; once a cell is farther, less a body, than
  // every cone's nearest hit so far (or than the range), no rover in it or in any later cell
  // can change a reading, so the scan stops. In a crowd that is after a few cells. The
  // readings are the minimum over the same rovers as a full scan: only its cost changes.
  const detail::UniformGrid& grid = roverBins.grid();
  const detail::CellRange cr = grid.cells(lo, hi);
  const double halfCell = 0.5 * grid.cellSize();
  const double reach = sp.maxRange + r;
  constexpr double kCellEps = 1e-9;  // far above the rounding of the cell geometry
  const double wedgeSlack = -(wedgePad + kCellEps);
  const double rightSpan = (std::abs(wedgeRight.x()) + std::abs(wedgeRight.y())) * halfCell;
  const double leftSpan = (std::abs(wedgeLeft.x()) + std::abs(wedgeLeft.y())) * halfCell;
  // The cell tests are separable: a cell's centre offset from the apex, its distance terms and
  // the products of the wedge tests depend on its column or on its row alone, so they are
  // computed once per column and per row. Each value is the same expression as per cell
  // (0.5 * (min + max) - apex, max(|c| - halfCell, 0)^2, the two products of each cross()), so
  // every test below gives bitwise what the per-cell geometry gives.
  const std::size_t columns = static_cast<std::size_t>(std::max(0, cr.x1 - cr.x0 + 1));
  const std::size_t rows = static_cast<std::size_t>(std::max(0, cr.y1 - cr.y0 + 1));
  if (sonarCols.size() < columns) sonarCols.resize(columns);  // grown once, then reused
  if (sonarRows.size() < rows) sonarRows.resize(rows);
  auto axisTerms = [&](double lo, double hi, double apexCoord, bool border,
                       double rightFactor, double leftFactor) {
    SonarAxis a;
    a.border = border;
    a.centre = 0.5 * (lo + hi) - apexCoord;
    const double m = std::max(std::abs(a.centre) - halfCell, 0.0);
    a.square = m * m;
    a.right = rightFactor * a.centre;
    a.left = leftFactor * a.centre;
    return a;
  };
  for (int cx = cr.x0; cx <= cr.x1; ++cx) {
    const Box2 box = grid.cellBox(cx, cr.y0);
    // cross(wedgeRight, c) = wedgeRight.x * c.y - [wedgeRight.y * c.x];
    // cross(c, wedgeLeft) = [c.x * wedgeLeft.y] - c.y * wedgeLeft.x.
    sonarCols[static_cast<std::size_t>(cx - cr.x0)] =
        axisTerms(box.min.x(), box.max.x(), apex.x(), cx <= 0 || cx >= grid.nx() - 1,
                  wedgeRight.y(), wedgeLeft.y());
  }
  for (int cy = cr.y0; cy <= cr.y1; ++cy) {
    const Box2 box = grid.cellBox(cr.x0, cy);
    sonarRows[static_cast<std::size_t>(cy - cr.y0)] =
        axisTerms(box.min.y(), box.max.y(), apex.y(), cy <= 0 || cy >= grid.ny() - 1,
                  wedgeRight.x(), wedgeLeft.x());
  }
  if (sonarCells.size() < columns * rows) sonarCells.resize(columns * rows);
  std::size_t cellCount = 0;
  for (int cy = cr.y0; cy <= cr.y1; ++cy) {
    const SonarAxis& row = sonarRows[static_cast<std::size_t>(cy - cr.y0)];
    for (int cx = cr.x0; cx <= cr.x1; ++cx) {
      const SonarAxis& col = sonarCols[static_cast<std::size_t>(cx - cr.x0)];
      double dist = 0.0;
      // Border cells also hold the points clamped in from outside the grid's box: always
      // scanned, first. (Rover centres stay in the field, inside the box; this is a guard.)
      if (!row.border && !col.border) {
        dist = std::sqrt(col.square + row.square);
        if (dist > reach + kCellEps) continue;
        // The most any point of the cell can score on either wedge test (both are linear).
        if (wedge && ((row.right - col.right) + rightSpan < wedgeSlack ||
                      (col.left - row.left) + leftSpan < wedgeSlack))
          continue;
      }
      sonarCells[cellCount++] = {dist, cx, cy};
    }
  }
  // By distance. Up to 16 cells std::sort is a plain insertion sort, which is stable: this is
  // the same (stable) order without the call; beyond, std::sort itself.
  if (cellCount <= 16) {
    for (std::size_t k = 1; k < cellCount; ++k) {
      const SonarCell cell = sonarCells[k];
      std::size_t at = k;
      for (; at > 0 && cell.dist < sonarCells[at - 1].dist; --at) sonarCells[at] = sonarCells[at - 1];
      sonarCells[at] = cell;
    }
  } else {
    std::sort(sonarCells.begin(), sonarCells.begin() + static_cast<std::ptrdiff_t>(cellCount),
              [](const SonarCell& a, const SonarCell& b) { return a.dist < b.dist; });
  }
  for (std::size_t k = 0; k < cellCount; ++k) {
    const SonarCell& cell = sonarCells[k];
    const double bound = std::min(std::max({best[0], best[1], best[2]}), sp.maxRange);
    if (cell.dist - r > bound + kCellEps) break;
    roverBins.forEachInCell(cell.cx, cell.cy, seeRover);
  }
  SonarReadings& out = io[i].sonarReadings();
  for (int k = 0; k < 3; ++k) {
    if (best[k] > sp.maxRange) {
      out.range[k] = sp.maxRange;  // nothing in the cone
      continue;
    }
    const double noisy =
        best[k] + (sp.noiseSigma > 0.0 ? sim[i].sensorRng.normal(0.0, sp.noiseSigma) : 0.0);
    out.range[k] = std::clamp(noisy, sp.minRange, sp.maxRange);
  }
  out.stamp = SimTime{t};
}

void World::Impl::captureFrame(int i, double t) {
  RoverSim& r = sim[i];
  if (r.pendingCount == r.pending.size()) {  // cannot happen with the ring's size; stay safe
    if (++r.pendingHead == r.pending.size()) r.pendingHead = 0;
    --r.pendingCount;
  }
  // The ring's slot after the last pending frame (head + count, wrapped once: count < size).
  std::size_t slot = r.pendingHead + r.pendingCount;
  if (slot >= r.pending.size()) slot -= r.pending.size();
  CameraFrame& f = r.pending[slot];
  ++r.pendingCount;
  f.captured = SimTime{t};
  f.tags.clear();
  if (pinhole) {
    capturePinholeFrame(i, f);
    return;
  }

  const CameraParams& cp = params.camera;
  const Pose2& pose = truth[i].pose;
  const double tanHalf = cameraTanHalfFov;
  const Vec2 fwd = this->fwd[static_cast<std::size_t>(i)];
  const Vec2 left(-fwd.y(), fwd.x());
  // Footprint corners: a trapezoid from nearRange to farRange ahead.
  const Vec2 corners[4] = {pose.position + cp.nearRange * fwd + cp.nearRange * tanHalf * left,
                           pose.position + cp.nearRange * fwd - cp.nearRange * tanHalf * left,
                           pose.position + cp.farRange * fwd + cp.farRange * tanHalf * left,
                           pose.position + cp.farRange * fwd - cp.farRange * tanHalf * left};
  captures.push_back(CameraCapture{i, {corners[0], corners[1], corners[3], corners[2]}});
  Vec2 lo = corners[0], hi = corners[0];
  for (const Vec2& c : corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const RoverFrame frame(pose.position, fwd);
  cubeBins.forEach(lo, hi, [&](int c) {
    const Vec2 rel = frame.toLocal(cubes[c].position);
    if (detail::inFootprint(rel, cp.nearRange, cp.farRange, tanHalf) && detected(i))
      f.tags.push_back(TagDetection{TagKind::Cube, rel});
  });
  // Zone tags: skip the loop unless the footprint can reach the zone.
  const CollectionZone& zone = field.zone();
  const double reach = cameraZoneReach;
  if ((pose.position - zone.centre).squaredNorm() <= reach * reach) {
    for (const Vec2& tag : zoneTags) {
      const Vec2 rel = frame.toLocal(tag);
      if (detail::inFootprint(rel, cp.nearRange, cp.farRange, tanHalf) && detected(i))
        f.tags.push_back(TagDetection{TagKind::Zone, rel});
    }
  }
}

bool World::Impl::detected(int i) {
  const double p = params.camera.detectionProbability;
  return p >= 1.0 || sim[i].sensorRng.bernoulli(p);
}

void World::Impl::capturePinholeFrame(int i, CameraFrame& f) {
  const CameraParams& cp = params.camera;
  const Pose2& pose = truth[i].pose;
  const Vec2 fwd = this->fwd[static_cast<std::size_t>(i)];
  const Vec2 left(-fwd.y(), fwd.x());
  auto toField = [&](const Vec2& rel) { return pose.position + rel.x() * fwd + rel.y() * left; };
  CameraCapture capture{i, {}};
  for (std::size_t k = 0; k < 4; ++k) capture.footprint[k] = toField(pinholeFootprint[k]);
  captures.push_back(capture);
  // The field box of the rover-frame candidate box.
  const Vec2 corners[4] = {toField(pinholeLo), toField(Vec2(pinholeLo.x(), pinholeHi.y())),
                           toField(pinholeHi), toField(Vec2(pinholeHi.x(), pinholeLo.y()))};
  Vec2 lo = corners[0], hi = corners[0];
  for (const Vec2& c : corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const RoverFrame frame(pose.position, fwd);
  auto candidate = [&](const Vec2& rel) {
    return rel.x() >= pinholeLo.x() && rel.x() <= pinholeHi.x() && rel.y() >= pinholeLo.y() &&
           rel.y() <= pinholeHi.y();
  };
  cubeBins.forEach(lo, hi, [&](int c) {
    const Vec2 rel = frame.toLocal(cubes[c].position);
    if (!candidate(rel)) return;
    if (pinhole->seesUprightTag(rel, 0.5 * params.cubes.size, cp.cubeTagSize) && detected(i))
      f.tags.push_back(TagDetection{TagKind::Cube, rel});
  });
  const CollectionZone& zone = field.zone();
  if ((pose.position - zone.centre).squaredNorm() <= cameraZoneReach * cameraZoneReach) {
    for (const Vec2& tag : zoneTags) {
      if (tag.x() < lo.x() || tag.x() > hi.x() || tag.y() < lo.y() || tag.y() > hi.y()) continue;
      const Vec2 rel = frame.toLocal(tag);
      if (!candidate(rel)) continue;
      if (pinhole->seesFlatTag(rel, 0.0, cp.zoneTagSize) && detected(i))
        f.tags.push_back(TagDetection{TagKind::Zone, rel});
    }
  }
}

void World::Impl::senseSonarRays(int i, double t) {
  const SonarParams& sp = params.sonar;
  const Pose2& pose = truth[i].pose;
  const Vec2 fwd = this->fwd[static_cast<std::size_t>(i)];
  const Vec2 left(-fwd.y(), fwd.x());
  const double r = params.body.contactRadius;
  const double sides[3] = {sp.sideOffset, 0.0, -sp.sideOffset};
  const Vec2 base = pose.position + sp.mountOffset * fwd;
  // Every wall or rock within range of the sonars lies in this box.
  const double reach = sp.maxRange + sp.sideOffset;
  const Vec2 lo = base - Vec2(reach, reach), hi = base + Vec2(reach, reach);
  // Every ray of the three sonars (fixed offsets from the heading, rotated), then the edges and
  // the rovers in range.
  constexpr int kMaxRays = 64;
  Vec2 origins[3];
  Vec2 dirs[3][kMaxRays];
  double best[3] = {detail::kNoHit, detail::kNoHit, detail::kNoHit};
  const int rays = std::min(sp.rays, kMaxRays);
  for (int k = 0; k < 3; ++k) {
    origins[k] = base + sides[k] * left;
    for (int ray = 0; ray < rays; ++ray) {
      const Vec2& o = sonarRays[static_cast<std::size_t>(k)][static_cast<std::size_t>(ray)];
      dirs[k][ray] = Vec2(fwd.x() * o.x() - fwd.y() * o.y(), fwd.x() * o.y() + fwd.y() * o.x());
    }
  }
  if (!edges.noneWithin(base))
    edges.forEach(lo, hi, [&](const detail::Edge& e) {
      for (int k = 0; k < 3; ++k)
        for (int ray = 0; ray < rays; ++ray)
          best[k] = std::min(best[k], detail::raySegmentDistance(origins[k], dirs[k][ray], e.a, e.b));
    });
  // Every ray lies in the wedge between the outermost two (under 180 degrees): a rover farther
  // than a body (and the sonars' side offset) outside it meets no ray.
  const Vec2 wedgeLeft = dirs[0][rays - 1], wedgeRight = dirs[2][0];
  const bool wedge = sp.sideAngle >= 0.0 && sp.sideAngle + (rays > 1 ? sp.raySpread : 0.0) < 0.5 * kPi;
  const double wedgePad = r + sp.sideOffset + 1e-6;
  auto seeRovers = [&](const Vec2& boxLo, const Vec2& boxHi) {
    // A rover whose nearest point is beyond every sonar's nearest hit (or the range) cannot
    // change a reading.
    const double bound =
        std::min(std::max({best[0], best[1], best[2]}), sp.maxRange) + r + sp.sideOffset;
    const double bound2 = bound * bound;
    roverBins.forEachWithPosition(boxLo, boxHi, [&](int j, const Vec2& other) {
      if (j == i) return;
      const Vec2 q = other - base;
      if (q.squaredNorm() > bound2) return;
      if (wedge && (cross(wedgeRight, q) < -wedgePad || cross(q, wedgeLeft) < -wedgePad)) return;
      for (int k = 0; k < 3; ++k)
        for (int ray = 0; ray < rays; ++ray)
          best[k] = std::min(best[k], detail::rayDiscDistance(origins[k], dirs[k][ray], other, r));
    });
  };
  // The near neighbours first, so that their hits bound the scan of the whole box (a rover
  // seen twice changes nothing: readings are minima).
  const double nearBox = 1.0 + r + sp.sideOffset;
  seeRovers(base - Vec2(nearBox, nearBox), base + Vec2(nearBox, nearBox));
  const double far = std::min(std::max({best[0], best[1], best[2]}), sp.maxRange) + r + sp.sideOffset;
  if (far > nearBox) seeRovers(base - Vec2(far, far), base + Vec2(far, far));
  SonarReadings& out = io[i].sonarReadings();
  for (int k = 0; k < 3; ++k) {
    if (best[k] > sp.maxRange) {
      out.range[k] = sp.maxRange;
      continue;
    }
    const double noisy =
        best[k] + (sp.noiseSigma > 0.0 ? sim[i].sensorRng.normal(0.0, sp.noiseSigma) : 0.0);
    out.range[k] = std::clamp(noisy, sp.minRange, sp.maxRange);
  }
  out.stamp = SimTime{t};
}

// -------------------------------------------------------------------------------- control

void World::Impl::control(double t) {
  for (std::size_t i = 0; i < controllers.size(); ++i)
    if (!truth[i].stopped) controllers[i]->step(SimTime{t}, io[i]);
}

// ------------------------------------------------------------------------------------ act

void World::Impl::act(double t, double tEnd) {
  const GripperParams& gp = params.gripper;
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i) {
    RoverSim& r = sim[i];
    if (truth[i].stopped) continue;  // the gripper stays as it is
    if (const auto command = io[i].takeGripCommand()) {
      if (*command == GripperCommand::Close &&
          (r.gripper == GripperState::Open || r.gripper == GripperState::Empty)) {
        r.gripper = GripperState::Closing;
        r.gripperSince = t;
        r.grabDecided = false;
      } else if (*command == GripperCommand::Open &&
                 (r.gripper == GripperState::Closing || r.gripper == GripperState::Holding ||
                  r.gripper == GripperState::Empty)) {
        r.gripper = GripperState::Opening;
        r.gripperSince = t;
      }
    }
    // Timed transitions: a state is reached by the end of the tick in which its time elapses,
    // so the controller sees it on the first step at or after that time.
    if (r.gripper == GripperState::Closing) {
      if (!r.grabDecided && tEnd + kTimeEps >= r.gripperSince + gp.closeTime) {
        r.grabDecided = true;
        decideGrab(i);
      }
      if (r.grabDecided && tEnd + kTimeEps >= r.gripperSince + gp.closeTime + gp.liftTime)
        r.gripper = truth[i].carriedCube >= 0 ? GripperState::Holding : GripperState::Empty;
    } else if (r.gripper == GripperState::Opening) {
      if (tEnd + kTimeEps >= r.gripperSince + gp.openTime) {
        release(i);
        r.gripper = GripperState::Open;
      }
    } else if (r.gripper == GripperState::Holding && gp.slipHazard > 0.0 &&
               truth[i].carriedCube >= 0 &&
               r.gripperRng.bernoulli(1.0 - std::exp(-gp.slipHazard * (tEnd - t)))) {
      // The held cube slips out: on the ground at the gripper point, the fingers closed on
      // nothing.
      release(i);
      ++truth[i].slips;
      r.gripper = GripperState::Empty;
    }
  }
}

void World::Impl::decideGrab(int i) {
  RoverTruth& rt = truth[i];
  if (rt.carriedCube >= 0) return;
  const Vec2 g = gripperPoint(i);
  const double reach = params.body.graspRadius;
  int nearest = -1;
  double bestD2 = reach * reach;
  cubeBins.forEach(g - Vec2(reach, reach), g + Vec2(reach, reach), [&](int c) {
    const double d2 = (cubes[c].position - g).squaredNorm();
    if (d2 <= bestD2) {
      bestD2 = d2;
      nearest = c;
    }
  });
  if (nearest < 0 || !sim[i].gripperRng.bernoulli(params.gripper.successProbability)) {
    ++rt.failedGrabs;
    return;
  }
  CubeTruth& cube = cubes[nearest];
  if (cube.state == CubeState::Collected) --collected;
  cubeBins.remove(nearest);
  cube.state = CubeState::Carried;
  cube.carrier = i;
  cube.position = g;
  ++carried;
  rt.carriedCube = nearest;
  ++rt.pickups;
}

void World::Impl::release(int i) {
  RoverTruth& rt = truth[i];
  const int c = rt.carriedCube;
  if (c < 0) return;
  // On the ground at the gripper point; if that is in or too near a wall or rock (the rover
  // pressing against it), as far out along the rover's axis as is free. The rover's centre is
  // always free, so the cube never leaves the field.
  const Vec2 centre = rt.pose.position;
  const Vec2 g = gripperPoint(i);
  const double half = 0.5 * params.cubes.size;
  Vec2 at = centre;
  for (double f : {1.0, 0.75, 0.5, 0.25}) {
    const Vec2 q = centre + f * (g - centre);
    if (freeSegment(centre, q, half)) {
      at = q;
      break;
    }
  }
  rt.carriedCube = -1;
  setCubeOnGround(c, at);
  if (cubes[c].state == CubeState::Collected) ++rt.dropoffs;
}

// ------------------------------------------------------------------------------ integrate

void World::Impl::integrate(double dt) {
  const RoverBodyParams& b = params.body;
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i) {
    RoverTruth& rt = truth[i];
    sim[i].previous = rt.pose;
    const Vec2 h0 = fwd[i];
    prevFwd[i] = h0;
    const VelocityCommand& cmd = io[i].command();
    double v = std::clamp(std::isfinite(cmd.linear) ? cmd.linear : 0.0, -b.maxSpeed, b.maxSpeed);
    double w = std::clamp(std::isfinite(cmd.angular) ? cmd.angular : 0.0, -b.maxTurnRate,
                          b.maxTurnRate);
    if (now() + kTimeEps < params.startDelay) v = w = 0.0;
    if (b.turnTimeConstant > 0.0)  // first-order lag behind the command, exact over the tick
      w = rt.angularVelocity + (w - rt.angularVelocity) * (1.0 - std::exp(-dt / b.turnTimeConstant));
    if (rt.stuck) {
      if (v < 0.0) {
        rt.stuck = false;  // backing off the pile frees the rover
      } else {
        rt.stuckSeconds += dt;
        v = w = 0.0;
        if (params.body.relocateAfter > 0.0 &&
            (sim[i].stuckSince += dt) >= params.body.relocateAfter - kTimeEps) {
          // The rules' intervention: moved back off the pile (where the rover came from), freed.
          const Vec2 back = rt.pose.position - params.body.relocateDistance * h0;
          if (field.contains(back) && clearOfStatic(back, params.body.contactRadius))
            rt.pose.position = back;
          rt.stuck = false;
          ++rt.relocations;
        }
      }
    }
    // Skid steer: each side's wheel speed is limited too, which caps combined motion.
    const double half = 0.5 * b.wheelbase;
    const double left = std::clamp(v - w * half, -b.maxSpeed, b.maxSpeed);
    const double right = std::clamp(v + w * half, -b.maxSpeed, b.maxSpeed);
    v = 0.5 * (left + right);
    w = (right - left) / b.wheelbase;
    rt.linearVelocity = v;
    rt.angularVelocity = w;
    // The exact arc of constant (v, w) over the tick.
    const double yaw0 = rt.pose.yaw;
    const double yaw1 = yaw0 + w * dt;
    const double wrapped = wrapAngleFast(yaw1);
    if (std::abs(w) > 1e-9) {
      const double radius = v / w;
      const Vec2 h1 = heading(yaw1);
      rt.pose.position += Vec2(radius * (h1.y() - h0.y()), -radius * (h1.x() - h0.x()));
      fwd[i] = wrapped == yaw1 ? h1 : heading(wrapped);
    } else {
      rt.pose.position += v * dt * h0;
      if (wrapped != yaw0) fwd[i] = heading(wrapped);
    }
    rt.pose.yaw = wrapped;
  }
}

// ------------------------------------------------------------------------- contacts

bool World::Impl::clearOfStatic(const Vec2& p, double radius) {
  bool clear = true;
  edges.forEachNear(p, radius, [&](const detail::Edge& e) {
    if (clear && distanceToSegment(p, e.a, e.b) < radius) clear = false;
  });
  return clear;
}

bool World::Impl::freeSegment(const Vec2& from, const Vec2& to, double radius) {
  bool free = true;
  const Vec2 lo = from.cwiseMin(to) - Vec2(radius, radius);
  const Vec2 hi = from.cwiseMax(to) + Vec2(radius, radius);
  edges.forEach(lo, hi, [&](const detail::Edge& e) {
    if (!free) return;
    if (segmentsIntersect(from, to, e.a, e.b) || distanceToSegment(to, e.a, e.b) < radius)
      free = false;
  });
  return free;
}

bool World::Impl::resolveStatic(Vec2& p, bool& wall, bool& rock) {
  const double r = params.body.contactRadius;
  for (int pass = 0; pass < kStaticPasses; ++pass) {
    bool moved = false;
    bool inside = true;  // computed lazily: only when an edge is too close
    bool insideKnown = false;
    edges.forEachNear(p, r, [&](const detail::Edge& e) {
      const Vec2 c = closestPointOnSegment(p, e.a, e.b);
      const Vec2 v = p - c;
      const double d = v.norm();
      if (d >= r - kContactEps) return;
      (e.kind == EdgeKind::Wall ? wall : rock) = true;
      if (!insideKnown) {
        inside = field.contains(p);
        insideKnown = true;
      }
      if (inside && d > 1e-12) {
        p = c + (r / d) * v;  // out along the normal
      } else {
        // The centre went through (or sits on) the boundary: put it back on the free side,
        // which is left of every edge.
        const Vec2 along = (e.b - e.a).normalized();
        p = c + r * Vec2(-along.y(), along.x());
        insideKnown = false;
      }
      moved = true;
    });
    if (!moved) return true;
  }
  return field.contains(p) && clearOfStatic(p, r - kContactEps);
}

void World::Impl::resolveContacts() {
  const int n = static_cast<int>(truth.size());
  const double r = params.body.contactRadius;
  const double reach = 2.0 * r;
  // Candidate pairs from the bins of the tick's start, padded by how far rovers moved since.
  double maxMove = 0.0;
  for (int i = 0; i < n; ++i)
    maxMove = std::max(maxMove, (truth[i].pose.position - sim[i].previous.position).norm());
  // Pairs up to half a radius apart are candidates too: pushes inside a crowd close gaps.
  const double slack = 0.5 * r;
  const double pad = reach + 2.0 * maxMove + slack;
  // The pairs are those of a scan of the bins of the tick's start over the padded box around
  // each rover: for rover i, every j > i binned in a cell of that box and nearer than
  // reach + slack, in the scan's order (bin cell index, then j). They are found here from a
  // finer grid of the current positions (cells of at least reach + slack, so every such j is
  // in the 3 x 3 cells around i), kept only if they pass the scan's own tests (its box, its
  // distance test, the same expressions) and put in the scan's order: the same list, cheaper.
  const double near2 = (reach + slack) * (reach + slack);
  const detail::UniformGrid& bins = roverBins.grid();
  for (int i = n - 1; i >= 0; --i) {  // each list in ascending index order
    const Vec2& p = truth[i].pose.position;
    const int cx = contactGrid.column(p.x()), cy = contactGrid.row(p.y());
    const int c = contactGrid.index(cx, cy);
    contactCell[i] = c;
    contactColumn[i] = cx;
    contactRow[i] = cy;
    contactNext[i] = contactHead[c];
    contactHead[c] = i;
  }
  pairs.clear();
  const int fnx = contactGrid.nx(), fny = contactGrid.ny();
  for (int i = 0; i < n; ++i) {
    // Rovers leave the lists in index order, so i heads its list and the lists hold only j > i.
    const int fc = contactCell[i];
    contactHead[fc] = contactNext[i];
    const Vec2 p = truth[i].pose.position;
    const int fx = contactColumn[i], fy = contactRow[i];
    const int x0 = std::max(0, fx - 1), x1 = std::min(fnx - 1, fx + 1);
    const int y0 = std::max(0, fy - 1), y1 = std::min(fny - 1, fy + 1);
    contactFound.clear();
    for (int y = y0; y <= y1; ++y) {
      const int* row = contactHead.data() + contactGrid.index(0, y);
      for (int x = x0; x <= x1; ++x)
        for (int j = row[x]; j >= 0; j = contactNext[j])
          if ((truth[j].pose.position - p).squaredNorm() < near2)
            contactFound.emplace_back(roverBins.cellOfItem(j), j);
    }
    if (contactFound.empty()) continue;
    const detail::CellRange box = bins.cells(p - Vec2(pad, pad), p + Vec2(pad, pad));
    std::sort(contactFound.begin(), contactFound.end());
    for (const auto& [cell, j] : contactFound) {
      const int cx = cell % bins.nx(), cy = cell / bins.nx();
      if (cx >= box.x0 && cx <= box.x1 && cy >= box.y0 && cy <= box.y1) pairs.emplace_back(i, j);
    }
  }
  std::fill(touchedWall.begin(), touchedWall.end(), 0);
  std::fill(touchedRock.begin(), touchedRock.end(), 0);
  for (int iteration = 0; iteration < kContactIterations; ++iteration) {
    bool overlapped = false;
    for (const auto& [i, j] : pairs) {
      Vec2& a = truth[i].pose.position;
      Vec2& b = truth[j].pose.position;
      Vec2 v = b - a;
      double d = v.norm();
      if (d >= reach - kContactEps) continue;
      overlapped = true;
      if (iteration == 0) ++contacts.rover;
      // Coincident centres: split along the x axis, the lower index to the west.
      if (d < 1e-12) {
        v = Vec2(1.0, 0.0);
        d = 0.0;
      } else {
        v /= d;
      }
      // A stopped rover is an immovable obstacle: the other takes the whole push.
      const bool fixedA = truth[i].stopped, fixedB = truth[j].stopped;
      if (fixedA && fixedB) continue;
      const double push = reach - d;
      if (fixedA) {
        b += push * v;
      } else if (fixedB) {
        a -= push * v;
      } else {
        a -= 0.5 * push * v;
        b += 0.5 * push * v;
      }
    }
    if (!overlapped) break;  // the final wall and rock pass below is all that is left
    for (int i = 0; i < n; ++i) {
      bool wall = false, rock = false;
      // Far from walls and rocks resolveStatic() finds nothing to do: skip the call.
      if (!edges.noneNear(truth[i].pose.position, r))
        resolveStatic(truth[i].pose.position, wall, rock);
      touchedWall[i] |= static_cast<std::uint8_t>(wall);
      touchedRock[i] |= static_cast<std::uint8_t>(rock);
    }
  }
  // Walls and rocks have the last word: a rover that still cannot be cleared (a pinch between
  // rovers and a rock) goes back to where it started the tick, which was clear.
  for (int i = 0; i < n; ++i) {
    bool wall = false, rock = false;
    Vec2& p = truth[i].pose.position;
    if (!edges.noneNear(p, r) && !resolveStatic(p, wall, rock)) p = sim[i].previous.position;
    contacts.wall += touchedWall[i] | static_cast<std::uint8_t>(wall);
    const long rockContact = touchedRock[i] | static_cast<std::uint8_t>(rock);
    contacts.rock += rockContact;
    if (truth[i].carriedCube >= 0) contacts.rockWhileCarrying += rockContact;
  }
}

// ---------------------------------------------------------------------------- cubes

void World::Impl::moveGroundCube(int c, const Vec2& p) { setCubeOnGround(c, p); }

bool World::Impl::clearOfCubes(int c, const Vec2& p) {
  const double s = params.cubes.size;
  bool clear = true;
  cubeBins.forEach(p - Vec2(s, s), p + Vec2(s, s), [&](int other) {
    if (clear && other != c && (cubes[other].position - p).squaredNorm() < s * s) clear = false;
  });
  return clear;
}

void World::Impl::pushCubes() {
  const RoverBodyParams& b = params.body;
  const double hl = 0.5 * b.length, hw = 0.5 * b.width;
  const double halfDiagonal = std::hypot(hl, hw);
  const double half = 0.5 * params.cubes.size;
  constexpr double kMargin = 1e-4;  // pushed just clear of the body edge
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i) {
    const Pose2& pose = truth[i].pose;
    const Pose2& before = sim[i].previous;
    if (pose.position == before.position && pose.yaw == before.yaw) continue;
    const bool pileHazard = params.body.pileStuckProbability > 0.0;
    scratchCubes.clear();
    const Vec2 p = pose.position;
    const RoverFrame frame(pose.position, fwd[static_cast<std::size_t>(i)]);
    // Only cubes under the body are candidates; the test is cheap, the push is not.
    cubeBins.forEach(p - Vec2(halfDiagonal, halfDiagonal), p + Vec2(halfDiagonal, halfDiagonal),
                     [&](int c) {
                       const Vec2 rel = frame.toLocal(cubes[c].position);
                       if (std::abs(rel.x()) < hl && std::abs(rel.y()) < hw) scratchCubes.push_back(c);
                     });
    if (pileHazard) {
      // A new contact with a pile (enough cubes under the body after fewer) may lift the rover
      // onto it.
      const bool onPile = static_cast<int>(scratchCubes.size()) >= params.body.pileMinCubes;
      if (onPile && !sim[i].onPile && !truth[i].stuck && truth[i].linearVelocity > 0.0 &&
          sim[i].hazardRng.bernoulli(params.body.pileStuckProbability)) {
        truth[i].stuck = true;
        sim[i].stuckSince = 0.0;
        ++truth[i].pileStucks;
      }
      sim[i].onPile = onPile;
    }
    if (scratchCubes.empty()) continue;
    const Vec2 fwd(frame.c, frame.s);
    const Vec2 left(-fwd.y(), fwd.x());
    for (int c : scratchCubes) {
      const Vec2 rel = frame.toLocal(cubes[c].position);
      // Out through the nearest side of the body that leads to free ground.
      struct Exit {
        double depth;
        Vec2 to;
        Vec2 along;  ///< direction of that side of the body
      };
      Exit exits[4] = {
          {hl - rel.x(), p + (hl + kMargin) * fwd + rel.y() * left, left},
          {hl + rel.x(), p - (hl + kMargin) * fwd + rel.y() * left, left},
          {hw - rel.y(), p + rel.x() * fwd + (hw + kMargin) * left, fwd},
          {hw + rel.y(), p + rel.x() * fwd - (hw + kMargin) * left, fwd},
      };
      std::sort(std::begin(exits), std::end(exits),
                [](const Exit& x, const Exit& y) { return x.depth < y.depth; });
      const Vec2 from = cubes[c].position;
      auto reachable = [&](const Vec2& to) {
        return freeSegment(from, to, half) && field.contains(to);
      };
      // Cubes are solid: a pushed cube goes to the nearest spot along that side that is a cube
      // apart from every other cube on the ground (a pile row pushed along its own line would
      // otherwise collapse onto one point). Any spot on the side's line is off the body.
      bool moved = false;
      for (const Exit& e : exits) {
        for (int k = 0; k <= 2 * kPushLanes && !moved; ++k) {
          const int lane = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
          const Vec2 to = e.to + (lane * params.cubes.size) * e.along;
          if (!clearOfCubes(c, to) || !reachable(to)) continue;
          moveGroundCube(c, to);
          moved = true;
        }
        if (moved) break;
      }
      // A crowd with no free spot nearby: off the body through the nearest open side anyway.
      for (const Exit& e : exits) {
        if (moved) break;
        if (reachable(e.to)) {
          moveGroundCube(c, e.to);
          moved = true;
        }
      }
    }
  }
}

void World::Impl::updateOdometryAndCarried() {
  const OdometryParams& op = params.odometry;
  const double dt = params.tick;
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i) {
    RoverTruth& rt = truth[i];
    RoverSim& r = sim[i];
    // The motion that happened, in the frame of the rover at the tick's start, with
    // multiplicative slip noise; odometry integrates it from the true start pose.
    const Vec2 local = RoverFrame(r.previous.position, prevFwd[i]).toLocal(rt.pose.position);
    const double turn = wrapAngleFast(rt.pose.yaw - r.previous.yaw);
    rt.distance += local.norm();
    const double ls = op.linearNoise > 0.0 ? 1.0 + r.sensorRng.normal(0.0, op.linearNoise) : 1.0;
    const double as = op.angularNoise > 0.0 ? 1.0 + r.sensorRng.normal(0.0, op.angularNoise) : 1.0;
    const Vec2 measured = ls * local;
    const double measuredTurn = as * turn;
    const double c = std::cos(r.odometryPose.yaw), s = std::sin(r.odometryPose.yaw);
    r.odometryPose.position += Vec2(c * measured.x() - s * measured.y(),
                                    s * measured.x() + c * measured.y());
    r.odometryPose.yaw = wrapAngleFast(r.odometryPose.yaw + measuredTurn);
    OdometryReading& odo = io[i].odometryReading();
    odo.linearVelocity = measured.x() / dt;
    odo.angularVelocity = measuredTurn / dt;
    if (rt.carriedCube >= 0) cubes[rt.carriedCube].position = gripperPoint(i);
  }
}

// -------------------------------------------------------------------------- World

World::World(Field field, const WorldParams& params, std::vector<Pose2> startPoses,
             std::vector<Vec2> cubes, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(std::move(field), params, std::move(startPoses),
                                   std::move(cubes), seed)) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::setControllers(std::vector<std::unique_ptr<Controller>> controllers) {
  if (controllers.size() != impl_->truth.size())
    throw InputError("world: " + std::to_string(controllers.size()) + " controllers for " +
                     std::to_string(impl_->truth.size()) + " rovers");
  for (const auto& c : controllers)
    if (!c) throw InputError("world: a controller is null");
  impl_->controllers = std::move(controllers);
}

void World::setFailures(std::vector<RoverFailure> failures) {
  for (const RoverFailure& f : failures) {
    if (f.rover < 0 || f.rover >= roverCount())
      throw InputError("world: failure of rover " + std::to_string(f.rover) + ": there are " +
                       std::to_string(roverCount()) + " rovers (0.." +
                       std::to_string(roverCount() - 1) + ")");
    if (!(f.at >= 0.0) || !std::isfinite(f.at))
      throw InputError("world: failure of rover " + std::to_string(f.rover) + " at " +
                       fmt(f.at) + " s: the time must be a finite number >= 0");
  }
  std::stable_sort(failures.begin(), failures.end(),
                   [](const RoverFailure& a, const RoverFailure& b) { return a.at < b.at; });
  impl_->failures = std::move(failures);
  impl_->nextFailure = 0;
}

void World::addObserver(WorldObserver* observer) {
  if (observer != nullptr) impl_->observers.push_back(observer);
}

void World::tick() {
  impl_->tick();
  for (WorldObserver* o : impl_->observers) o->afterTick(*this);
}

void World::runUntil(SimTime until) {
  while (impl_->now() < until.seconds - kTimeEps) tick();
}

SimTime World::now() const { return SimTime{impl_->now()}; }
long World::tickCount() const { return impl_->ticks; }
const Field& World::field() const { return impl_->field; }
const WorldParams& World::params() const { return impl_->params; }
int World::roverCount() const { return static_cast<int>(impl_->truth.size()); }
const std::vector<RoverTruth>& World::rovers() const { return impl_->truth; }
const std::vector<CubeTruth>& World::cubes() const { return impl_->cubes; }
const Controller& World::controller(RoverId id) const {
  if (id.value < 0 || id.index() >= impl_->controllers.size())
    throw InputError("world: no controller for rover " + std::to_string(id.value));
  return *impl_->controllers[id.index()];
}
int World::collected() const { return impl_->collected; }
int World::carried() const { return impl_->carried; }
int World::inField() const {
  return static_cast<int>(impl_->cubes.size()) - impl_->collected - impl_->carried;
}
const ContactCounts& World::contacts() const { return impl_->contacts; }
const std::vector<CameraCapture>& World::captures() const { return impl_->captures; }
SimBus& World::bus() { return impl_->bus; }

}  // namespace swarmplan
