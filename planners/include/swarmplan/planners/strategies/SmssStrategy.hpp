#pragma once
// SmssStrategy ("smss"): switching mode stochastic search (seed §III-D). The distance r of the
// rover's estimated position from the home estimate picks a zone: zone 1 (r < innerRadius),
// zone 2 (innerRadius <= r <= outerRadius), zone 3 (r > outerRadius). Zone 1 sets the outward
// mode, zone 3 the inward mode, zone 2 keeps the mode the rover had (hysteresis; a rover that
// starts in zone 2 starts outward). Each waypoint lies in a uniformly random direction in the
// half-plane facing away from home (outward) or towards it (inward), at a distance U(0, maxStep)
// from the current position. Waypoints stay `wallMargin` inside the known field: a draw that
// does not is redrawn up to kMaxRedraws times, then the rover steps towards home instead.
// Site fidelity: after a drop-off, resumeTarget() is the last pickup site and the search goes
// on with the mode the rover had there (set by that site's zone, held if the site is in zone 2).
//
// Default radii, chosen for the 15 m square arena (walls at 7.5 m from the centre; the seed
// gives no values): innerRadius 2 m puts the switch to outward well clear of the 1 m collection
// zone (corners at 0.71 m) and the rovers crowding it; outerRadius 6 m makes the last outward
// step (up to 1.5 m) reach 7.5 m, i.e. the walls' margin line on the axes, so the search
// reaches the walls instead of a disc far inside them. The zone-2 band (4 m) is wider than
// maxStep, so a single step never crosses it and the mode cannot chatter. Nothing is scaled
// with the field: other arenas need other radii, set through the parameters.
//
// Units: m, field frame. Not thread-safe (one instance per rover, owns its random stream).

#include <optional>

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/SearchStrategy.hpp"

namespace swarmplan {

struct SmssParams {
  double innerRadius = 2.0;  ///< m, zone 1 is r < innerRadius
  double outerRadius = 6.0;  ///< m, zone 3 is r > outerRadius
  double maxStep = 1.5;      ///< m, waypoint distance ~ U(0, maxStep)
  double wallMargin = 0.5;   ///< m, waypoints are kept this far inside the walls and rocks
  bool siteFidelity = true;  ///< after a drop-off, return to the last pickup site

  void describe(ParameterTable& table, const std::string& prefix);
};

class SmssStrategy final : public SearchStrategy {
 public:
  enum class Mode { Outward, Inward };
  /// Redraws of an invalid waypoint before stepping towards home.
  static constexpr int kMaxRedraws = 32;

  /// Throws InputError unless 0 <= innerRadius < outerRadius and maxStep > 0.
  SmssStrategy(const StrategySetup& setup, const SmssParams& params);
  [[nodiscard]] std::string_view name() const override { return "smss"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override;
  void onPickup(const SearchContext& ctx, const Vec2& where) override;
  std::optional<Vec2> resumeTarget(const SearchContext& ctx) override;

  /// The mode held now; the next nextWaypoint() call first updates it from the rover's zone.
  [[nodiscard]] Mode mode() const { return mode_; }

 private:
  /// The mode at distance r from home when the previous mode was `held`.
  [[nodiscard]] Mode modeAt(double r, Mode held) const;
  [[nodiscard]] bool valid(const Vec2& p) const;

  SmssParams params_;
  const Field* field_;
  Rng rng_;
  Mode mode_ = Mode::Outward;
  std::optional<Vec2> lastPickup_;
  Mode pickupMode_ = Mode::Outward;
};

}  // namespace swarmplan
