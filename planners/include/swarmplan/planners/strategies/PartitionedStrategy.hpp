#pragma once
// PartitionedStrategy ("partitioned"): the N-partitioned deterministic search (seed §III-A)
// for any N, with the re-partitioning the seed planned but never built.
//
// Region: the known field minus a band `inset` wide along its walls (and known rocks) and
// minus the collection zone grown by `zone_clearance` (sweep::keepOut). Parts: that region
// split among the rovers by the partition planner (repartition(), `method`: sectors by
// default, strips or balanced), assigned by least travel from the rules' start poses
// (swarmathonStartPoses(N): every rover must compute the same plan, and a rover knows only
// its own start). Each rover sweeps its part along a lawnmower path (`swath` apart, legs split
// into `max_leg` steps) and, after each drop-off, resumes at the point of the leg where it
// picked the cube up.
//
// Epochs. Every rover keeps the same record: the plan of each epoch (a part per rover; only
// its own path is planned) and every progress report it heard (Claim, value = epoch * 2^20 +
// index of the waypoint done, point = that waypoint, sent each time a waypoint is completed;
// a rover's reports of an epoch are its path's prefix). A new epoch starts at a trigger time T:
//  - PartDone (value = epoch) sent at T by a rover that finished its path of the epoch in
//    force at T (a report about an older epoch is ignored by everyone);
//  - T = last PeerPose of a rover + `peer_timeout`: that rover has stopped.
// At T the unswept remainder (region minus every reported path prefix, buffered by swath/2,
// reports sent up to T) is re-partitioned among the rovers alive at T (ordered by id, placed
// at their last reported waypoint), at most one part per `min_part_area`. A trigger is
// applied once now >= T + `sync_delay`, so every report sent up to T has arrived and been
// heard (a lossless bus whose latency plus one control tick is less than sync_delay). Then every
// rover computes the same plan: the plan is a pure function of the record. With message loss the
// rovers' plans may differ (parts overlap or leave gaps); nothing breaks. When nothing is left,
// `repeat` starts a fresh sweep of the whole region (the noise of the real rovers leaves gaps),
// else the rovers stop.
//
// Units: m, s, m^2. Not thread-safe (one instance per rover).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarmplan/planners/strategies/SearchStrategy.hpp"
#include "swarmplan/planners/strategies/SweepLegParams.hpp"

namespace swarmplan {

struct PartitionedParams {
  std::string method = "sectors";  ///< partition method: sectors, strips, balanced
  SweepLegParams legs;             ///< swath, inset, max_leg, reach_tolerance, max_retries
  double zoneClearance = 0.5;      ///< m, kept clear round the collection zone
  double peerTimeout = 5.0;        ///< s without a PeerPose: that rover has stopped
  double syncDelay = 1.0;          ///< s, a trigger at T is applied from T + this
  double minPartArea = 2.0;        ///< m^2, a re-partition makes at most remainder / this parts
  bool repeat = true;              ///< sweep again once everything was swept

  void describe(ParameterTable& table, const std::string& prefix);
};

class PartitionedStrategy final : public SearchStrategy {
 public:
  /// Throws InputError for a missing field, an unknown method or impossible parameters.
  PartitionedStrategy(const StrategySetup& setup, const PartitionedParams& params);
  ~PartitionedStrategy() override;
  PartitionedStrategy(PartitionedStrategy&&) noexcept;
  PartitionedStrategy& operator=(PartitionedStrategy&&) noexcept;

  [[nodiscard]] std::string_view name() const override { return "partitioned"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override;
  void onPickup(const SearchContext& ctx, const Vec2& where) override;
  std::optional<Vec2> resumeTarget(const SearchContext& ctx) override;
  [[nodiscard]] bool hearsTeam() const override { return true; }
  void onTeamEvent(const SearchContext& ctx, const TeamEvent& event) override;
  void takeAnnouncements(std::vector<TeamEvent>& out) override;

  /// What the record holds (for tests and pictures).
  struct EpochView {
    double time = 0.0;                                 ///< trigger time (0 for the first plan)
    std::vector<std::vector<PolygonWithHoles>> parts;  ///< per rover id; empty: no part
    std::vector<bool> alive;                           ///< per rover id, at `time`
    std::vector<Vec2> path;                            ///< this rover's path over its part
  };
  [[nodiscard]] int epochCount() const;
  [[nodiscard]] EpochView epoch(int index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmplan
