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
#include "swarmplan/maps/SimTime.hpp"

namespace swarmplan {

/// What the rover knows when it asks for a waypoint (field frame, metres).
struct SearchContext {
  RoverId id;
  int swarmSize = 1;
  SimTime now;
  Pose2 pose;               ///< estimated pose
  Vec2 home{0.0, 0.0};      ///< estimated centre of the collection zone
};

/// The strategy's answer: the next search waypoint, or that it has nothing left to search.
struct SearchProposal {
  Vec2 waypoint{0.0, 0.0};
  bool finished = false;
};

class SearchStrategy {
 public:
  virtual ~SearchStrategy() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;

  /// Called when the rover reached (or gave up on) its previous search waypoint.
  virtual SearchProposal nextWaypoint(const SearchContext& ctx) = 0;

  /// Events from the behaviour state machine; positions are estimates in the field frame.
  virtual void onCubeSeen(const SearchContext& /*ctx*/, const Vec2& /*where*/) {}
  virtual void onPickup(const SearchContext& /*ctx*/, const Vec2& /*where*/) {}
  virtual void onDropoff(const SearchContext& /*ctx*/) {}
  virtual void onObstacle(const SearchContext& /*ctx*/, const Vec2& /*where*/) {}

  /// After a drop-off: where to go before searching again (site fidelity, the point where the
  /// rover left its sweep); nullopt to ask nextWaypoint straight away.
  virtual std::optional<Vec2> resumeTarget(const SearchContext& /*ctx*/) { return std::nullopt; }
};

/// What a strategy factory gets to build one rover's strategy.
struct StrategySetup {
  RoverId id;
  int swarmSize = 1;
  std::uint64_t seed = 0;  ///< run seed; strategies derive their own per-rover stream from it
  const Field* field = nullptr;
  Pose2 start;
};

}  // namespace swarmplan
