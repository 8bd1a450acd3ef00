#pragma once
// RoverIO: everything a controller may know and do. Implemented by the simulator (SimRoverIO)
// and by the rover driver; a controller never sees ground truth. Readings carry the time they
// were taken; a reading that has not changed since the last tick keeps its stamp. Frames:
// odometry and GPS in the field frame (ENU m); rover frame for sonar and camera: x forward,
// y left. Not thread-safe: one controller drives one RoverIO from one thread.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/RoverId.hpp"
#include "swarmplan/maps/SimTime.hpp"
#include "swarmplan/swarm/Inbox.hpp"
#include "swarmplan/swarm/Messages.hpp"

namespace swarmplan {

/// Dead-reckoned pose from the wheel encoders (and IMU): smooth, drifts without bound.
struct OdometryReading {
  Pose2 pose;
  double linearVelocity = 0.0;   ///< m/s
  double angularVelocity = 0.0;  ///< rad/s
  SimTime stamp;
};

/// A GPS fix: absolute but noisy (sigma ~ 0.45 m in the swarmathon profile).
struct GpsFix {
  Vec2 position{0.0, 0.0};
  SimTime stamp;
};

/// IMU heading (absolute, noisy, slowly drifting) and yaw rate.
struct ImuReading {
  double yaw = 0.0;      ///< rad
  double yawRate = 0.0;  ///< rad/s
  SimTime stamp;
};

/// The three front sonars, in order left (+25 deg), centre, right (-25 deg). Metres; a cone that
/// sees nothing reads its maximum range.
struct SonarReadings {
  std::array<double, 3> range{3.0, 3.0, 3.0};
  SimTime stamp;
};

/// AprilTag ids as in the competition: 0 a cube, 256 the collection zone, 1 a boundary.
enum class TagKind : int { Cube = 0, Boundary = 1, Zone = 256 };

struct TagDetection {
  TagKind kind = TagKind::Cube;
  Vec2 relative{0.0, 0.0};  ///< position in the rover frame when captured (m)
};

/// One camera frame. It arrives `latency` after capture; `captured` says when it was taken.
struct CameraFrame {
  SimTime captured{-1.0};
  std::vector<TagDetection> tags;
};

enum class GripperState {
  Open,     ///< fingers open, nothing held
  Closing,  ///< fingers closing (takes the gripper's close time)
  Holding,  ///< closed on a cube, wrist up: the rover carries it
  Empty,    ///< closed on nothing (a failed grab)
  Opening,  ///< releasing
};

enum class GripperCommand { Open, Close };

/// Body velocity command; the rover clamps it to its speed and turn-rate limits.
struct VelocityCommand {
  double linear = 0.0;   ///< m/s, + forward
  double angular = 0.0;  ///< rad/s, + counter-clockwise
};

class RoverIO {
 public:
  virtual ~RoverIO() = default;

  [[nodiscard]] virtual RoverId id() const = 0;
  /// The number of rovers in the swarm (known to every rover at start).
  [[nodiscard]] virtual int swarmSize() const = 0;

  [[nodiscard]] virtual const OdometryReading& odometry() const = 0;
  /// The latest GPS fix, if the rover has had one.
  [[nodiscard]] virtual std::optional<GpsFix> gps() const = 0;
  [[nodiscard]] virtual const ImuReading& imu() const = 0;
  [[nodiscard]] virtual const SonarReadings& sonar() const = 0;
  /// The latest camera frame that has arrived.
  [[nodiscard]] virtual const CameraFrame& camera() const = 0;
  [[nodiscard]] virtual GripperState gripper() const = 0;
  /// Messages from other rovers delivered since the last tick, in delivery order. Valid until
  /// the end of this control step, not beyond: an implementation may view storage it shares
  /// with other rovers (the simulator's bus).
  [[nodiscard]] virtual Inbox inbox() const = 0;

  virtual void drive(const VelocityCommand& command) = 0;
  virtual void grip(GripperCommand command) = 0;
  virtual void broadcast(const Message& message) = 0;
};

}  // namespace swarmplan
