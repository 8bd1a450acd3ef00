#pragma once
// RelayStrategy ("relay"): the relay team hybrid search (seed §III-B) for any N.
//
// Layout: relayLayout() of the known field (a central drop-off band `band_fraction` of the
// field's width, search parts west and east of it; drop-off rovers = `dropoff_rovers`, or
// N/3 rounded, at least 1), assigned by least travel from the rules' start poses
// (swarmathonStartPoses(N), which every rover knows). 3 rovers: one search rover on each
// side and one drop-off rover (the seed's Fig. 2); 6 rovers: two search strips on each side
// and two drop-off rovers (Fig. 3). 1 rover: it searches the whole field and carries its own
// cubes home.
//
// Search rovers sweep their part (the part minus a band `inset` along the walls, sweep::
// keepOut) along a lawnmower path and ignore cubes inside the band (wantsCube). A cube they
// pick up is carried to the band's edge on their side, `edge_offset` inside it, level with
// the rover (deliveryPoint), put down and announced (CubeLeft); then they resume the sweep
// where they left it. A search rover that finishes its path becomes a drop-off rover
// (RoleChange, value 1).
//
// Drop-off rovers keep the pickup queue (every CubeLeft heard). Each takes the nearest
// entry nobody holds, claims it (Claim, value 1, point = the entry: a lower rover id wins a
// tie, a claim lapses after `claim_timeout`), drives there and picks the cube up (its Pickup
// takes the nearest entry within `pickup_radius` off every rover's queue). Arriving to find
// nothing, it drops the entry (Claim, value 2). With nothing queued it searches its share of
// the band at random (uniform points of its part, `inset` from walls, clear of the zone).
// The band is split among the drop-off rovers, in id order, by splitBand(), again whenever
// one joins. Drop-off rovers go for cubes in the band only and carry them home.
//
// Units: m, s. Not thread-safe (one instance per rover, owns its random stream).

#include <memory>
#include <optional>
#include <vector>

#include "swarmplan/planners/strategies/SearchStrategy.hpp"
#include "swarmplan/planners/strategies/SweepLegParams.hpp"

namespace swarmplan {

struct RelayParams {
  double bandFraction = 1.0 / 3.0;  ///< share of the field's width taken by the band
  int dropoffRovers = 0;            ///< 0: N/3 rounded, at least 1
  SweepLegParams legs;              ///< swath, inset, max_leg, reach_tolerance, max_retries
  double zoneClearance = 0.5;       ///< m, random band waypoints stay this clear of the zone
  double edgeOffset = 0.3;          ///< m, cubes are left this far inside the band's edge
  double pickupRadius = 0.5;        ///< m, a drop-off pickup this close takes an entry off
  double claimTimeout = 90.0;       ///< s, a claim not followed by a pickup lapses

  void describe(ParameterTable& table, const std::string& prefix);
};

class RelayStrategy final : public SearchStrategy {
 public:
  enum class Role { Search, Dropoff };

  /// Throws InputError for a missing field or a layout the field does not allow.
  RelayStrategy(const StrategySetup& setup, const RelayParams& params);
  ~RelayStrategy() override;
  RelayStrategy(RelayStrategy&&) noexcept;
  RelayStrategy& operator=(RelayStrategy&&) noexcept;

  [[nodiscard]] std::string_view name() const override { return "relay"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override;
  void onPickup(const SearchContext& ctx, const Vec2& where) override;
  std::optional<Vec2> resumeTarget(const SearchContext& ctx) override;
  [[nodiscard]] bool wantsCube(const SearchContext& ctx, const Vec2& where) override;
  [[nodiscard]] std::optional<Vec2> deliveryPoint(const SearchContext& ctx) override;
  void onCubeLeft(const SearchContext& ctx, const Vec2& where) override;
  [[nodiscard]] bool hearsTeam() const override { return true; }
  void onTeamEvent(const SearchContext& ctx, const TeamEvent& event) override;
  void takeAnnouncements(std::vector<TeamEvent>& out) override;

  // What this rover knows (for tests and pictures).
  [[nodiscard]] Role role() const;
  /// The search part (Search) or the share of the band (Dropoff) this rover works.
  [[nodiscard]] const std::vector<PolygonWithHoles>& part() const;
  [[nodiscard]] const PolygonWithHoles& band() const;
  [[nodiscard]] int searchRovers() const;   ///< in the initial layout
  [[nodiscard]] int dropoffRovers() const;  ///< now (the initial ones and those that joined)
  /// Points where this rover left cubes at the band.
  [[nodiscard]] const std::vector<Vec2>& cubesLeft() const;
  /// The pickup queue: every left cube not yet taken off.
  [[nodiscard]] std::vector<Vec2> queue() const;
  /// Entries taken off by a drop-off rover's pickup, and dropped as not found.
  [[nodiscard]] const std::vector<Vec2>& picked() const;
  [[nodiscard]] const std::vector<Vec2>& notFound() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan
