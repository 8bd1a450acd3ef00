#include "swarmplan/swarm/BaseCodeController.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "swarmplan/maps/SinCos.hpp"
#include "swarmplan/swarm/WaypointDriver.hpp"

namespace swarmplan {

namespace {

enum class Mode { Search, Pickup, Return, Avoid };

constexpr double kNever = -std::numeric_limits<double>::infinity();

DriveParams driveParams(const BaseCodeParams& p) {
  DriveParams d;
  d.cruiseSpeed = p.cruiseSpeed;
  d.maxSpeed = p.maxSpeed;
  d.maxTurnRate = p.maxTurnRate;
  d.turnGain = p.turnGain;
  d.headingTolerance = p.headingTolerance;
  d.reTurnThreshold = p.reTurnThreshold;
  d.waypointTolerance = p.waypointTolerance;
  return d;
}

Vec2 unit(double yaw) {
  return headingVector(yaw);
}

}  // namespace

struct BaseCodeController::Impl {
  std::unique_ptr<SearchStrategy> strategy;  ///< owned; the base code uses two of its roles
  SearchPlanner& planner;
  RoverEventSink& events;
  TeamMember& team;  ///< only drained: the base code has no messages
  BaseCodeParams p;
  Pose2 start;
  WaypointDriver driver;
  Mode mode = Mode::Search;
  Mode avoidReturn = Mode::Search;
  RoverId id;
  int swarmSize = 1;
  double now = 0.0;
  Pose2 pose;

  // Localisation.
  bool initialised = false;
  Vec2 nestOdom{0.0, 0.0};
  std::optional<Vec2> nestMap;
  std::vector<Vec2> gpsOffsets;
  std::size_t gpsNext = 0;
  double lastGps = kNever;

  // The latest frame.
  double lastFrame = kNever;
  bool frameNew = false;
  int frameCubes = 0;
  Vec2 closestCube{0.0, 0.0};
  double closestCamRange = std::numeric_limits<double>::infinity();
  int zoneLeft = 0, zoneRight = 0;

  // Search.
  bool firstLeg = true;
  std::optional<Vec2> waypoint;
  std::optional<Vec2> resume;
  double idleUntil = kNever;
  bool carrying = false;

  // Pickup (PickUpController).
  bool lock = false, timeOut = false;
  double millTimer = 0.0, targetTimer = kNever;
  int nTargets = 0;
  double blockDistance = 0.0, blockYaw = 0.0, camRange = std::numeric_limits<double>::infinity();
  double cmdV = 0.0, cmdErr = 0.0;
  bool closeSent = false, openSent = false;

  // Avoidance (ObstacleController).
  double lastTrigger = kNever;
  bool zoneTrigger = false;
  bool escaping = false;
  Vec2 escapeTarget{0.0, 0.0};

  // Drop-off (DropOffController).
  bool reached = false, circular = false, centreApproach = false, seenEnough = false;
  bool precision = false, released = false;
  double returnTimer = kNever, timerElapsed = -1.0, lastThreshold = 0.0;
  double spinner = 0.0, spinGrowth = 0.0;
  int prevCount = 0, countLeft = 0, countRight = 0;
  Vec2 dropTarget{0.0, 0.0};
  std::vector<TeamEvent> dropped;  ///< announcements: the base code has no messages

  Impl(std::unique_ptr<SearchStrategy> s, const BaseCodeParams& params, const Pose2& st)
      : strategy(std::move(s)),
        planner(strategy->planner()),
        events(strategy->events()),
        team(strategy->team()),
        p(params),
        start(st),
        driver(driveParams(params)) {}

  SearchContext context() const {
    SearchContext c;
    c.id = id;
    c.swarmSize = swarmSize;
    c.now = SimTime{now};
    c.pose = pose;
    c.home = nestOdom;
    return c;
  }

  VelocityCommand precisionCommand(double v, double err) const {
    VelocityCommand c;
    c.linear = std::clamp(v, -p.maxSpeed, p.maxSpeed);
    c.angular = std::clamp(p.precisionTurnGain * err, -p.maxTurnRate, p.maxTurnRate);
    return c;
  }

  Vec2 meanOffset() const {
    Vec2 sum(0.0, 0.0);
    for (const Vec2& o : gpsOffsets) sum += o;
    return sum / static_cast<double>(gpsOffsets.size());
  }

  void localise(RoverIO& io) {
    pose = io.odometry().pose;
    if (!initialised) {
      initialised = true;
      nestOdom = pose.position + p.nestDistance * unit(pose.yaw);
    }
    const std::optional<GpsFix> fix = io.gps();
    if (!fix || !(fix->stamp.seconds > lastGps)) return;
    lastGps = fix->stamp.seconds;
    const Vec2 offset = fix->position - pose.position;
    const std::size_t n = static_cast<std::size_t>(std::max(1, p.gpsAverageCount));
    if (gpsOffsets.size() < n) {
      gpsOffsets.push_back(offset);
    } else {
      gpsOffsets[gpsNext] = offset;
      gpsNext = (gpsNext + 1) % n;
    }
    if (gpsOffsets.size() < n) return;
    const Vec2 mean = meanOffset();
    // The GPS's nest, fixed once the map frame has settled, expressed in the odometry frame.
    if (!nestMap) nestMap = nestOdom + mean;
    const Vec2 diff = (*nestMap - mean) - nestOdom;
    const double d = diff.norm();
    if (d > p.driftTolerance) {
      const Vec2 shift = (p.nestShift / d) * diff;
      nestOdom += shift;
      if (waypoint) *waypoint += shift;  // SearchController::SetCenterLocation moves it too
    }
  }

  void readFrame(RoverIO& io) {
    const CameraFrame& f = io.camera();
    frameNew = f.captured.seconds > lastFrame;
    if (!frameNew) return;
    lastFrame = f.captured.seconds;
    frameCubes = 0;
    zoneLeft = zoneRight = 0;
    closestCamRange = std::numeric_limits<double>::infinity();
    for (const TagDetection& tag : f.tags) {
      // The camera frame's x points right.
      const double camRight = -(tag.relative.y() - p.cameraY);
      if (tag.kind == TagKind::Cube) {
        ++frameCubes;
        const double dx = tag.relative.x() - p.cameraX;
        const double dz = p.cameraHeight - p.tagHeight;
        const double range = std::sqrt(dx * dx + camRight * camRight + dz * dz);
        if (range < closestCamRange) {
          closestCamRange = range;
          closestCube = tag.relative;
        }
        const auto [s, c] = sinCos(pose.yaw);
        events.onCubeSeen(context(),
                          pose.position + Vec2(c * tag.relative.x() - s * tag.relative.y(),
                                               s * tag.relative.x() + c * tag.relative.y()));
      } else if (tag.kind == TagKind::Zone) {
        if (camRight + p.dropCameraOffset > 0.0)
          ++zoneRight;
        else
          ++zoneLeft;
      }
    }
  }

  // ------------------------------------------------------------------------- triggers

  /// ObstacleController::setSonarData/setTagData: true while any trigger holds.
  bool triggered(RoverIO& io) {
    const SonarReadings& s = io.sonar();
    const bool centre = !carrying && s.range[1] < p.triggerRange;
    const bool phys = s.range[0] < p.triggerRange || s.range[2] < p.triggerRange || centre;
    const bool zone = !carrying && frameNew && zoneLeft + zoneRight > 0;
    if (phys || zone) {
      // The turn's direction is chosen when an episode starts and kept until it ends: with
      // nest tags on both halves of the image, the base code's per-frame choice (away from
      // the half with more tags) dithers for ever in this simulator, which cannot tell the
      // tags' orientation (the base code counts only tags seen from outside).
      if (now - lastTrigger >= p.clearTime) zoneTrigger = zone && zoneLeft < zoneRight;
      lastTrigger = now;
    }
    return now - lastTrigger < p.clearTime;
  }

  void startAvoid(RoverIO& io, Mode from) {
    avoidReturn = from;
    mode = Mode::Avoid;
    escaping = false;
    const SonarReadings& s = io.sonar();
    const double nearest = std::min({s.range[0], s.range[1], s.range[2]});
    if (nearest < p.triggerRange)
      events.onObstacle(context(), pose.position + nearest * unit(pose.yaw));
  }

  void avoid(RoverIO& io) {
    if (avoidReturn == Mode::Search && cubeInView()) {
      startPickup(io);
      pickup(io);
      return;
    }
    if (triggered(io)) {
      escaping = false;
      VelocityCommand c;
      c.angular = zoneTrigger ? p.avoidTurnRate : -p.avoidTurnRate;
      io.drive(c);
      return;
    }
    if (!escaping) {
      escaping = true;
      escapeTarget = pose.position + p.escapeDistance * unit(pose.yaw);
      driver.reset();
    }
    const WaypointDriveResult r = driver.step(pose, escapeTarget);
    if (!r.reached) {
      io.drive(r.command);
      return;
    }
    mode = avoidReturn;
    driver.reset();
    if (mode == Mode::Search) waypoint.reset();
    io.drive(VelocityCommand{});
  }

  // --------------------------------------------------------------------------- search

  bool cubeInView() const {
    return !carrying && frameNew && frameCubes > 0 && zoneLeft + zoneRight == 0;
  }

  void search(RoverIO& io) {
    if (cubeInView()) {
      startPickup(io);
      pickup(io);
      return;
    }
    if (triggered(io)) {
      startAvoid(io, Mode::Search);
      avoid(io);
      return;
    }
    if (!waypoint) {
      if (now < idleUntil) {
        io.drive(VelocityCommand{});
        return;
      }
      if (firstLeg) {
        firstLeg = false;
        waypoint = pose.position + p.firstLeg * unit(pose.yaw + kPi);
      } else if (resume) {
        waypoint = resume;
        resume.reset();
      } else {
        const SearchProposal proposal = planner.nextWaypoint(context());
        if (proposal.finished) {
          idleUntil = now + 1.0;
          io.drive(VelocityCommand{});
          return;
        }
        waypoint = proposal.waypoint;
      }
      driver.reset();
    }
    const WaypointDriveResult r = driver.step(pose, *waypoint);
    if (r.reached) waypoint.reset();
    io.drive(r.command);
  }

  // --------------------------------------------------------------------------- pickup

  void resetPickup() {
    lock = timeOut = false;
    nTargets = 0;
    blockDistance = blockYaw = 0.0;
    camRange = std::numeric_limits<double>::infinity();
    cmdV = cmdErr = 0.0;
    closeSent = openSent = false;
  }

  void startPickup(RoverIO& io) {
    resetPickup();
    mode = Mode::Pickup;
    millTimer = now;
    if (io.gripper() != GripperState::Open && io.gripper() != GripperState::Opening)
      io.grip(GripperCommand::Open);  // fingers open for the approach
  }

  void pickup(RoverIO& io) {
    // SetTagData: a nest tag aborts; the closest cube tag is the target.
    if (frameNew && zoneLeft + zoneRight > 0) {
      resetPickup();
      mode = Mode::Search;
      search(io);
      return;
    }
    if (frameNew && frameCubes > 0) {
      nTargets = frameCubes;
      targetTimer = now;
      camRange = closestCamRange;
      const double h = p.assumedCameraHeight;
      blockDistance =
          camRange * camRange - h * h > 0.0 ? std::sqrt(camRange * camRange - h * h) : 1e-5;
      const double camRight = -(closestCube.y() - p.cameraY);
      blockYaw = std::atan((camRight + p.cameraOffsetCorrection) / blockDistance) * 1.05;
    }
    const double td = now - millTimer;
    // ProcessData and the centre sonar's confirmation (here: the gripper holds a cube).
    if ((camRange < p.confirmRange && td < p.confirmBefore) ||
        io.gripper() == GripperState::Holding) {
      if (io.gripper() == GripperState::Holding) {
        carrying = true;
        events.onPickup(context(), pose.position);
        resetPickup();
        startReturn();
        returnStep(io);
        return;
      }
    }
    if (!timeOut) millTimer = now;
    const double t = now - millTimer;
    if (now - targetTimer >= p.targetTimeout) nTargets = 0;
    bool done = false;
    if (nTargets == 0 && !lock) {
      if (!timeOut) {
        cmdV = 0.0;
        cmdErr = -blockYaw;
        timeOut = true;
      } else if (t > 1.0 && t < p.pickupTimeLimit) {
        cmdV = -p.pickupReverseSpeed;
        cmdErr = 0.0;
      }
    } else if (blockDistance > p.lockDistance && !lock) {
      cmdV = std::clamp(blockDistance * p.approachGain, p.approachMinSpeed, p.approachMaxSpeed);
      cmdErr = -blockYaw;
      timeOut = false;
      done = true;
    } else if (!lock) {
      lock = true;
      closeSent = openSent = false;  // the fingers follow each lock's timeline
      cmdV = p.lockSpeed;
      cmdErr = 0.0;
      timeOut = true;
    } else if (t > p.raiseTime) {
      cmdV = -p.pickupReverseSpeed;
      cmdErr = 0.0;
    } else if (t > p.graspTime) {
      cmdV = 0.0;
      cmdErr = 0.0;
      if (!closeSent) {
        io.grip(GripperCommand::Close);
        closeSent = true;
      }
      done = true;
    }
    if (!done) {
      if (t > p.reacquireTime && timeOut) {
        lock = false;
      } else if (t > p.lowerTime && timeOut) {
        cmdV = -p.pickupReverseSpeed;
        cmdErr = 0.0;
        if (!openSent) {
          io.grip(GripperCommand::Open);
          openSent = true;
        }
      }
      if (t > p.pickupTimeLimit && timeOut) {
        resetPickup();
        mode = Mode::Search;
        waypoint.reset();
        io.drive(VelocityCommand{});
        return;
      }
    }
    io.drive(precisionCommand(cmdV, cmdErr));
  }

  // ------------------------------------------------------------------------- drop-off

  void startReturn() {
    mode = Mode::Return;
    reached = circular = centreApproach = seenEnough = precision = released = false;
    returnTimer = kNever;
    timerElapsed = -1.0;
    lastThreshold = now;
    spinner = spinGrowth = 0.0;
    prevCount = countLeft = countRight = 0;
    driver.reset();
  }

  void finishDropoff() {
    carrying = false;
    events.onDropoff(context());
    resume = planner.resumeTarget(context());
    mode = Mode::Search;
    waypoint.reset();
    driver.reset();
  }

  void returnStep(RoverIO& io) {
    if (frameNew) {
      countLeft = zoneLeft;
      countRight = zoneRight;
    }
    if (!reached && triggered(io)) {
      startAvoid(io, Mode::Return);
      avoid(io);
      return;
    }
    const int count = countLeft + countRight;
    if (timerElapsed > -1.0) timerElapsed = now - returnTimer;
    if (reached) {
      if (timerElapsed >= p.backOutTime) {
        finishDropoff();
        io.drive(VelocityCommand{});
        return;
      }
      if (timerElapsed >= p.releaseDelay) {
        if (!released) {
          io.grip(GripperCommand::Open);
          released = true;
        }
        io.drive(precisionCommand(-p.backOutSpeed, 0.0));
      } else {
        io.drive(VelocityCommand{});
      }
      return;
    }
    if (io.gripper() != GripperState::Holding && io.gripper() != GripperState::Closing) {
      // The cube is gone (slipped out): search again.
      carrying = false;
      mode = Mode::Search;
      waypoint.reset();
      io.drive(VelocityCommand{});
      return;
    }
    const double distance = (nestOdom - pose.position).norm();
    if (distance > p.visualDistance && !circular && count == 0) {
      precision = false;
      timerElapsed = 0.0;
      const WaypointDriveResult r = driver.step(pose, nestOdom);
      io.drive(r.command);
      return;
    }
    if (timerElapsed >= p.spiralPeriod) {
      const double radius = p.spiralInitial + spinGrowth;
      dropTarget = nestOdom + radius * unit(spinner);
      spinner += p.spiralStep;
      if (spinner > 2.0 * kPi) spinner -= 2.0 * kPi;
      spinGrowth += p.spiralIncrement;
      circular = true;
      returnTimer = now;
      timerElapsed = 0.0;
      driver.reset();
    }
    bool left = countLeft > 0, right = countRight > 0;
    bool centreSeen = left || right;
    if ((!centreApproach && !seenEnough) || (count > 0 && !seenEnough)) lastThreshold = now;
    if (count > 0 || seenEnough || prevCount > 0) {
      centreSeen = true;
      precision = true;
      if (seenEnough) {
        if (countLeft - 5 > countRight)
          right = false;
        else if (countRight - 5 > countLeft)
          left = false;
      }
      const double turnDirection = seenEnough ? -3.0 : 1.0;
      double v = p.centreSpeed, err = 0.0;
      if (left && right) {
        v = p.centreSpeed;
      } else if (right) {
        v = -p.centringBackSpeed * turnDirection;
        err = -p.centringTurn * turnDirection;
      } else if (left) {
        v = -p.centringBackSpeed * turnDirection;
        err = p.centringTurn * turnDirection;
      }
      if (count > p.enterTagCount) {
        seenEnough = true;
        lastThreshold = now;
      }
      if (count > 0) lastThreshold = now;
      if (count < 1 && seenEnough && now - lastThreshold > p.dropDelay) centreSeen = false;
      centreApproach = true;
      prevCount = count;
      countLeft = countRight = 0;
      io.drive(precisionCommand(v, err));
    } else if (centreApproach) {
      if (now - lastThreshold > p.lostNestTime) {
        seenEnough = centreApproach = precision = circular = false;
        driver.reset();
        io.drive(driver.step(pose, nestOdom).command);
      } else {
        io.drive(precisionCommand(p.centreSpeed, 0.0));
      }
      return;
    } else {
      // The spiral's waypoint.
      io.drive(driver.step(pose, dropTarget).command);
    }
    if (!centreSeen && seenEnough) {
      reached = true;
      centreApproach = false;
      returnTimer = now;
      timerElapsed = 0.0;
    }
  }
};

BaseCodeController::BaseCodeController(std::unique_ptr<SearchStrategy> strategy,
                                       const BaseCodeParams& params, const Pose2& start)
    : impl_(std::make_unique<Impl>(std::move(strategy), params, start)) {}

BaseCodeController::~BaseCodeController() = default;

void BaseCodeController::step(SimTime now, RoverIO& io) {
  Impl& m = *impl_;
  m.now = now.seconds;
  m.id = io.id();
  m.swarmSize = io.swarmSize();
  m.localise(io);
  m.readFrame(io);
  switch (m.mode) {
    case Mode::Search:
      m.search(io);
      break;
    case Mode::Pickup:
      m.pickup(io);
      break;
    case Mode::Return:
      m.returnStep(io);
      break;
    case Mode::Avoid:
      m.avoid(io);
      break;
  }
  m.dropped.clear();
  m.team.takeAnnouncements(m.dropped);
}

std::string_view BaseCodeController::stateName() const {
  const Impl& m = *impl_;
  switch (m.mode) {
    case Mode::Search:
      return "search";
    case Mode::Pickup:
      return m.lock ? "pickup" : "approach";
    case Mode::Return:
      return m.reached || m.circular || m.precision ? "dropoff" : "return";
    case Mode::Avoid:
      return "avoid";
  }
  return "search";
}

Vec2 BaseCodeController::nestEstimate() const {
  return impl_->nestOdom;
}
const SearchStrategy& BaseCodeController::strategy() const {
  return *impl_->strategy;
}

}  // namespace swarmplan
