#include "swarmplan/swarm/BehaviourController.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "PathNavigator.hpp"
#include "swarmplan/maps/RoverIndex.hpp"
#include "swarmplan/maps/SinCos.hpp"
#include "swarmplan/swarm/FrameCalibrator.hpp"
#include "swarmplan/swarm/HomeEstimator.hpp"
#include "swarmplan/swarm/PoseEstimator.hpp"
#include "swarmplan/swarm/WaypointDriver.hpp"

namespace swarmplan {

std::string_view toString(BehaviourState s) {
  switch (s) {
    case BehaviourState::Calibrate:
      return "calibrate";
    case BehaviourState::Search:
      return "search";
    case BehaviourState::Approach:
      return "approach";
    case BehaviourState::Pickup:
      return "pickup";
    case BehaviourState::Return:
      return "return";
    case BehaviourState::Dropoff:
      return "dropoff";
    case BehaviourState::Resume:
      return "resume";
    case BehaviourState::Avoid:
      return "avoid";
  }
  return "unknown";
}

namespace {

/// A pose with the sine and cosine of its yaw worked out once, for many points.
struct PoseFrame {
  PoseFrame() = default;
  explicit PoseFrame(const Pose2& pose) : position(pose.position), sc(sinCos(pose.yaw)) {}
  [[nodiscard]] Vec2 toField(const Vec2& relative) const {
    const double s = sc.sin, c = sc.cos;
    return position +
           Vec2(c * relative.x() - s * relative.y(), s * relative.x() + c * relative.y());
  }
  Vec2 position{0.0, 0.0};
  SinCos sc{0.0, 1.0};
};

Vec2 toField(const Pose2& pose, const Vec2& relative) {
  return PoseFrame(pose).toField(relative);
}
Vec2 toRover(const Pose2& pose, const Vec2& field) {
  const Vec2 d = field - pose.position;
  const auto [s, c] = sinCos(pose.yaw);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

// Distance along the ray p + t d (d unit) at which it enters the axis-aligned square of
// half-side h around c; 0 when p is inside, +inf when the ray misses.
double rayEntersSquare(const Vec2& p, const Vec2& d, const Vec2& c, double h) {
  double tNear = 0.0, tFar = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 2; ++a) {
    const double lo = c[a] - h - p[a], hi = c[a] + h - p[a];
    if (std::abs(d[a]) < 1e-12) {
      if (lo > 0.0 || hi < 0.0) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = lo / d[a], t1 = hi / d[a];
    if (t0 > t1) std::swap(t0, t1);
    tNear = std::max(tNear, t0);
    tFar = std::min(tFar, t1);
  }
  return tNear <= tFar ? tNear : std::numeric_limits<double>::infinity();
}

/// The strategy-level view of a Bus message; nullopt for what goes to the shared map instead.
std::optional<TeamEvent> toTeamEvent(const Envelope& e) {
  TeamEvent t;
  t.from = e.from;
  t.sent = e.sent;
  return std::visit(
      [&](const auto& m) -> std::optional<TeamEvent> {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, PoseMessage>) {
          t.kind = TeamEvent::Kind::PeerPose;
          t.point = m.pose.position;
          t.yaw = m.pose.yaw;
        } else if constexpr (std::is_same_v<M, VisitedMessage> ||
                             std::is_same_v<M, ObstacleMessage> ||
                             std::is_same_v<M, CalibrationMessage>) {
          return std::nullopt;  // the shared map's, and the behaviour's own calibration
        } else if constexpr (std::is_same_v<M, PickupMessage>) {
          t.kind = TeamEvent::Kind::Pickup;
          t.point = m.point;
        } else if constexpr (std::is_same_v<M, CubeSightingMessage>) {
          t.kind = TeamEvent::Kind::CubeSighting;
          t.point = m.point;
          t.value = m.count;
        } else if constexpr (std::is_same_v<M, CubeLeftMessage>) {
          t.kind = TeamEvent::Kind::CubeLeft;
          t.point = m.point;
        } else if constexpr (std::is_same_v<M, ClaimMessage>) {
          t.kind = TeamEvent::Kind::Claim;
          t.point = m.point;
          t.value = m.task;
        } else if constexpr (std::is_same_v<M, RoleChangeMessage>) {
          t.kind = TeamEvent::Kind::RoleChange;
          t.value = m.role;
        } else if constexpr (std::is_same_v<M, PartDoneMessage>) {
          t.kind = TeamEvent::Kind::PartDone;
          t.value = m.part;
        }
        return t;
      },
      e.message);
}

Message toMessage(const TeamEvent& t) {
  switch (t.kind) {
    case TeamEvent::Kind::PeerPose:
      return PoseMessage{Pose2{t.point, t.yaw}};
    case TeamEvent::Kind::Visited:
      return VisitedMessage{t.point};
    case TeamEvent::Kind::CubeSighting:
      return CubeSightingMessage{t.point, t.value};
    case TeamEvent::Kind::Pickup:
      return PickupMessage{t.point};
    case TeamEvent::Kind::CubeLeft:
      return CubeLeftMessage{t.point};
    case TeamEvent::Kind::Claim:
      return ClaimMessage{t.value, t.point};
    case TeamEvent::Kind::RoleChange:
      return RoleChangeMessage{t.value};
    case TeamEvent::Kind::PartDone:
      return PartDoneMessage{t.value};
  }
  return PoseMessage{};
}

enum class PickupPhase { Closing, Reopening, BackingOff };
enum class DropoffPhase { Spiral, DriveIn, Release, BackOut };
enum class AvoidPhase { Turning, Escape };

}  // namespace

struct BehaviourController::Impl {
  Impl(std::unique_ptr<SearchStrategy> s, const BehaviourParams& p, const Pose2& start,
       const BehaviourEnvironment& env)
      : strategy(std::move(s)),
        planner(strategy->planner()),
        events(strategy->events()),
        routing(strategy->routing()),
        team(strategy->team()),
        params(p),
        environment(env),
        listening(team.hearsTeam()),
        pose(p.localisation, start),
        home(HomeEstimatorOptions{p.dropoff.zoneSide, p.localisation.homeUpdateGain,
                                  p.localisation.zoneTagTolerance}),
        driver(p.drive),
        navigator(p.path, p.drive, env),
        calibrator(p.calibration, start, env.fieldRotation),
        state(calibrator.estimated() ? BehaviourState::Calibrate : BehaviourState::Search) {}

  std::unique_ptr<SearchStrategy> strategy;  ///< owned; used through its four roles:
  SearchPlanner& planner;
  RoverEventSink& events;
  CubeRouting& routing;
  TeamMember& team;
  BehaviourParams params;
  BehaviourEnvironment environment;
  bool listening = false;  ///< the strategy hears the swarm: read the inbox every tick
  PoseEstimator pose;
  HomeEstimator home;
  WaypointDriver driver;
  PathNavigator navigator;     ///< around known obstacles in search, return and resume
  FrameCalibrator calibrator;  ///< the field's frame in the sensors' frames
  BehaviourState state = BehaviourState::Search;

  // Per-tick inputs, refreshed at the top of step().
  SimTime now;
  RoverId id;
  int swarmSize = 1;
  bool newFrame = false;
  bool zoneSeen = false;       ///< the new frame shows zone tags
  bool zoneInView = false;     ///< the latest frame showed zone tags (kept until the next frame)
  double zoneTurnSign = 1.0;   ///< turn direction away from the zone tags of that frame
  bool cubeSeen = false;       ///< the new frame shows a cube outside the zone
  Vec2 nearestCube{0.0, 0.0};  ///< field frame, of the nearest such cube
  double lastFrameCaptured = -std::numeric_limits<double>::infinity();
  double nextPoseBroadcast = -std::numeric_limits<double>::infinity();

  // The swarm, heard when listening.
  /// 24 bytes: a listening rover updates one for every pose message it hears.
  struct PeerSighting {
    double x = 0.0, y = 0.0;  ///< where it said it was
    double heard = 0.0;       ///< when it said so
  };
  std::vector<PeerSighting> peers;  ///< in the order first heard
  RoverIndex peerIndex;             ///< where each id sits in peers
  std::vector<TeamEvent> announcements;

  // Search.
  bool haveWaypoint = false;
  Vec2 waypoint{0.0, 0.0};
  double nextAsk = -std::numeric_limits<double>::infinity();
  // Approach.
  Vec2 cubeTarget{0.0, 0.0};
  double lastSighting = 0.0;
  bool creeping = false;
  bool creepAligned = false;
  Vec2 creepStart{0.0, 0.0};  ///< odometry position when the blind creep began
  double creepLength = 0.0;
  // Pickup.
  PickupPhase pickupPhase = PickupPhase::Closing;
  double grabStart = 0.0;
  double phaseStart = 0.0;
  int retries = 0;
  bool grabbed = false;
  // Delivery: where the strategy asked for the cube held to go (nullopt: the zone).
  std::optional<Vec2> delivery;
  // Dropoff.
  DropoffPhase dropoffPhase = DropoffPhase::Spiral;
  Vec2 dropTarget{0.0, 0.0};
  bool dropAimed = false;        ///< dropTarget was set from zone tags seen by the camera
  bool driveInTurning = false;   ///< driving in, the rover is turning in place to its aim
  Vec2 dropEdge{0.0, 0.0};       ///< the seen near edge (mean of its tags), field frame
  Vec2 dropDirection{1.0, 0.0};  ///< unit, from the viewer toward that edge
  Pose2 zoneTagsViewer;          ///< pose estimate when the latest zone tags were captured
  Vec2 zoneTagsMean{0.0, 0.0};   ///< their mean, field frame
  int reanchorsSeen = 0;
  int spiralStep = 0;
  double spiralPhase = 0.0;
  // Resume.
  std::optional<Vec2> resumeTarget;
  // Avoid.
  AvoidPhase avoidPhase = AvoidPhase::Turning;
  BehaviourState interrupted = BehaviourState::Search;
  double turnSign = 1.0;
  double clearSince = -1.0;
  double avoidSince = 0.0;   ///< when the rover entered the avoid state
  bool crowdEscape = false;  ///< escaping a crowd toward the widest sonar, not a clear view
  Vec2 escapeTarget{0.0, 0.0};

  [[nodiscard]] SearchContext context() const {
    return SearchContext{id, swarmSize, now, pose.pose(), home.estimate(), environment.map};
  }

  void hear(const Inbox& inbox) {
    const SearchContext ctx = context();
    for (const Envelope& e : inbox) {
      if (const auto* p = std::get_if<PoseMessage>(&e.message)) {
        const int known = peerIndex.find(e.from);
        if (known < 0) {
          peerIndex.set(e.from, static_cast<int>(peers.size()));
          peers.push_back(PeerSighting{p->pose.position.x(), p->pose.position.y(), e.sent.seconds});
        } else {
          PeerSighting& s = peers[static_cast<std::size_t>(known)];
          s.x = p->pose.position.x();
          s.y = p->pose.position.y();
          s.heard = e.sent.seconds;
        }
      }
      if (const std::optional<TeamEvent> t = toTeamEvent(e)) team.onTeamEvent(ctx, *t);
    }
  }

  /// A sonar hit at `point` near a rover heard recently is that rover.
  [[nodiscard]] bool nearPeer(const Vec2& point) const {
    const double r2 = params.avoidance.peerRadius * params.avoidance.peerRadius;
    for (const PeerSighting& s : peers)
      if (now.seconds - s.heard <= params.avoidance.peerPoseMaxAge &&
          (Vec2(s.x, s.y) - point).squaredNorm() <= r2)
        return true;
    return false;
  }

  /// The start phase: average the compass, publish the estimate and hear the team's. Returns
  /// whether the phase goes on; when it has ended, the state is search.
  bool calibrate(RoverIO& io) {
    calibrator.observe(now, io.imu());  // the first one starts the phase's clock
    if (const std::optional<double> offset = calibrator.takeAnnouncement(now, io.id()))
      io.broadcast(CalibrationMessage{*offset});
    for (const Envelope& e : io.inbox())
      if (const auto* c = std::get_if<CalibrationMessage>(&e.message))
        calibrator.hear(e.from, c->compassOffset);
    if (calibrator.calibrating(now)) return true;
    state = BehaviourState::Search;
    return false;
  }

  /// A PoseMessage every localisation.pose_broadcast_period.
  void broadcastPose(RoverIO& io) {
    if (now.seconds < nextPoseBroadcast) return;
    io.broadcast(PoseMessage{pose.pose()});
    nextPoseBroadcast = now.seconds + params.localisation.poseBroadcastPeriod;
  }

  void announce(RoverIO& io) {
    announcements.clear();
    team.takeAnnouncements(announcements);
    for (const TeamEvent& t : announcements) io.broadcast(toMessage(t));
  }

  void senseCamera(const CameraFrame& frame) {
    newFrame = frame.captured.seconds > lastFrameCaptured;
    zoneSeen = false;
    cubeSeen = false;
    if (!newFrame) return;
    lastFrameCaptured = frame.captured.seconds;
    // The frame is ~0.6 s old: place its tags from where the rover was when it was captured.
    const Pose2 viewer = pose.poseAt(frame.captured);
    calibrator.observeZone(viewer.yaw, frame.tags);  // nest tags track the compass's drift
    // Driving in, the near edge is trusted until the rover is over it; releasing and backing
    // out, the home estimate stays as it is.
    const bool dropping = state == BehaviourState::Dropoff;
    const bool homeFrozen =
        dropping &&
        (dropoffPhase == DropoffPhase::Release || dropoffPhase == DropoffPhase::BackOut ||
         (dropoffPhase == DropoffPhase::DriveIn && home.contains(viewer.position)));
    double zoneLateral = 0.0;
    for (const TagDetection& t : frame.tags) {
      if (t.kind != TagKind::Zone) continue;
      zoneSeen = true;
      zoneLateral += t.relative.y();
    }
    zoneInView = zoneSeen;
    // Zone on the left (y > 0): turn right, clockwise.
    if (zoneSeen) zoneTurnSign = zoneLateral > 0.0 ? -1.0 : 1.0;
    if (zoneSeen && !homeFrozen) home.update(viewer, frame.tags);
    // Where the zone tags of this frame lie (field frame, placed from the pose at capture, so
    // the odometry since then is compensated): the drive-in aims at what the camera sees.
    // (A frame without tags needs no sine and cosine.)
    const PoseFrame viewerFrame = frame.tags.empty() ? PoseFrame() : PoseFrame(viewer);
    if (zoneSeen) {
      Vec2 sum{0.0, 0.0};
      int n = 0;
      for (const TagDetection& t : frame.tags) {
        if (t.kind != TagKind::Zone) continue;
        sum += viewerFrame.toField(t.relative);
        ++n;
      }
      zoneTagsViewer = viewer;
      zoneTagsMean = sum / n;
      if (dropping && dropoffPhase == DropoffPhase::DriveIn) aimAtZoneTags();
    }
    double best = std::numeric_limits<double>::infinity();
    const SearchContext ctx = context();
    for (const TagDetection& t : frame.tags) {
      if (t.kind != TagKind::Cube) continue;
      const Vec2 where = viewerFrame.toField(t.relative);
      if (home.contains(where)) continue;  // already collected
      events.onCubeSeen(ctx, where);
      if (!routing.wantsCube(ctx, where)) continue;
      const double r = t.relative.squaredNorm();
      if (r < best) {
        best = r;
        nearestCube = where;
        cubeSeen = true;
      }
    }
  }

  // Avoidance is wanted when a sonar reads under the trigger range; approaching or carrying
  // a cube, the centre sonar may be seeing that cube.
  [[nodiscard]] bool obstacleAhead(const SonarReadings& sonar, bool ignoreNearCentre) const {
    const double trigger = params.avoidance.triggerRange;
    const double centre = sonar.range[1];
    const bool centreHit =
        centre < trigger && !(ignoreNearCentre && centre < params.avoidance.cubeIgnoreRange);
    return sonar.range[0] < trigger || sonar.range[2] < trigger || centreHit;
  }

  /// The zone in view blocks a rover that holds no cube and is searching or resuming.
  [[nodiscard]] bool zoneBlocks() const {
    if (!params.avoidance.avoidZone || !zoneInView) return false;
    const BehaviourState s = state == BehaviourState::Avoid ? interrupted : state;
    return s == BehaviourState::Search || s == BehaviourState::Resume;
  }

  /// In a crowd: escapes along the widest sonar when it has crowdRange of room; false if none.
  bool startCrowdEscape(const SonarReadings& sonar) {
    std::size_t widest = 0;
    for (std::size_t i = 1; i < 3; ++i)
      if (sonar.range[i] > sonar.range[widest]) widest = i;
    if (sonar.range[widest] < params.avoidance.crowdRange) return false;
    const double aim = (1.0 - static_cast<double>(widest)) * params.avoidance.sonarSideAngle;
    const double d = std::min(params.avoidance.escapeDistance,
                              sonar.range[widest] - params.avoidance.crowdRange);
    if (d <= 0.0) return false;
    avoidPhase = AvoidPhase::Escape;
    crowdEscape = true;
    escapeTarget = toField(pose.pose(), d * headingVector(aim));
    driver.reset();
    return true;
  }

  /// Turns away from the zone; unlike an obstacle it is not reported to anyone.
  void startZoneAvoid() {
    if (state != BehaviourState::Avoid) {
      interrupted = state;
      avoidSince = now.seconds;
    }
    state = BehaviourState::Avoid;
    crowdEscape = false;
    avoidPhase = AvoidPhase::Turning;
    clearSince = -1.0;
    turnSign = zoneTurnSign;
  }

  void startAvoid(const SonarReadings& sonar, RoverIO& io) {
    if (state != BehaviourState::Avoid) {
      interrupted = state;
      avoidSince = now.seconds;
    }
    state = BehaviourState::Avoid;
    crowdEscape = false;
    avoidPhase = AvoidPhase::Turning;
    clearSince = -1.0;
    // Away from the nearer side: left nearer -> turn right (clockwise, negative).
    turnSign = sonar.range[0] < sonar.range[2] ? -1.0 : 1.0;
    int nearest = 0;
    for (int i = 1; i < 3; ++i)
      if (sonar.range[static_cast<std::size_t>(i)] < sonar.range[static_cast<std::size_t>(nearest)])
        nearest = i;
    const double aim = (1 - nearest) * params.avoidance.sonarSideAngle;  // left +, right -
    const double r = sonar.range[static_cast<std::size_t>(nearest)];
    const Vec2 point = toField(pose.pose(), r * headingVector(aim));
    if (listening && nearPeer(point)) return;  // another rover, not an obstacle
    io.broadcast(ObstacleMessage{point});
    events.onObstacle(context(), point);
  }

  void enterSearch() {
    state = BehaviourState::Search;
    haveWaypoint = false;
    driver.reset();
    navigator.reset();
  }
  void enterApproach() {
    state = BehaviourState::Approach;
    cubeTarget = nearestCube;
    lastSighting = now.seconds;
    creeping = false;
    creepAligned = false;
    driver.reset();
  }
  void enterPickup(RoverIO& io) {
    state = BehaviourState::Pickup;
    pickupPhase = PickupPhase::Closing;
    grabStart = phaseStart = now.seconds;
    retries = 0;
    grabbed = false;
    io.grip(GripperCommand::Close);
  }
  void enterDropoff(DropoffPhase phase) {
    state = BehaviourState::Dropoff;
    dropoffPhase = phase;
    driver.reset();
    phaseStart = now.seconds;
    if (phase == DropoffPhase::Spiral) {
      spiralStep = 0;
      spiralPhase = pose.pose().yaw;
    } else if (phase == DropoffPhase::DriveIn) {
      dropAimed = false;
      driveInTurning = true;
      if (zoneSeen) {
        aimAtZoneTags();
      } else {
        aimDriveIn();
      }
    }
  }
  // Drive toward the zone tags in view until driveInDistance past them. The first sighting is
  // the near edge; later frames refine it, but tags well beyond it (the far edge, seen once the
  // rover is over the zone) are ignored. The target is kept in the odometry-smooth estimate
  // frame: re-anchors are undone on it (see step()), so GPS never moves it.
  void aimAtZoneTags() {
    Vec2 d = zoneTagsMean - zoneTagsViewer.position;
    const double len = d.norm();
    d = len > 1e-6 ? Vec2(d / len) : headingVector(zoneTagsViewer.yaw);
    if (dropAimed) {
      // Turning in place, the camera sweeps along the edge and the mean of the tags it sees
      // moves with the heading: re-aiming then chases the view and the turn never ends.
      if (driveInTurning) return;
      // Close to the edge the camera sees only the side edges (or the far one): keep the aim.
      const double ahead = (dropEdge - pose.pose().position).dot(dropDirection);
      if (ahead < params.pickup.gripperOffset + params.dropoff.driveInDistance) return;
      if ((zoneTagsMean - dropEdge).dot(dropDirection) > 0.5 * params.dropoff.zoneSide) return;
      if (d.dot(dropDirection) < std::cos(params.dropoff.reaimMaxAngle)) return;
    }
    dropAimed = true;
    dropEdge = zoneTagsMean;
    dropDirection = d;
    dropTarget = dropEdge + params.dropoff.driveInDistance * dropDirection;
  }
  // Drive past the estimated zone edge by driveInDistance, toward the centre (never beyond it).
  void aimDriveIn() {
    const Vec2 p = pose.pose().position;
    const Vec2 toHome = home.estimate() - p;
    const double dist = toHome.norm();
    if (dist < 1e-9) {
      dropTarget = p;
      return;
    }
    const Vec2 dir = toHome / dist;
    double entry = rayEntersSquare(p, dir, home.estimate(), 0.5 * params.dropoff.zoneSide);
    if (!std::isfinite(entry)) entry = dist;
    dropTarget = p + std::min(entry + params.dropoff.driveInDistance, dist) * dir;
  }
  void enterResume() {
    state = BehaviourState::Resume;
    resumeTarget = planner.resumeTarget(context());
    driver.reset();
    navigator.reset();
    if (!resumeTarget) enterSearch();
  }

  VelocityCommand search() {
    if (cubeSeen) {
      enterApproach();  // stop for this tick; the approach drives from the next one
      return {};
    }
    if (!haveWaypoint) {
      if (now.seconds < nextAsk) return {};
      const SearchProposal p = planner.nextWaypoint(context());
      if (p.finished) {
        nextAsk = now.seconds + params.drive.idleRetryPeriod;
        return {};
      }
      waypoint = p.waypoint;
      haveWaypoint = true;
      driver.reset();
      navigator.reset();
    }
    const WaypointDriveResult r =
        navigator.step(now.seconds, pose.pose(), waypoint, params.drive.cruiseSpeed,
                       params.drive.waypointTolerance, driver);
    if (r.reached) haveWaypoint = false;
    return r.command;
  }

  VelocityCommand approach(const OdometryReading& odometry, RoverIO& io) {
    const PickupParams& pp = params.pickup;
    if (cubeSeen) {
      // A sighting refines the target when it is the same cube (within creepDistance), or
      // replaces it by a nearer one before the creep. Turning in place toward one cube can
      // show another (frames are 0.6 s old), and switching back and forth never converged.
      const Vec2 p = pose.pose().position;
      const bool same = (nearestCube - cubeTarget).norm() <= pp.creepDistance;
      const bool nearer = (nearestCube - p).norm() < (cubeTarget - p).norm();
      if (same || (!creeping && nearer)) {
        cubeTarget = nearestCube;
        lastSighting = now.seconds;
      }
    }
    const Pose2& p = pose.pose();
    if (!creeping) {
      if (now.seconds - lastSighting > pp.lostTimeout) {
        enterSearch();
        return {};
      }
      // Drive the rover centre until the cube is creepDistance beyond the gripper point.
      const WaypointDriveResult r =
          driver.step(p, cubeTarget, pp.approachSpeed, pp.gripperOffset + pp.creepDistance);
      if (!r.reached) return r.command;
      creeping = true;
      creepAligned = false;
    }
    const Vec2 rel = toRover(p, cubeTarget);
    if (!creepAligned) {
      const double err = std::atan2(rel.y(), rel.x());
      if (std::abs(err) >= params.drive.headingTolerance && rel.norm() > 1e-6) {
        const double w = std::clamp(params.drive.turnGain * err, -params.drive.maxTurnRate,
                                    params.drive.maxTurnRate);
        return {0.0, w};
      }
      creepAligned = true;
      creepStart = odometry.pose.position;
      creepLength = std::max(0.0, rel.norm() - pp.gripperOffset);
    }
    // Blind creep measured on raw odometry, immune to GPS re-anchoring.
    if ((odometry.pose.position - creepStart).norm() < creepLength)
      return {std::min(pp.creepSpeed, params.drive.maxSpeed), 0.0};
    enterPickup(io);
    return {};
  }

  VelocityCommand pickup(GripperState gripper, RoverIO& io) {
    const PickupParams& pp = params.pickup;
    const bool timeUp = now.seconds - grabStart >= pp.giveUpTime;
    switch (pickupPhase) {
      case PickupPhase::Closing:
        if (gripper == GripperState::Holding) {
          grabbed = true;
          const Vec2 where = toField(pose.pose(), Vec2(pp.gripperOffset, 0.0));
          io.broadcast(PickupMessage{where});
          events.onPickup(context(), where);
          delivery = routing.deliveryPoint(context());
          pickupPhase = PickupPhase::BackingOff;
          phaseStart = now.seconds;
        } else if (timeUp || (gripper == GripperState::Empty && retries >= pp.maxRetries)) {
          io.grip(GripperCommand::Open);
          pickupPhase = PickupPhase::BackingOff;
          phaseStart = now.seconds;
        } else if (gripper == GripperState::Empty) {
          ++retries;
          io.grip(GripperCommand::Open);
          pickupPhase = PickupPhase::Reopening;
          phaseStart = now.seconds;
        }
        return {};
      case PickupPhase::Reopening:
        if (timeUp) {
          pickupPhase = PickupPhase::BackingOff;
          phaseStart = now.seconds;
        } else if (gripper == GripperState::Open || now.seconds - phaseStart >= pp.releaseTimeout) {
          io.grip(GripperCommand::Close);
          pickupPhase = PickupPhase::Closing;
          phaseStart = now.seconds;
        }
        return {};
      case PickupPhase::BackingOff:
        if (now.seconds - phaseStart < pp.backOffTime) return {-pp.backOffSpeed, 0.0};
        if (grabbed) {
          state = BehaviourState::Return;
          driver.reset();
          navigator.reset();
        } else {
          enterSearch();
        }
        return {};
    }
    return {};
  }

  VelocityCommand goHome(GripperState gripper, RoverIO& io) {
    if (gripper != GripperState::Holding && gripper != GripperState::Closing) {
      enterSearch();  // the cube is gone: nothing to deliver
      return {};
    }
    if (delivery) {
      // Put the cube down where the strategy asked: the fingers over the point.
      const WaypointDriveResult r =
          navigator.step(now.seconds, pose.pose(), *delivery, params.drive.cruiseSpeed,
                         params.pickup.gripperOffset, driver);
      if (!r.reached) return r.command;
      io.grip(GripperCommand::Open);
      state = BehaviourState::Dropoff;
      dropoffPhase = DropoffPhase::Release;
      phaseStart = now.seconds;
      driver.reset();
      return {};
    }
    if (zoneSeen) {
      enterDropoff(DropoffPhase::DriveIn);
      return dropoff(gripper, io);
    }
    const WaypointDriveResult r =
        navigator.step(now.seconds, pose.pose(), home.estimate(), params.drive.cruiseSpeed,
                       params.dropoff.zoneReachedDistance, driver);
    if (r.reached) {
      enterDropoff(DropoffPhase::Spiral);
      return dropoff(gripper, io);
    }
    return r.command;
  }

  VelocityCommand dropoff(GripperState gripper, RoverIO& io) {
    const DropoffParams& dp = params.dropoff;
    switch (dropoffPhase) {
      case DropoffPhase::Spiral: {
        if (zoneSeen) {
          enterDropoff(DropoffPhase::DriveIn);
          return dropoff(gripper, io);
        }
        const double r = (spiralStep + 1) * dp.spiralGrowth;
        const double a = spiralPhase + spiralStep * dp.spiralStepAngle;
        const Vec2 target = home.estimate() + r * headingVector(a);
        const WaypointDriveResult res = driver.step(pose.pose(), target);
        if (res.reached) {
          ++spiralStep;
          driver.reset();
        }
        return res.command;
      }
      case DropoffPhase::DriveIn: {
        const WaypointDriveResult res = driver.step(pose.pose(), dropTarget);
        driveInTurning = res.command.linear == 0.0;
        if (!res.reached && now.seconds - phaseStart < dp.driveInTimeout) return res.command;
        io.grip(GripperCommand::Open);
        dropoffPhase = DropoffPhase::Release;
        phaseStart = now.seconds;
        return {};
      }
      case DropoffPhase::Release:
        if (gripper == GripperState::Open || gripper == GripperState::Empty ||
            now.seconds - phaseStart >= params.pickup.releaseTimeout) {
          if (delivery) {
            events.onCubeLeft(context(),
                              toField(pose.pose(), Vec2(params.pickup.gripperOffset, 0.0)));
            delivery.reset();
          } else {
            events.onDropoff(context());
          }
          dropoffPhase = DropoffPhase::BackOut;
          phaseStart = now.seconds;
        }
        return {};
      case DropoffPhase::BackOut:
        if (now.seconds - phaseStart < dp.backOutTime) return {-dp.backOutSpeed, 0.0};
        enterResume();
        return {};
    }
    return {};
  }

  VelocityCommand resume() {
    if (cubeSeen) {
      enterApproach();
      return {};
    }
    if (!resumeTarget) {
      enterSearch();
      return {};
    }
    const WaypointDriveResult r =
        navigator.step(now.seconds, pose.pose(), *resumeTarget, params.drive.cruiseSpeed,
                       params.drive.waypointTolerance, driver);
    if (r.reached) {
      resumeTarget.reset();
      enterSearch();
    }
    return r.command;
  }

  VelocityCommand avoid(const SonarReadings& sonar, bool ignoreNearCentre, RoverIO& io) {
    const bool obstacle = obstacleAhead(sonar, ignoreNearCentre);
    const bool blocked = obstacle || zoneBlocks();
    if (avoidPhase == AvoidPhase::Turning) {
      if (blocked) {
        clearSince = -1.0;
      } else if (clearSince < 0.0) {
        clearSince = now.seconds;
      }
      if (clearSince >= 0.0 && now.seconds - clearSince >= params.avoidance.clearTime) {
        avoidPhase = AvoidPhase::Escape;
        escapeTarget = toField(pose.pose(), Vec2(params.avoidance.escapeDistance, 0.0));
        driver.reset();
      } else if (obstacle && now.seconds - avoidSince >= params.avoidance.crowdTurnTime &&
                 startCrowdEscape(sonar)) {
        // Other rovers all round: waiting for a clear view may take for ever.
      } else {
        return {0.0, turnSign * std::min(params.avoidance.turnRate, params.drive.maxTurnRate)};
      }
    }
    // A crowd escape stops only for what is nearer than the crowd range straight ahead.
    const double ahead = sonar.range[1];
    const bool crowdBlocked = ahead < params.avoidance.crowdRange &&
                              !(ignoreNearCentre && ahead < params.avoidance.cubeIgnoreRange);
    const bool stop = crowdEscape ? (zoneBlocks() || crowdBlocked) : blocked;
    if (stop) {
      if (obstacle) {
        startAvoid(sonar, io);
      } else {
        startZoneAvoid();
      }
      return {0.0, turnSign * std::min(params.avoidance.turnRate, params.drive.maxTurnRate)};
    }
    const WaypointDriveResult r = driver.step(pose.pose(), escapeTarget);
    if (!r.reached) return r.command;
    state = interrupted;
    crowdEscape = false;
    driver.reset();
    navigator.reset();  // off the course it had: check the line (or plan) from here
    // The old search waypoint may lie behind the obstacle: ask for a fresh one.
    if (state == BehaviourState::Search) haveWaypoint = false;
    return {};
  }
};

BehaviourController::BehaviourController(std::unique_ptr<SearchStrategy> strategy,
                                         const BehaviourParams& params, const Pose2& start,
                                         const BehaviourEnvironment& environment)
    : impl_(std::make_unique<Impl>(std::move(strategy), params, start, environment)) {}

BehaviourController::~BehaviourController() = default;

void BehaviourController::step(SimTime now, RoverIO& io) {
  Impl& m = *impl_;
  m.now = now;
  m.id = io.id();
  m.swarmSize = io.swarmSize();
  if (m.state == BehaviourState::Calibrate && m.calibrate(io)) {
    // Standing on the start pose: the team still hears it (a strategy that listens takes a
    // silent rover for a failed one and shares its part out) and it hears the team.
    if (m.listening) m.hear(io.inbox());
    m.broadcastPose(io);
    io.drive(VelocityCommand{});
    return;
  }
  const OdometryReading odometry = m.calibrator.toField(io.odometry());
  m.pose.update(now, odometry, m.calibrator.toField(io.imu()), m.calibrator.toField(io.gps()));
  if (m.pose.reanchorCount() != m.reanchorsSeen) {
    m.reanchorsSeen = m.pose.reanchorCount();
    // The estimate jumped; a drive-in target measured from the camera moves with it, so that
    // it stays where it was relative to the rover.
    if (m.state == BehaviourState::Dropoff && m.dropoffPhase == DropoffPhase::DriveIn) {
      m.dropTarget += m.pose.lastCorrection();
      m.dropEdge += m.pose.lastCorrection();
    }
  }
  if (m.listening) m.hear(io.inbox());
  m.senseCamera(io.camera());

  m.broadcastPose(io);

  const SonarReadings& sonar = io.sonar();
  const GripperState gripper = io.gripper();
  const bool carrying =
      m.state == BehaviourState::Return ||
      (m.state == BehaviourState::Avoid && m.interrupted == BehaviourState::Return);
  const bool ignoreNearCentre =
      carrying || m.state == BehaviourState::Approach ||
      (m.state == BehaviourState::Avoid && m.interrupted == BehaviourState::Approach);
  const bool avoidable =
      m.state == BehaviourState::Search || m.state == BehaviourState::Return ||
      m.state == BehaviourState::Resume || (m.state == BehaviourState::Approach && !m.creeping) ||
      (m.state == BehaviourState::Dropoff && m.dropoffPhase == DropoffPhase::Spiral);
  if (avoidable && m.obstacleAhead(sonar, ignoreNearCentre)) {
    m.startAvoid(sonar, io);
  } else if (m.state != BehaviourState::Avoid && m.zoneBlocks()) {
    m.startZoneAvoid();
  }

  VelocityCommand cmd;
  switch (m.state) {
    case BehaviourState::Calibrate:  // left above
      break;
    case BehaviourState::Search:
      cmd = m.search();
      break;
    case BehaviourState::Approach:
      cmd = m.approach(odometry, io);
      break;
    case BehaviourState::Pickup:
      cmd = m.pickup(gripper, io);
      break;
    case BehaviourState::Return:
      cmd = m.goHome(gripper, io);
      break;
    case BehaviourState::Dropoff:
      cmd = m.dropoff(gripper, io);
      break;
    case BehaviourState::Resume:
      cmd = m.resume();
      break;
    case BehaviourState::Avoid:
      cmd = m.avoid(sonar, ignoreNearCentre, io);
      break;
  }
  cmd.linear = std::clamp(cmd.linear, -m.params.drive.maxSpeed, m.params.drive.maxSpeed);
  cmd.angular = std::clamp(cmd.angular, -m.params.drive.maxTurnRate, m.params.drive.maxTurnRate);
  io.drive(cmd);
  m.announce(io);
}

std::string_view BehaviourController::stateName() const {
  return toString(impl_->state);
}
BehaviourState BehaviourController::state() const {
  return impl_->state;
}
const FrameCalibrator& BehaviourController::calibration() const {
  return impl_->calibrator;
}
Pose2 BehaviourController::poseEstimate() const {
  return impl_->pose.pose();
}
Vec2 BehaviourController::homeEstimate() const {
  return impl_->home.estimate();
}
const SearchStrategy& BehaviourController::strategy() const {
  return *impl_->strategy;
}
int BehaviourController::pathPlans() const {
  return impl_->navigator.plansMade();
}
long BehaviourController::pathWork() const {
  return impl_->navigator.workSpent();
}

const BehaviourEnvironment& BehaviourController::environment() const {
  return impl_->environment;
}

}  // namespace swarmplan
