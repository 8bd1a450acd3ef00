#include "RosRoverIO.hpp"

#include "CommandGuard.hpp"
#include "RosNode.hpp"
#include "RoverLink.hpp"
#include "SkidMapping.hpp"

namespace swarmplan::ros1 {

namespace {

constexpr double kNever = -1e300;

std::optional<GripperState> gripperState(std::uint8_t s) {
  switch (s) {
    case WireGripper::Open:
      return GripperState::Open;
    case WireGripper::Closing:
      return GripperState::Closing;
    case WireGripper::Holding:
      return GripperState::Holding;
    case WireGripper::Empty:
      return GripperState::Empty;
    case WireGripper::Opening:
      return GripperState::Opening;
    default:
      return std::nullopt;
  }
}

// Tag ids swarmplan knows; others (a newer detector's) are dropped.
std::optional<TagKind> tagKind(std::int32_t id) {
  if (id == static_cast<int>(TagKind::Cube)) return TagKind::Cube;
  if (id == static_cast<int>(TagKind::Boundary)) return TagKind::Boundary;
  if (id == static_cast<int>(TagKind::Zone)) return TagKind::Zone;
  return std::nullopt;
}

}  // namespace

struct RosRoverIO::Impl {
  RosRoverConfig config;
  Bus* bus = nullptr;
  RosNode* clock = nullptr;
  CommandGuard guard;
  OdometryReading odometry;
  std::optional<GpsFix> gps;
  ImuReading imu;
  SonarReadings sonar;
  CameraFrame camera;
  GripperState gripper = GripperState::Open;
  std::vector<Envelope> inbox;
  std::vector<WaypointCommand> waypointCommands;
  VelocityCommand lastCommand;
  double now = 0.0;
  std::optional<double> liftAt;  ///< swarmie: when to lift the wrist after closing
  std::unique_ptr<RoverLink> link;

  Impl(const RosRoverConfig& c, Bus* b) : config(c), bus(b), guard(c.driver) {
    odometry.stamp = SimTime{kNever};
    imu.stamp = SimTime{kNever};
    sonar.stamp = SimTime{kNever};
    RoverLinkHandlers h;
    h.odometry = [this](const WireOdometry& w) {
      odometry.pose = Pose2{Vec2(w.x, w.y), w.yaw};
      odometry.linearVelocity = w.linear;
      odometry.angularVelocity = w.angular;
      odometry.stamp = SimTime{w.stamp};
      // The watchdog counts from arrival on the driver's clock, not from the rover's stamp, so
      // that a rover whose clock is off is not taken for stale (or fresh).
      guard.odometryArrived(RosNode::rosNow());
    };
    h.gps = [this](const WirePosition& w) { gps = GpsFix{Vec2(w.x, w.y), SimTime{w.stamp}}; };
    h.imu = [this](const WireImu& w) { imu = ImuReading{w.yaw, w.yawRate, SimTime{w.stamp}}; };
    h.sonar = [this](int i, const WireRange& w) {
      sonar.range[static_cast<std::size_t>(i)] = w.range;
      sonar.stamp = SimTime{w.stamp};
    };
    h.targets = [this](const WireTags& w) {
      if (w.ids.size() != w.x.size() || w.ids.size() != w.y.size()) return;  // malformed
      CameraFrame f;
      f.captured = SimTime{w.captured};
      for (std::size_t i = 0; i < w.ids.size(); ++i)
        if (const auto kind = tagKind(w.ids[i]))
          f.tags.push_back(TagDetection{*kind, Vec2(w.x[i], w.y[i])});
      camera = std::move(f);
    };
    h.gripper = [this](const WireGripper& w) {
      if (const auto s = gripperState(w.state)) gripper = *s;
    };
    h.waypointCommand = [this](const WireWaypoint& w) {
      if (w.action == WireWaypoint::Add || w.action == WireWaypoint::Remove)
        waypointCommands.push_back(
            WaypointCommand{w.action == WireWaypoint::Add, w.id, Vec2(w.x, w.y)});
    };
    link = std::make_unique<RoverLink>(c.name, c.profile, std::move(h));
  }

  void publish(const VelocityCommand& command) {
    lastCommand = command;
    if (config.profile == TopicProfile::Generic) {
      link->velocity(WireVelocity{command.linear, command.angular});
    } else {
      const SkidCommand s = toSkid(command, config.swarmie);
      link->skid(WireSkid{s.left, s.right});
    }
  }
};

RosRoverIO::RosRoverIO(const RosRoverConfig& config, Bus* bus)
    : impl_(std::make_unique<Impl>(config, bus)) {}
RosRoverIO::~RosRoverIO() = default;

RoverId RosRoverIO::id() const {
  return impl_->config.id;
}
int RosRoverIO::swarmSize() const {
  return impl_->config.swarmSize;
}
const OdometryReading& RosRoverIO::odometry() const {
  return impl_->odometry;
}
std::optional<GpsFix> RosRoverIO::gps() const {
  return impl_->gps;
}
const ImuReading& RosRoverIO::imu() const {
  return impl_->imu;
}
const SonarReadings& RosRoverIO::sonar() const {
  return impl_->sonar;
}
const CameraFrame& RosRoverIO::camera() const {
  return impl_->camera;
}
GripperState RosRoverIO::gripper() const {
  return impl_->gripper;
}
Inbox RosRoverIO::inbox() const {
  return Inbox::Run(impl_->inbox);
}
const std::string& RosRoverIO::name() const {
  return impl_->config.name;
}
const VelocityCommand& RosRoverIO::lastCommand() const {
  return impl_->lastCommand;
}

void RosRoverIO::drive(const VelocityCommand& command) {
  impl_->publish(impl_->guard.clamp(command));
}

void RosRoverIO::grip(GripperCommand command) {
  Impl& s = *impl_;
  if (s.config.profile == TopicProfile::Generic) {
    s.link->grip(command == GripperCommand::Close ? WireGrip::Close : WireGrip::Open);
    return;
  }
  // A Swarmie closes its fingers, then lifts its wrist; opening lowers the wrist again.
  if (command == GripperCommand::Close) {
    s.link->fingerAngle(s.config.swarmie.fingerClosed);
    s.liftAt = s.now + s.config.swarmie.liftDelay;
  } else {
    s.liftAt.reset();
    s.link->fingerAngle(s.config.swarmie.fingerOpen);
    s.link->wristAngle(s.config.swarmie.wristDown);
  }
}

void RosRoverIO::broadcast(const Message& message) {
  if (impl_->bus != nullptr) impl_->bus->publish(impl_->config.id, SimTime{impl_->now}, message);
}

void RosRoverIO::beginTick(double now) {
  Impl& s = *impl_;
  s.now = now;
  s.inbox.clear();
  if (s.bus != nullptr) s.bus->collect(s.config.id, SimTime{now}, s.inbox);
  if (s.liftAt && now >= *s.liftAt) {
    s.link->wristAngle(s.config.swarmie.wristUp);
    s.liftAt.reset();
  }
}

bool RosRoverIO::stale(double now) const {
  return impl_->guard.stale(now);
}

bool RosRoverIO::hasOdometry() const {
  return impl_->guard.heardOdometry();
}

void RosRoverIO::stop() {
  impl_->publish(VelocityCommand{});
}

std::vector<WaypointCommand> RosRoverIO::takeWaypointCommands() {
  std::vector<WaypointCommand> out;
  out.swap(impl_->waypointCommands);
  return out;
}

void RosRoverIO::reportReached(unsigned id, const Vec2& point) {
  Impl& s = *impl_;
  if (s.config.profile != TopicProfile::Swarmie) return;
  s.link->waypointFeedback(WireWaypoint{WireWaypoint::Reached, id, point.x(), point.y()});
}

}  // namespace swarmplan::ros1
