#include "swarmplan/sim/World.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "PointBins.hpp"
#include "SensorModels.hpp"
#include "UniformGrid.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/SinCos.hpp"
#include "swarmplan/scenario/FieldFrame.hpp"
#include "swarmplan/sim/SimBus.hpp"
#include "swarmplan/sim/SimRoverIO.hpp"
#include "swarmplan/sim/TickPool.hpp"
#include "world/CameraModel.hpp"
#include "world/ContactSolver.hpp"
#include "world/CubePusher.hpp"
#include "world/CubeStore.hpp"
#include "world/GripperModel.hpp"
#include "world/RaySonarModel.hpp"
#include "world/RoverFrame.hpp"
#include "world/SensorSchedule.hpp"
#include "world/SonarModel.hpp"
#include "world/StaticObstacles.hpp"
#include "world/Tolerances.hpp"

namespace swarmplan {

namespace {

Vec2 rotateBy(const Vec2& v, double angle) {
  const auto [s, c] = sinCos(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

const BusParams& validatedBus(const WorldParams& p) {
  p.validate();
  return p.bus;
}

/// The simulator-side state of one rover's odometry, GPS and IMU besides its truth and RoverIO.
struct RoverSim {
  Rng sensorRng;
  Rng hazardRng;  ///< piles, GPS outages, camera blackouts, the heading offset (each only when on)
  detail::SensorSchedule sonar, camera, gps, imu;
  detail::GpsDrift gpsDrift;
  detail::ImuBias imuBias;
  Pose2 odometryPose;
  double yawRateBias = 0.0;           ///< imu.yaw_rate_bias_rate's walk
  bool onPile = false;                ///< a pile was under the body at the last push
  double gpsOutageUntil = -1.0;       ///< s, no fixes before this
  double cameraBlackoutUntil = -1.0;  ///< s, no frames captured or delivered before this
  double stuckSince = 0.0;            ///< s stuck on the current pile

  RoverSim(std::uint64_t seed, int index, const WorldParams& p)
      : sensorRng(seed, RngCategory::Sensors, static_cast<std::uint64_t>(index)),
        hazardRng(seed, RngCategory::Hazards, static_cast<std::uint64_t>(index)),
        sonar(p.sonar.rate),
        camera(p.camera.rate),
        gps(p.gps.rate),
        imu(p.imu.rate) {}
};

}  // namespace

// The World is its components (world/): the static obstacles, the cubes, the sonar and camera
// models, the contact solver, the cube pusher and the grippers; this file holds the tick's order,
// the kinematics, odometry, GPS and IMU, and the scheduled failures.
struct World::Impl {
  Field field;
  WorldParams params;
  std::uint64_t seed;
  std::vector<RoverTruth> truth;
  std::vector<RoverSim> sim;
  std::vector<Pose2> previous;  ///< each rover's pose at the start of this tick's integration
  // (cos, sin) of each rover's true yaw (truth[i].pose.yaw) and of its yaw at the start of the
  // tick's integration (previous[i].yaw), kept in step with them: bitwise what heading() would
  // return, computed once instead of in every phase.
  std::vector<Vec2> fwd, prevFwd;
  SimBus bus;
  std::vector<SimRoverIO> io;
  std::vector<std::unique_ptr<Controller>> controllers;
  std::vector<WorldObserver*> observers;
  std::vector<RoverFailure> failures;  ///< sorted by time; applied from the front
  std::size_t nextFailure = 0;

  detail::StaticObstacles statics;
  detail::PointBins roverBins;
  detail::CubeStore cubes;
  detail::SonarModel sonar;
  detail::RaySonarModel raySonar;  ///< sonar.rays > 0
  detail::CameraModel camera;
  detail::ContactSolver contacts;
  detail::CubePusher pusher;
  detail::GripperModel grippers;
  detail::GpsDrift::Step gpsStep;  ///< the drift's factors over one GPS period
  double sensorRotation = 0.0;     ///< rad, field.rotation: the sensors' frame from the field's

  long ticks = 0;
  std::vector<CameraCapture> captures;  ///< this tick's camera footprints

  // Threads (setPool): the per-rover phases (sensing, integration, odometry) split the rovers
  // into pieces, one per part; each part has its own copies of the components that keep
  // scratch (the edge grid's visit marks, the sonar's cell lists). Every rover's sensing draws
  // from its own streams, so the split changes no result.
  struct PartScratch {
    detail::StaticObstacles statics;
    detail::SonarModel sonar;
  };
  TickPool* pool = nullptr;
  std::vector<PartScratch> scratch;
  std::vector<CameraCapture> captureSlots;  ///< per rover, this tick's frame if captured[i]
  std::vector<unsigned char> captured;

  Impl(Field f, const WorldParams& p, std::vector<Pose2> starts, std::vector<Vec2> cubePositions,
       std::uint64_t s);

  [[nodiscard]] double now() const { return static_cast<double>(ticks) * params.tick; }
  [[nodiscard]] Vec2 gripperPoint(int i) const {
    const Pose2& pose = truth[i].pose;
    return pose.position + params.body.gripperReach * fwd[static_cast<std::size_t>(i)];
  }

  void tick();
  void applyFailures(double t);
  /// Calls body(begin, end, scratch) over pieces of the n rovers, on the pool's threads when
  /// there are enough rovers for each (else once, on this thread, with part 0's scratch).
  template <class Body>
  void forEachPiece(Body&& body);
  void sense(double t);
  void senseRover(int i, double t, PartScratch& part);
  void control(double t);
  void act(double t, double tEnd);
  void integrate(double dt);
  void integrateRover(int i, double dt, detail::StaticObstacles& obstacles);
  void updateOdometryAndCarried();
  void updateOdometry(int i);
  void pileHazard();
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
  const detail::UniformGrid staticGrid(box, 1.0);
  sonar = detail::SonarModel(params.sonar, params.body.contactRadius);
  if (params.sonar.rays > 0)
    raySonar = detail::RaySonarModel(params.sonar, params.body.contactRadius);
  camera = detail::CameraModel(params.camera, field.zone(), n, params.cubes.size);
  sensorRotation = fieldRotation(params.field, seed);
  gpsStep = detail::GpsDrift::step(detail::SensorSchedule(params.gps.rate).period,
                                   params.gps.driftSigma, params.gps.driftTau);
  statics = detail::StaticObstacles(field, staticGrid);
  // The sonar's box reaches maxRange plus its pad from the apex (SonarModel::read).
  statics.edges().prepareReach(sonar.queryReach());
  roverBins =
      detail::PointBins(detail::UniformGrid(box, std::max(2.0, 4.0 * params.body.contactRadius)));
  contacts = detail::ContactSolver(box, params.body.contactRadius, n);
  pusher = detail::CubePusher(params.body, params.cubes.size);
  grippers =
      detail::GripperModel(params.gripper, params.body.graspRadius, params.cubes.size, seed, n);

  truth.resize(static_cast<std::size_t>(n));
  sim.reserve(static_cast<std::size_t>(n));
  io.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Pose2& start = starts[static_cast<std::size_t>(i)];
    if (!field.contains(start.position) ||
        !statics.clearOf(start.position, params.body.contactRadius - detail::kContactEps))
      throw InputError("world: start pose " + std::to_string(i) + " (" + fmt(start.position.x()) +
                       ", " + fmt(start.position.y()) + ") overlaps a wall or rock or is outside");
    truth[i].pose = Pose2{start.position, wrapAngle(start.yaw)};
    sim.emplace_back(seed, i, params);
    RoverSim& r = sim.back();
    r.odometryPose = truth[i].pose;
    previous.push_back(truth[i].pose);
    fwd.push_back(detail::heading(truth[i].pose.yaw));
    prevFwd.push_back(fwd.back());
    r.gpsDrift.start(r.sensorRng, params.gps.driftSigma);
    if (params.imu.yawOffsetSigma > 0.0)  // the calibration error: a constant part of the bias
      r.imuBias.value = r.hazardRng.normal(0.0, params.imu.yawOffsetSigma);
    io.emplace_back(RoverId{i}, n, &bus);
  }
  cubes = detail::CubeStore(field, staticGrid, cubePositions);
  roverBins.rebuild(n, [&](int i) { return truth[i].pose.position; });
  scratch.push_back(PartScratch{statics, sonar});
  captureSlots.resize(static_cast<std::size_t>(n));
  captured.assign(static_cast<std::size_t>(n), 0);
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
  contacts.resolve(truth, previous, roverBins, statics);
  if (params.pushCubes) {
    pusher.push(truth, previous, fwd, cubes, statics);
    if (params.body.pileStuckProbability > 0.0) pileHazard();
  }
  updateOdometryAndCarried();
  ++ticks;
  applyFailures(now());  // so that the state at time `at` already shows the rover stopped
  roverBins.rebuild(static_cast<int>(truth.size()), [&](int i) { return truth[i].pose.position; });
}

void World::Impl::applyFailures(double t) {
  while (nextFailure < failures.size() && failures[nextFailure].at <= t + detail::kTimeEps) {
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

template <class Body>
void World::Impl::forEachPiece(Body&& body) {
  const int n = static_cast<int>(truth.size());
  const int parts = pool == nullptr ? 1 : std::min(pool->threads(), n / kMinRoversPerPiece);
  if (parts <= 1) {
    body(0, n, scratch.front());
    return;
  }
  pool->run([&](int k) {
    if (k >= parts) return;
    const auto [begin, end] = TickPool::piece(n, parts, k);
    body(begin, end, scratch[static_cast<std::size_t>(k)]);
  });
}

void World::Impl::sense(double t) {
  forEachPiece([&](int begin, int end, PartScratch& part) {
    for (int i = begin; i < end; ++i) senseRover(i, t, part);
  });
  // In rover order: the frames' footprints, and the inboxes (the bus is shared).
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i) {
    if (captured[static_cast<std::size_t>(i)] != 0)
      captures.push_back(captureSlots[static_cast<std::size_t>(i)]);
    // A stopped rover's inbox is unread too, so the bus can drop what it holds for it.
    io[i].beginInbox(SimTime{t});
  }
}

void World::Impl::senseRover(int i, double t, PartScratch& part) {
  RoverSim& r = sim[i];
  SimRoverIO& rio = io[i];
  const RoverTruth& rt = truth[i];
  captured[static_cast<std::size_t>(i)] = 0;
  rio.setNow(SimTime{t});
  if (rt.stopped) return;

  // Pose readings are in the rovers' GPS/compass frame, turned by field.rotation.
  OdometryReading& odo = rio.odometryReading();
  odo.pose = r.odometryPose;
  if (sensorRotation != 0.0) {
    odo.pose.position = rotateBy(odo.pose.position, sensorRotation);
    odo.pose.yaw = wrapAngleFast(odo.pose.yaw + sensorRotation);
  }
  odo.stamp = SimTime{t};

  if (r.imu.due(t)) {
    // The bias starts at 0 on the first reading and walks between readings.
    if (t > 0.0) r.imuBias.advance(r.sensorRng, r.imu.period, params.imu.yawDriftRate);
    ImuReading& imu = rio.imuReading();
    imu.yaw = wrapAngleFast(
        rt.pose.yaw + r.imuBias.value +
        (params.imu.yawNoiseSigma > 0.0 ? r.sensorRng.normal(0.0, params.imu.yawNoiseSigma) : 0.0));
    if (sensorRotation != 0.0) imu.yaw = wrapAngleFast(imu.yaw + sensorRotation);
    imu.yawRate = rt.angularVelocity;
    if (params.imu.yawRateBiasRate > 0.0) {
      if (t > 0.0)
        r.yawRateBias +=
            r.sensorRng.normal(0.0, params.imu.yawRateBiasRate * std::sqrt(r.imu.period));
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
    const Vec2 fix = rt.pose.position + r.gpsDrift.value + noise;
    rio.setGps(GpsFix{sensorRotation != 0.0 ? rotateBy(fix, sensorRotation) : fix, SimTime{t}});
  }
  const Vec2& heading = fwd[static_cast<std::size_t>(i)];
  if (r.sonar.due(t)) {
    if (params.sonar.rays > 0)
      raySonar.read(i, rt.pose.position, heading, part.statics.edges(), roverBins, r.sensorRng,
                    SimTime{t}, rio.sonarReadings());
    else
      part.sonar.read(i, rt.pose.position, heading, part.statics.edges(), roverBins, r.sensorRng,
                      SimTime{t}, rio.sonarReadings());
  }
  // A blackout (camera.blackout_rate) starts at a due frame and lasts blackout_duration: the
  // frames in flight are lost and none is captured, so none arrives.
  const bool cameraDue = r.camera.due(t);
  if (cameraDue && params.camera.blackoutRate > 0.0 && t >= r.cameraBlackoutUntil &&
      r.hazardRng.bernoulli(1.0 - std::exp(-params.camera.blackoutRate * r.camera.period))) {
    r.cameraBlackoutUntil = t + params.camera.blackoutDuration;
    camera.dropPending(i);
  }
  if (cameraDue && t >= r.cameraBlackoutUntil) {
    captureSlots[static_cast<std::size_t>(i)] =
        camera.capture(i, t, rt.pose.position, heading, cubes, &r.sensorRng);
    captured[static_cast<std::size_t>(i)] = 1;
  }
  camera.deliver(i, t, rio.cameraFrame());  // the frames whose latency has passed
  rio.setGripper(grippers.state(i));
}

// -------------------------------------------------------------------------------- control

void World::Impl::control(double t) {
  for (std::size_t i = 0; i < controllers.size(); ++i)
    if (!truth[i].stopped) controllers[i]->step(SimTime{t}, io[i]);
}

// ------------------------------------------------------------------------------------ act

void World::Impl::act(double t, double tEnd) {
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i) {
    if (truth[i].stopped) continue;  // the gripper stays as it is
    grippers.step(i, io[i].takeGripCommand(), t, tEnd, truth[i], gripperPoint(i), cubes, statics);
  }
}

// ------------------------------------------------------------------------------ integrate

void World::Impl::integrate(double dt) {
  forEachPiece([&](int begin, int end, PartScratch& part) {
    for (int i = begin; i < end; ++i) integrateRover(i, dt, part.statics);
  });
}

void World::Impl::integrateRover(int i, double dt, detail::StaticObstacles& obstacles) {
  const RoverBodyParams& b = params.body;
  RoverTruth& rt = truth[i];
  previous[i] = rt.pose;
  const Vec2 h0 = fwd[i];
  prevFwd[i] = h0;
  const VelocityCommand& cmd = io[i].command();
  double v = std::clamp(std::isfinite(cmd.linear) ? cmd.linear : 0.0, -b.maxSpeed, b.maxSpeed);
  double w =
      std::clamp(std::isfinite(cmd.angular) ? cmd.angular : 0.0, -b.maxTurnRate, b.maxTurnRate);
  if (now() + detail::kTimeEps < params.startDelay) v = w = 0.0;
  if (b.turnTimeConstant > 0.0)  // first-order lag behind the command, exact over the tick
    w = rt.angularVelocity + (w - rt.angularVelocity) * (1.0 - std::exp(-dt / b.turnTimeConstant));
  if (rt.stuck) {
    if (v < 0.0) {
      rt.stuck = false;  // backing off the pile frees the rover
    } else {
      rt.stuckSeconds += dt;
      v = w = 0.0;
      if (b.relocateAfter > 0.0 &&
          (sim[i].stuckSince += dt) >= b.relocateAfter - detail::kTimeEps) {
        // The rules' intervention: moved back off the pile (where the rover came from), freed.
        const Vec2 back = rt.pose.position - b.relocateDistance * h0;
        if (obstacles.contains(back) && obstacles.clearOf(back, b.contactRadius))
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
    const Vec2 h1 = detail::heading(yaw1);
    rt.pose.position += Vec2(radius * (h1.y() - h0.y()), -radius * (h1.x() - h0.x()));
    fwd[i] = wrapped == yaw1 ? h1 : detail::heading(wrapped);
  } else {
    rt.pose.position += v * dt * h0;
    if (wrapped != yaw0) fwd[i] = detail::heading(wrapped);
  }
  rt.pose.yaw = wrapped;
}

// A moving rover's new contact with a pile (body.pile_min_cubes or more under its body at once,
// after fewer) lifts it onto the pile with body.pile_stuck_probability (Rng(seed, Hazards, i)).
void World::Impl::pileHazard() {
  const std::vector<int>& under = pusher.underBody();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (under[i] < 0) continue;  // did not move: the contact state stays as it was
    const bool onPile = under[i] >= params.body.pileMinCubes;
    if (onPile && !sim[i].onPile && !truth[i].stuck && truth[i].linearVelocity > 0.0 &&
        sim[i].hazardRng.bernoulli(params.body.pileStuckProbability)) {
      truth[i].stuck = true;
      sim[i].stuckSince = 0.0;
      ++truth[i].pileStucks;
    }
    sim[i].onPile = onPile;
  }
}

// ------------------------------------------------------------------------- odometry

void World::Impl::updateOdometryAndCarried() {
  forEachPiece([&](int begin, int end, PartScratch&) {
    for (int i = begin; i < end; ++i) updateOdometry(i);
  });
  // The carried cubes after, in rover order: the cube store is shared.
  const int n = static_cast<int>(truth.size());
  for (int i = 0; i < n; ++i)
    if (truth[i].carriedCube >= 0) cubes.moveCarried(truth[i].carriedCube, gripperPoint(i));
}

void World::Impl::updateOdometry(int i) {
  const OdometryParams& op = params.odometry;
  const double dt = params.tick;
  RoverTruth& rt = truth[i];
  RoverSim& r = sim[i];
  // The motion that happened, in the frame of the rover at the tick's start, with
  // multiplicative slip noise; odometry integrates it from the true start pose.
  const Vec2 local = detail::RoverFrame(previous[i].position, prevFwd[i]).toLocal(rt.pose.position);
  const double turn = wrapAngleFast(rt.pose.yaw - previous[i].yaw);
  rt.distance += local.norm();
  const double ls = op.linearNoise > 0.0 ? 1.0 + r.sensorRng.normal(0.0, op.linearNoise) : 1.0;
  const double as = op.angularNoise > 0.0 ? 1.0 + r.sensorRng.normal(0.0, op.angularNoise) : 1.0;
  const Vec2 measured = ls * local;
  const double measuredTurn = as * turn;
  const auto [s, c] = sinCos(r.odometryPose.yaw);
  r.odometryPose.position +=
      Vec2(c * measured.x() - s * measured.y(), s * measured.x() + c * measured.y());
  r.odometryPose.yaw = wrapAngleFast(r.odometryPose.yaw + measuredTurn);
  OdometryReading& odo = io[i].odometryReading();
  odo.linearVelocity = measured.x() / dt;
  odo.angularVelocity = measuredTurn / dt;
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
      throw InputError("world: failure of rover " + std::to_string(f.rover) + " at " + fmt(f.at) +
                       " s: the time must be a finite number >= 0");
  }
  std::stable_sort(failures.begin(), failures.end(),
                   [](const RoverFailure& a, const RoverFailure& b) { return a.at < b.at; });
  impl_->failures = std::move(failures);
  impl_->nextFailure = 0;
}

void World::setPool(TickPool* pool) {
  impl_->pool = pool;
  const std::size_t parts = pool == nullptr ? 1 : static_cast<std::size_t>(pool->threads());
  while (impl_->scratch.size() < parts)
    impl_->scratch.push_back(Impl::PartScratch{impl_->statics, impl_->sonar});
}

void World::addObserver(WorldObserver* observer) {
  if (observer != nullptr) impl_->observers.push_back(observer);
}

void World::tick() {
  impl_->tick();
  for (WorldObserver* o : impl_->observers) o->afterTick(*this);
}

void World::runUntil(SimTime until) {
  while (impl_->now() < until.seconds - detail::kTimeEps) tick();
}

SimTime World::now() const {
  return SimTime{impl_->now()};
}
long World::tickCount() const {
  return impl_->ticks;
}
const Field& World::field() const {
  return impl_->field;
}
const WorldParams& World::params() const {
  return impl_->params;
}
int World::roverCount() const {
  return static_cast<int>(impl_->truth.size());
}
const std::vector<RoverTruth>& World::rovers() const {
  return impl_->truth;
}
const std::vector<CubeTruth>& World::cubes() const {
  return impl_->cubes.cubes();
}
const Controller& World::controller(RoverId id) const {
  if (id.value < 0 || id.index() >= impl_->controllers.size())
    throw InputError("world: no controller for rover " + std::to_string(id.value));
  return *impl_->controllers[id.index()];
}
int World::collected() const {
  return impl_->cubes.collected();
}
int World::carried() const {
  return impl_->cubes.carried();
}
int World::inField() const {
  return static_cast<int>(impl_->cubes.cubes().size()) - impl_->cubes.collected() -
         impl_->cubes.carried();
}
const ContactCounts& World::contacts() const {
  return impl_->contacts.counts();
}
const std::vector<CameraCapture>& World::captures() const {
  return impl_->captures;
}
SimBus& World::bus() {
  return impl_->bus;
}
double World::sensorRotation() const {
  return impl_->sensorRotation;
}
double World::compassError(RoverId id) const {
  return impl_->sim.at(static_cast<std::size_t>(id.value)).imuBias.value;
}

}  // namespace swarmplan
