#pragma once
// CpfaStrategy ("cpfa"): the central-place foraging algorithm of Hecker & Moses (2015, "Beyond
// pheromones: evolving error-tolerant, flexible, and scalable ant-inspired robot swarms", Swarm
// Intelligence 9) as its reference controllers implement it (ARGoS: BCLab-UNM/CPFA-ARGoS
// CPFA_controller; on swarmies: BCLab-UNM/CPFA-ROS CPFASearchController). Every decision is
// taken when the rover asks for its next waypoint (one step):
//
//   travel (uninformed): from the nest towards a wall point at a uniformly random bearing from
//     home, in `travel_step` legs; after each leg the rover starts searching with probability
//     `switch_probability` (p_s), or when the wall is reached.
//   travel (informed): straight to a site (site fidelity or a pheromone); searching starts
//     there. While travelling, cubes seen are ignored (`ignore_cubes_while_travelling`).
//   search: each step first gives up with probability `give_up_probability` (p_r: drive back to
//     within `nest_radius` of home, then choose again as at a drop-off, without a pickup site);
//     else turns by N(0, sigma) and goes `search_step` ahead. Uninformed: sigma =
//     `uninformed_sigma` (omega). Informed, t steps after the search began:
//     sigma_t = omega + (4 pi - omega) exp(-`informed_decay` * t), wrapped to [-pi, pi].
//   pickup: c = the largest number of cubes seen in one camera frame within `density_radius`
//     of the pickup point since the search was last resumed (at least 1: the cube itself).
//   drop-off: with probability Pois(c; `pheromone_rate`) (the Poisson CDF at c) lay a pheromone
//     at the pickup site: broadcast it (TeamEvent CubeSighting, value c) and keep it. Then,
//     with probability Pois(c; `site_fidelity_rate`) return to the pickup site (resumeTarget);
//     else follow a pheromone, chosen with probability proportional to its weight; else travel
//     uninformed.
//   pheromones (own and heard): weight exp(-`pheromone_decay` * (now - laid)); forgotten once
//     the weight falls to `pheromone_threshold` or below.
//
// The defaults are the published parameter set (CPFA-ARGoS experiments/CPFAExample.xml,
// docs/STRATEGIES.md): p_s 0.504, p_r 0.001, omega 7 deg, lambda_id 0.28, lambda_sf 4.27,
// lambda_lp 3.75, lambda_pd 0.03 /s. ARGoS takes a decision per 0.08 m step every 0.5 s; here a
// step is `search_step` (0.5 m as on the swarmies, since the waypoint tolerance is 0.15 m), and
// p_s, p_r and lambda_id are applied per step as in ARGoS. Travel whose straight line would pass
// within `zone_margin` of the collection zone goes round it (that detour is not a travel leg:
// a rover that sees the zone turns away from it, which would end every such travel). Waypoints stay
// `wall_margin` inside the known field (a turn that leaves it is redrawn, after kMaxRedraws from a
// uniform heading, then the rover steps towards home). Never finished. Units: m, rad, s, field
// frame. Not thread-safe (one instance per rover, owns its random stream).

#include <optional>
#include <utility>
#include <vector>

#include "swarmplan/maps/Random.hpp"
#include "swarmplan/planners/strategies/SearchStrategy.hpp"

namespace swarmplan {

struct CpfaParams {
  double switchProbability = 0.504;            ///< p_s, per travel leg
  double giveUpProbability = 0.001;            ///< p_r, per search step
  double uninformedSigma = 7.0 * kPi / 180.0;  ///< omega, rad
  double informedDecay = 0.28;                 ///< lambda_id, per search step
  double siteFidelityRate = 4.27;              ///< lambda_sf
  double pheromoneRate = 3.75;                 ///< lambda_lp
  double pheromoneDecay = 0.03;                ///< lambda_pd, 1/s
  double pheromoneThreshold = 0.001;           ///< weight at or below which a pheromone is gone
  double travelStep = 0.5;                     ///< m
  double searchStep = 0.5;                     ///< m
  double densityRadius = 0.2;                  ///< m, cubes this close to the pickup count in c
  double nestRadius = 1.5;                     ///< m, a rover giving up is home this close
  double wallMargin = 0.5;                     ///< m
  double zoneMargin = 0.5;                     ///< m, travel goes round the zone, this far from it
  bool ignoreCubesWhileTravelling = true;

  void describe(ParameterTable& table, const std::string& prefix);
};

/// The Poisson cumulative distribution P(X <= k) for X ~ Poisson(lambda); 0 for k < 0.
[[nodiscard]] double poissonCdf(int k, double lambda);

class CpfaStrategy final : public SearchStrategy {
 public:
  enum class Phase { TravelUninformed, TravelInformed, SearchUninformed, SearchInformed, GiveUp };
  struct Pheromone {
    Vec2 point;
    double laid = 0.0;  ///< s
    int count = 1;      ///< c of the pickup that laid it
  };
  static constexpr int kMaxRedraws = 16;

  /// Throws InputError for probabilities outside [0, 1] or non-positive steps.
  CpfaStrategy(const StrategySetup& setup, const CpfaParams& params);
  [[nodiscard]] std::string_view name() const override { return "cpfa"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override;
  void onCubeSeen(const SearchContext& ctx, const Vec2& where) override;
  void onPickup(const SearchContext& ctx, const Vec2& where) override;
  void onDropoff(const SearchContext& ctx) override;
  std::optional<Vec2> resumeTarget(const SearchContext& ctx) override;
  [[nodiscard]] bool wantsCube(const SearchContext& ctx, const Vec2& where) override;
  [[nodiscard]] bool hearsTeam() const override { return true; }
  void onTeamEvent(const SearchContext& ctx, const TeamEvent& event) override;
  void takeAnnouncements(std::vector<TeamEvent>& out) override;

  // For tests and pictures.
  [[nodiscard]] Phase phase() const { return phase_; }
  /// Where an informed travel goes (valid in TravelInformed).
  [[nodiscard]] const std::optional<Vec2>& site() const { return site_; }
  /// c of the last pickup.
  [[nodiscard]] int lastDensity() const { return density_; }
  /// Pheromones still active at `now`, and their weights.
  [[nodiscard]] std::vector<std::pair<Pheromone, double>> pheromones(double now) const;

 private:
  [[nodiscard]] double weight(const Pheromone& p, double now) const;
  void forgetFaded(double now);
  [[nodiscard]] bool allowed(const Vec2& p) const;
  /// The decision at the nest (after a drop-off, or having given up).
  void chooseDeparture(const SearchContext& ctx, bool afterPickup);
  void startUninformedTravel(const SearchContext& ctx);
  void startSearch(Phase phase);
  /// One search step; `mayGiveUp` is false right after a decision at the nest.
  SearchProposal searchStep(const SearchContext& ctx, bool mayGiveUp);
  SearchProposal travelLeg(const SearchContext& ctx, bool mayGiveUp);
  /// The first waypoint of the phase chosen at the nest.
  SearchProposal depart(const SearchContext& ctx);

  CpfaParams params_;
  const Field* field_;
  double zoneSide_;
  Rng rng_;
  Phase phase_ = Phase::TravelUninformed;
  bool started_ = false;
  Vec2 travelTarget_{0.0, 0.0};
  int travelLegs_ = 0;
  std::optional<Vec2> site_;
  int searchSteps_ = 0;  ///< t of the informed search
  // Pickup site and density.
  std::optional<Vec2> pickupSite_;
  int density_ = 0;
  struct Sighting {
    double frame;
    Vec2 where;
  };
  std::vector<Sighting> sightings_;
  std::vector<Pheromone> pheromones_;
  std::vector<TeamEvent> outbox_;
};

}  // namespace swarmplan
