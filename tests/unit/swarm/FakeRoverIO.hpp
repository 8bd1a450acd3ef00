#pragma once
// FakeRoverIO: a tiny stand-in world for testing the behaviour state machine without sim/.
// One rover with unicycle kinematics integrated at `dt`, odometry with an optional drift, an
// exact IMU, GPS with an optional offset and seeded noise, sonars from disc obstacles, a camera
// with a view trapezoid and latency, zone edge tags, and a gripper with scripted grab outcomes.

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/SearchStrategy.hpp"
#include "swarmplan/swarm/Controller.hpp"
#include "swarmplan/swarm/RoverIO.hpp"

namespace swarmplan::test {

struct FakeWorldOptions {
  double dt = 0.1;
  double latency = 0.6;
  double cameraNear = 0.11, cameraFar = 0.74, cameraHalfFov = 29.0 * kPi / 180.0;
  double gripperReach = 0.2, graspRadius = 0.08;
  double closeTime = 1.5, liftTime = 0.5, openTime = 0.3;
  Vec2 zoneCentre{0.0, 0.0};
  double zoneSide = 1.0, zoneTagSpacing = 0.25;
  double gpsPeriod = 0.2, gpsSigma = 0.0;
  Vec2 gpsOffset{0.0, 0.0};
  bool gpsEnabled = true;
  Vec2 odometryDriftVelocity{0.0, 0.0};  ///< m/s added to the odometry position
  double sonarAim = 25.0 * kPi / 180.0, sonarHalfCone = 27.0 * kPi / 180.0;
  double maxSpeed = 0.46, maxTurnRate = 3.3;
};

struct Disc {
  Vec2 centre;
  double radius;
};

class FakeRoverIO final : public RoverIO {
 public:
  FakeRoverIO(const FakeWorldOptions& o, const Pose2& start, std::uint64_t seed = 1)
      : opt(o), truth(start), rng_(seed, RngCategory::Sensors, 0) {
    odometry_.pose = start;
    imu_.yaw = start.yaw;
  }

  // ---- RoverIO
  RoverId id() const override { return RoverId{0}; }
  int swarmSize() const override { return 1; }
  const OdometryReading& odometry() const override { return odometry_; }
  std::optional<GpsFix> gps() const override { return gps_; }
  const ImuReading& imu() const override { return imu_; }
  const SonarReadings& sonar() const override { return sonar_; }
  const CameraFrame& camera() const override { return camera_; }
  GripperState gripper() const override { return gripper_; }
  Inbox inbox() const override {
    ++inboxReads;
    return Inbox::Run(inboxMessages);
  }
  void drive(const VelocityCommand& c) override {
    command = c;
    commands.push_back(c);
  }
  void grip(GripperCommand c) override {
    grips.push_back(c);
    if (c == GripperCommand::Close &&
        (gripper_ == GripperState::Open || gripper_ == GripperState::Empty)) {
      gripper_ = GripperState::Closing;
      gripperSince_ = now_;
    } else if (c == GripperCommand::Open && gripper_ != GripperState::Open) {
      gripper_ = GripperState::Opening;
      gripperSince_ = now_;
    }
  }
  void broadcast(const Message& m) override { sent.push_back(m); }

  // ---- the world
  /// Refreshes every reading from the truth at `now` (call before the controller's step).
  void sense(SimTime now) {
    now_ = now.seconds;
    odometry_.stamp = now;
    imu_.yaw = truth.yaw;
    imu_.stamp = now;
    if (opt.gpsEnabled && now_ + 1e-9 >= nextGps_) {
      nextGps_ = now_ + opt.gpsPeriod;
      gps_ = GpsFix{truth.position + opt.gpsOffset +
                        Vec2(rng_.normal(0.0, opt.gpsSigma), rng_.normal(0.0, opt.gpsSigma)),
                    now};
    }
    sonar_.stamp = now;
    for (int i = 0; i < 3; ++i) sonar_.range[static_cast<std::size_t>(i)] = sonarRange(i);
    // Camera: capture now, deliver after the latency.
    CameraFrame f;
    f.captured = now;
    const double c = std::cos(truth.yaw), s = std::sin(truth.yaw);
    auto see = [&](TagKind kind, const Vec2& p) {
      const Vec2 d = p - truth.position;
      const Vec2 rel(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      if (rel.x() < opt.cameraNear || rel.x() > opt.cameraFar) return;
      if (std::abs(std::atan2(rel.y(), rel.x())) > opt.cameraHalfFov) return;
      f.tags.push_back({kind, rel});
    };
    for (std::size_t i = 0; i < cubes.size(); ++i)
      if (static_cast<int>(i) != carried) see(TagKind::Cube, cubes[i]);
    for (const Vec2& t : zoneTags()) see(TagKind::Zone, t);
    pending_.push_back(std::move(f));
    while (!pending_.empty() && pending_.front().captured.seconds + opt.latency <= now_ + 1e-9) {
      camera_ = std::move(pending_.front());
      pending_.pop_front();
    }
  }

  /// Applies the last command for one tick and advances the gripper.
  void act() {
    const double v = std::clamp(command.linear, -opt.maxSpeed, opt.maxSpeed);
    const double w = std::clamp(command.angular, -opt.maxTurnRate, opt.maxTurnRate);
    const double mid = truth.yaw + 0.5 * w * opt.dt;
    const Vec2 step = v * opt.dt * Vec2(std::cos(mid), std::sin(mid));
    truth.position += step;
    truth.yaw = wrapAngle(truth.yaw + w * opt.dt);
    for (const Disc& d : obstacles) {  // contacts: push the rover out of a rock
      const Vec2 r = truth.position - d.centre;
      if (r.norm() < d.radius) truth.position = d.centre + d.radius * r.normalized();
    }
    odometry_.pose.position += step + opt.odometryDriftVelocity * opt.dt;
    odometry_.pose.yaw = truth.yaw;
    odometry_.linearVelocity = v;
    odometry_.angularVelocity = w;
    const double t = now_ + opt.dt;
    if (gripper_ == GripperState::Closing && t - gripperSince_ >= opt.closeTime + opt.liftTime) {
      const int cube = cubeAtGripper();
      bool ok = cube >= 0;
      if (ok && !grabOutcomes.empty()) {
        ok = grabOutcomes.front();
        grabOutcomes.pop_front();
      }
      gripper_ = ok ? GripperState::Holding : GripperState::Empty;
      carried = ok ? cube : -1;
    } else if (gripper_ == GripperState::Opening && t - gripperSince_ >= opt.openTime) {
      gripper_ = GripperState::Open;
      carried = -1;
    }
    if (carried >= 0) cubes[static_cast<std::size_t>(carried)] = gripperPoint();
  }

  [[nodiscard]] Vec2 gripperPoint() const {
    return truth.position + opt.gripperReach * Vec2(std::cos(truth.yaw), std::sin(truth.yaw));
  }
  [[nodiscard]] bool inZone(const Vec2& p) const {
    return std::abs(p.x() - opt.zoneCentre.x()) <= 0.5 * opt.zoneSide &&
           std::abs(p.y() - opt.zoneCentre.y()) <= 0.5 * opt.zoneSide;
  }
  [[nodiscard]] std::vector<Vec2> zoneTags() const {
    std::vector<Vec2> out;
    const double h = 0.5 * opt.zoneSide;
    const int n = static_cast<int>(std::round(opt.zoneSide / opt.zoneTagSpacing));
    for (int k = 0; k < n; ++k) {
      const double a = -h + k * opt.zoneSide / n;
      out.push_back(opt.zoneCentre + Vec2(a, -h));
      out.push_back(opt.zoneCentre + Vec2(h, a));
      out.push_back(opt.zoneCentre + Vec2(-a, h));
      out.push_back(opt.zoneCentre + Vec2(-h, -a));
    }
    return out;
  }

  FakeWorldOptions opt;
  Pose2 truth;
  VelocityCommand command;
  std::vector<Vec2> cubes;
  int carried = -1;
  std::vector<Disc> obstacles;
  std::deque<bool> grabOutcomes;  ///< scripted results of grabs on a cube (empty: succeed)
  std::vector<VelocityCommand> commands;
  std::vector<GripperCommand> grips;
  std::vector<Message> sent;
  std::vector<Envelope> inboxMessages;  ///< what inbox() returns (the test sets it)
  mutable int inboxReads = 0;

 private:
  double sonarRange(int i) const {
    const double aim = truth.yaw + (1 - i) * opt.sonarAim;
    double best = 3.0;
    for (const Disc& d : obstacles) {
      const Vec2 r = d.centre - truth.position;
      const double bearing = wrapAngle(std::atan2(r.y(), r.x()) - aim);
      const double dist = r.norm() - d.radius;
      // The cone sees the disc when its nearest part is within the cone's half-angle.
      const double angularSize = std::asin(std::min(1.0, d.radius / std::max(r.norm(), 1e-9)));
      if (std::abs(bearing) <= opt.sonarHalfCone + angularSize) best = std::min(best, dist);
    }
    return std::max(best, 0.01);
  }
  int cubeAtGripper() const {
    const Vec2 g = gripperPoint();
    for (std::size_t i = 0; i < cubes.size(); ++i)
      if ((cubes[i] - g).norm() <= opt.graspRadius) return static_cast<int>(i);
    return -1;
  }

  double now_ = 0.0;
  double nextGps_ = 0.0;
  double gripperSince_ = 0.0;
  OdometryReading odometry_;
  std::optional<GpsFix> gps_;
  ImuReading imu_;
  SonarReadings sonar_;
  CameraFrame camera_;
  std::deque<CameraFrame> pending_;
  GripperState gripper_ = GripperState::Open;
  Rng rng_;
};

/// A strategy that hands out a fixed list of waypoints (then repeats the last) and records
/// every event it is told about.
class ScriptedStrategy final : public SearchStrategy {
 public:
  explicit ScriptedStrategy(std::vector<Vec2> waypoints) : waypoints_(std::move(waypoints)) {}
  std::string_view name() const override { return "scripted"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override {
    asked.push_back(ctx.pose);
    if (waypoints_.empty()) return {ctx.pose.position, true};
    const Vec2 w = waypoints_[std::min(next_, waypoints_.size() - 1)];
    ++next_;
    return {w, false};
  }
  void onCubeSeen(const SearchContext&, const Vec2& where) override { cubesSeen.push_back(where); }
  void onPickup(const SearchContext&, const Vec2& where) override { pickups.push_back(where); }
  void onDropoff(const SearchContext&) override { ++dropoffs; }
  void onObstacle(const SearchContext&, const Vec2& where) override { obstacles.push_back(where); }
  std::optional<Vec2> resumeTarget(const SearchContext&) override {
    ++resumeAsked;
    return resume;
  }
  bool wantsCube(const SearchContext& ctx, const Vec2& where) override {
    return !wants || wants(ctx, where);
  }
  std::optional<Vec2> deliveryPoint(const SearchContext&) override { return delivery; }
  void onCubeLeft(const SearchContext&, const Vec2& where) override { cubesLeft.push_back(where); }
  bool hearsTeam() const override { return listens; }
  void onTeamEvent(const SearchContext&, const TeamEvent& e) override { heard.push_back(e); }
  void takeAnnouncements(std::vector<TeamEvent>& out) override {
    out.insert(out.end(), announce.begin(), announce.end());
    announce.clear();
  }

  std::vector<Pose2> asked;
  std::vector<Vec2> cubesSeen, pickups, obstacles, cubesLeft;
  int dropoffs = 0;
  int resumeAsked = 0;
  std::optional<Vec2> resume;
  std::optional<Vec2> delivery;
  std::function<bool(const SearchContext&, const Vec2&)> wants;
  bool listens = false;
  std::vector<TeamEvent> heard;
  std::vector<TeamEvent> announce;  ///< broadcast at the end of the next step

 private:
  std::vector<Vec2> waypoints_;
  std::size_t next_ = 0;
};

/// Runs `controller` against `io` for `seconds`; `onTick` sees every tick after the step.
inline void run(Controller& controller, FakeRoverIO& io, double seconds,
                const std::function<bool(double)>& onTick = {}) {
  const int ticks = static_cast<int>(std::lround(seconds / io.opt.dt));
  for (int k = 0; k < ticks; ++k) {
    const SimTime now{k * io.opt.dt};
    io.sense(now);
    controller.step(now, io);
    if (onTick && !onTick(now.seconds)) return;
    io.act();
  }
}

}  // namespace swarmplan::test
