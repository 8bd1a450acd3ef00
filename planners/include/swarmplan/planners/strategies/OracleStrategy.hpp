#pragma once
// OracleStrategy ("oracle"): an upper bound, not a search. It reads the simulator's ground truth
// (StrategySetup::oracle: the true positions of the cubes outside the zone and not held) and
// drives to the nearest cube (from its own position estimate) that no other rover has claimed,
// so that the camera sees it and the behaviour picks it up. With `nearest_rover_first` (the
// default) it first looks among the cubes no other rover is nearer to (by the poses the rovers
// broadcast, heard within `peer_max_age`), and takes the nearest of all only when there is none:
// three rovers that all fetch the cubes nearest the zone get in each other's way (in 10 rounds
// it raised the mean from 118.6 to 125.0 cubes). It shows how far a strategy is from
// what the rovers' driving, camera and gripper allow; no real rover can run it.
//
// Claims: on choosing a new cube the rover announces a Claim (TeamEvent, point = the cube's true
// position); every rover keeps the latest claim of each other rover, for `claim_max_age`. A cube
// is claimed when a claim point lies within `claim_radius` of it. When two rovers claim the same
// cube the earlier claim holds (the same time: the lower rover id), so both agree on the winner
// without another message.
//
// Waypoints: towards the cube in legs of at most `max_leg` (the choice is revisited after each),
// the last one ending `standoff` short of the cube, facing it, where the camera (about 0.11 m to
// 0.74 m ahead) sees it. Asked again there without having seen it, the rover drives to the cube
// itself; after `max_attempts` such arrivals the cube is skipped for `skip_time`. A drive whose
// straight line would pass within `zone_margin` of the collection zone goes round it instead,
// and cubes closer than that to the zone are left alone: a searching rover that sees the zone
// turns away from it (avoidance.avoid_zone), so it could not fetch them anyway. Finished
// (the behaviour idles and asks again later) when no unclaimed cube is left.
// Units: m, s, field frame. Not thread-safe (one instance per rover).

#include <cstdint>
#include <optional>
#include <vector>

#include "swarmplan/maps/RoverIndex.hpp"
#include "swarmplan/planners/strategies/SearchStrategy.hpp"

namespace swarmplan {

struct OracleParams {
  double standoff = 0.4;          ///< m, the last leg stops this far short of the cube
  double maxLeg = 2.0;            ///< m
  double claimRadius = 0.03;      ///< m, a claim names the cube this close to its point
  double claimMaxAge = 300.0;     ///< s, older claims are ignored
  int maxAttempts = 3;            ///< arrivals at a cube without seeing it before skipping it
  double skipTime = 60.0;         ///< s a skipped cube is left alone
  double zoneMargin = 0.5;        ///< m, drives keep this far from the zone
  bool nearestRoverFirst = true;  ///< prefer cubes no other rover is nearer to
  double peerMaxAge = 5.0;        ///< s, a peer's broadcast pose is trusted this long

  void describe(ParameterTable& table, const std::string& prefix);
};

class OracleStrategy final : public SearchStrategy {
 public:
  /// `groundTruth` (the simulator's) must outlive the strategy. Throws InputError when a
  /// distance is not positive.
  OracleStrategy(const StrategySetup& setup, const OracleParams& params,
                 const CubeOracle& groundTruth);
  [[nodiscard]] std::string_view name() const override { return "oracle"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override;
  void onPickup(const SearchContext& ctx, const Vec2& where) override;
  [[nodiscard]] bool hearsTeam() const override { return true; }
  void onTeamEvent(const SearchContext& ctx, const TeamEvent& event) override;
  void takeAnnouncements(std::vector<TeamEvent>& out) override;

  /// The cube the rover is going for (its true position), if any.
  [[nodiscard]] const std::optional<Vec2>& target() const { return target_; }

 private:
  struct Claim {
    RoverId by;
    Vec2 point;
    double at = 0.0;
  };
  struct Peer {
    RoverId id;
    Vec2 position;
    double heard = 0.0;
  };
  struct Skip {
    Vec2 point;
    double until = 0.0;
  };
  /// Whether another rover's claim on the cube at `cube` holds against this rover's, among the
  /// claims the last indexClaims(now) kept (the fresh ones), looking only near the cube.
  [[nodiscard]] bool claimedByOther(const Vec2& cube) const;
  /// The claims fresh at `now` by cell (claim_radius a side, a hair more): a claim within
  /// claim_radius of a cube lies in the cube's cell or one of its eight neighbours. Built once
  /// per waypoint, so that choosing among c cubes with n rovers' claims costs c + n, not c n.
  void indexClaims(double now);
  [[nodiscard]] bool skipped(const Vec2& cube, double now) const;

  OracleParams params_;
  RoverId id_;
  const CubeOracle* oracle_;
  double zoneSide_;
  std::vector<Claim> claims_;  ///< the latest claim of each other rover
  RoverIndex claimIndex_;      ///< where each rover's claim sits in claims_
  struct CellClaim {
    std::int64_t cx = 0, cy = 0;  ///< the claim point's cell
    int claim = 0;                ///< index into claims_
  };
  std::vector<CellClaim> claimCells_;  ///< indexClaims(): sorted by cell
  std::vector<int> claimsAnywhere_;    ///< indexClaims(): fresh claims at non-finite points
  double claimCell_ = 1.0;             ///< side of a cell of claimCells_
  std::vector<Skip> skips_;
  std::vector<Peer> peers_;  ///< the latest broadcast pose of each other rover
  RoverIndex peerIndex_;     ///< where each rover sits in peers_
  std::optional<Vec2> target_;
  double claimedAt_ = 0.0;
  int attempts_ = 0;
  std::vector<Vec2> cubes_;  ///< scratch
  std::vector<TeamEvent> outbox_;
};

}  // namespace swarmplan
