#pragma once
// SearchStrategy: the part of a rover's brain that only proposes where to search next. The
// behaviour state machine (swarm/BehaviourController) does everything else: driving, avoiding,
// picking up, returning home, dropping off. Strategies see estimates only (pose, home), never
// ground truth. One instance per rover; each owns its random stream. Not thread-safe.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/maps/RoverId.hpp"
#include "swarmplan/maps/SharedMapView.hpp"
#include "swarmplan/maps/SimTime.hpp"

namespace swarmplan {

class PartitionMemo;

/// What the rover knows when it asks for a waypoint (field frame, metres).
struct SearchContext {
  RoverId id;
  int swarmSize = 1;
  SimTime now;
  Pose2 pose;           ///< estimated pose
  Vec2 home{0.0, 0.0};  ///< estimated centre of the collection zone
  /// The swarm's shared visited/obstacle map, when the run has one (else nullptr).
  const SharedMapView* map = nullptr;
};

/// What a strategy hears from, or tells, the rest of the swarm. The behaviour state machine
/// translates these to and from Bus messages (swarm/Messages.hpp), so strategies stay free of
/// the Bus. Positions are the sender's estimates (field frame).
struct TeamEvent {
  enum class Kind {
    PeerPose,      ///< a rover's periodic pose (point, yaw)
    Visited,       ///< a point searched (goes into the shared map's visited layer)
    CubeSighting,  ///< `value` cubes seen around `point` (recruitment, pheromones)
    Pickup,        ///< a cube was picked up at `point`
    CubeLeft,      ///< a cube was left at `point` for another rover to carry on (relay)
    Claim,         ///< task `value` (a cube, a part) is taken, at `point`
    RoleChange,    ///< the sender now has role `value`
    PartDone,      ///< the sender finished (or gave up) part `value`
  };
  Kind kind = Kind::PeerPose;
  RoverId from;  ///< the sender (ignored in announcements: it is the rover itself)
  SimTime sent;  ///< when it was sent (ignored in announcements)
  Vec2 point{0.0, 0.0};
  double yaw = 0.0;
  int value = 0;
};

/// Ground truth for the `oracle` upper bound only: where the cubes not yet collected lie. The
/// simulator provides it; no other strategy may read it.
class CubeOracle {
 public:
  virtual ~CubeOracle() = default;
  /// Appends the true positions of the cubes that lie outside the collection zone and are not
  /// held by a rover.
  virtual void cubesOutsideZone(std::vector<Vec2>& out) const = 0;
};

/// The strategy's answer: the next search waypoint, or that it has nothing left to search.
struct SearchProposal {
  Vec2 waypoint{0.0, 0.0};
  bool finished = false;
};

// A strategy plays four roles, each a small interface with defaults, so that a controller
// depends only on the roles it uses: the competition's base code (swarm/BaseCodeController)
// uses the first two; the behaviour state machine (swarm/BehaviourController) all four.
//   SearchPlanner    where to search next, and where to resume after a drop-off
//   RoverEventSink   what happened to the rover (cube seen, pickup, drop-off, obstacle)
//   CubeRouting      which cubes to take, and where to take them (relay)
//   TeamMember       what it hears from the swarm and what it announces

/// Where to search next.
class SearchPlanner {
 public:
  virtual ~SearchPlanner() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;

  /// Called when the rover reached (or gave up on) its previous search waypoint.
  virtual SearchProposal nextWaypoint(const SearchContext& ctx) = 0;

  /// After a drop-off: where to go before searching again (site fidelity, the point where the
  /// rover left its sweep); nullopt to ask nextWaypoint straight away.
  virtual std::optional<Vec2> resumeTarget(const SearchContext& /*ctx*/) { return std::nullopt; }
};

/// What happened to the rover; positions are estimates in the field frame. Default: ignored.
class RoverEventSink {
 public:
  virtual ~RoverEventSink() = default;
  virtual void onCubeSeen(const SearchContext& /*ctx*/, const Vec2& /*where*/) {}
  virtual void onPickup(const SearchContext& /*ctx*/, const Vec2& /*where*/) {}
  virtual void onDropoff(const SearchContext& /*ctx*/) {}
  virtual void onObstacle(const SearchContext& /*ctx*/, const Vec2& /*where*/) {}
  /// Called after a cube was put down at a CubeRouting::deliveryPoint (not in the zone).
  virtual void onCubeLeft(const SearchContext& /*ctx*/, const Vec2& /*where*/) {}
};

/// Which cubes to take and where to take them. Default: every cube, to the collection zone.
class CubeRouting {
 public:
  virtual ~CubeRouting() = default;
  /// Whether to go for a cube seen at `where` (a relay search rover leaves the cubes at the
  /// band to the drop-off rovers). Default: every cube outside the zone.
  [[nodiscard]] virtual bool wantsCube(const SearchContext& /*ctx*/, const Vec2& /*where*/) {
    return true;
  }
  /// Where to take a cube just picked up: nullopt for the collection zone (default), or a point
  /// where the rover puts it down and resumes (relay). Asked once per pickup.
  [[nodiscard]] virtual std::optional<Vec2> deliveryPoint(const SearchContext& /*ctx*/) {
    return std::nullopt;
  }
};

/// What the strategy hears from the swarm and announces to it. Default: deaf and silent.
class TeamMember {
 public:
  virtual ~TeamMember() = default;
  /// Whether this strategy listens to the swarm. Only then does the behaviour read the inbox
  /// (reading it costs the simulator a copy of every broadcast) and call onTeamEvent.
  [[nodiscard]] virtual bool hearsTeam() const { return false; }
  /// What another rover said; called, when hearsTeam(), for every event in the rover's inbox
  /// before the state machine steps.
  virtual void onTeamEvent(const SearchContext& /*ctx*/, const TeamEvent& /*event*/) {}
  /// Moves into `out` what this strategy wants broadcast; drained once per tick.
  virtual void takeAnnouncements(std::vector<TeamEvent>& /*out*/) {}
};

/// One rover's strategy: all four roles. Controllers take it whole (it is what the registry's
/// factories build) and use it through the roles they need.
class SearchStrategy : public SearchPlanner,
                       public RoverEventSink,
                       public CubeRouting,
                       public TeamMember {
 public:
  [[nodiscard]] SearchPlanner& planner() { return *this; }
  [[nodiscard]] RoverEventSink& events() { return *this; }
  [[nodiscard]] CubeRouting& routing() { return *this; }
  [[nodiscard]] TeamMember& team() { return *this; }
};

/// What a strategy factory gets to build one rover's strategy.
struct StrategySetup {
  RoverId id;
  int swarmSize = 1;
  std::uint64_t seed = 0;        ///< run seed; strategies derive their own per-rover stream from it
  const Field* field = nullptr;  ///< what the rovers know of the field (see docs/ARCHITECTURE.md)
  Pose2 start;
  const SharedMapView* map = nullptr;  ///< the swarm's shared map, when the run has one
  /// Shared by the strategies of one run's rovers (null: each computes alone): the
  /// partitions they would all compute alike, computed once (PartitionMemo.hpp).
  std::shared_ptr<PartitionMemo> partitionMemo;
};

}  // namespace swarmplan
