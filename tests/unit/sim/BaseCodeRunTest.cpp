// `--behaviour base-code` in the `gazebo` world: the pickup follows the base code's timeline,
// nest tags drive zone entry, every strategy runs under it, and the time-use counters add up.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "WorldTestSupport.hpp"
#include "swarmplan/planners/strategies/StrategyRegistry.hpp"
#include "swarmplan/scenario/WorldParams.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"
#include "swarmplan/sim/SimRoverIO.hpp"
#include "swarmplan/sim/Simulation.hpp"
#include "swarmplan/sim/World.hpp"
#include "swarmplan/swarm/BaseCodeController.hpp"

namespace swarmplan {
namespace {

/// Never proposes anything: the rover stands once its first leg is done.
class Finished final : public SearchStrategy {
 public:
  [[nodiscard]] std::string_view name() const override { return "finished"; }
  SearchProposal nextWaypoint(const SearchContext& ctx) override {
    return {ctx.pose.position, true};
  }
};

/// The base code, with what it commands and sees logged every tick.
class LoggedBaseCode final : public Controller {
 public:
  struct Row {
    double t;
    std::string state;
    double linear;
    GripperState gripper;
  };
  explicit LoggedBaseCode(const Pose2& start)
      : inner_(std::make_unique<Finished>(), BaseCodeParams{}, start) {}
  void step(SimTime now, RoverIO& io) override {
    inner_.step(now, io);
    rows.push_back({now.seconds, std::string(inner_.stateName()),
                    dynamic_cast<SimRoverIO&>(io).command().linear, io.gripper()});
  }
  [[nodiscard]] std::string_view stateName() const override { return inner_.stateName(); }
  std::vector<Row> rows;

 private:
  BaseCodeController inner_;
};

WorldParams quietGazebo() {
  return testing::quietGazeboParams();
}

RunOptions untracked() {
  RunOptions o;
  o.recordTrace = false;
  o.recordTracks = false;
  return o;
}

TEST(BaseCode, ThePickupFollowsTheBaseCodesTimeline) {
  const WorldParams p = quietGazebo();
  // Facing away from the cube: the first leg (straight back) turns the rover towards it.
  const Pose2 start{Vec2(3.0, 3.0), 0.0};
  World world(testing::squareField(12.0), p, {start}, {Vec2(2.1, 3.0)}, 1);
  auto owned = std::make_unique<LoggedBaseCode>(start);
  LoggedBaseCode* log = owned.get();
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(std::move(owned));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{40.0});
  const auto& rows = log->rows;
  double lock = -1.0;
  for (const auto& r : rows)
    if (r.state == "pickup") {
      lock = r.t;
      break;
    }
  ASSERT_GE(lock, 0.0) << "never locked on the cube";
  const double base = p.gripper.closeTime + p.gripper.liftTime;
  double closing = -1.0, holding = -1.0;
  for (const auto& r : rows) {
    if (r.t < lock) continue;
    if (closing < 0.0 && r.gripper == GripperState::Closing) closing = r.t;
    if (holding < 0.0 && r.gripper == GripperState::Holding) holding = r.t;
    const double td = r.t - lock;
    if (holding >= 0.0) break;
    if (td < 1.5 - 1e-9) {
      EXPECT_NEAR(r.linear, 0.18, 1e-12) << td;  // blind drive
    } else if (td > 1.5 + 1e-9 && td < 2.0 - 1e-9) {
      EXPECT_EQ(r.linear, 0.0) << td;  // close the fingers
    } else if (td > 2.0 + 1e-9) {
      EXPECT_NEAR(r.linear, -0.15, 1e-12) << td;  // raise the wrist, reverse
    }
  }
  // Close commanded at 1.5 s (seen Closing on the next tick), the cube held closeTime + liftTime
  // later, confirmed before the 4 s "not confirmed" step, and the rover heads home.
  EXPECT_NEAR(closing - lock, 1.6, 0.1 + 1e-9);
  ASSERT_GE(holding, 0.0) << "the grab failed";
  EXPECT_NEAR(holding - closing, base, 0.1 + 1e-9);
  EXPECT_LT(holding - lock, 4.0);
  bool returned = false;
  for (const auto& r : rows)
    if (r.t > holding && (r.state == "return" || r.state == "dropoff")) returned = true;
  EXPECT_TRUE(returned);
}

TEST(BaseCode, NestTagsDriveZoneEntry) {
  const StrategyRegistry registry = builtinStrategies();
  auto delivered = [&](double zoneTagSize) {
    int dropoffs = 0;
    double dropoffSeconds = 0.0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Scenario s;
      s.seed = seed;
      s.minutes = 12.0;
      s.profile = "gazebo";
      applyWorldProfile(s.world, "gazebo");
      s.world.camera.zoneTagSize = zoneTagSize;
      s.controller = "base-code";
      s.strategyParams = {{"strategy.site_fidelity", "false"}};
      const RunResult r = runSimulation(s, registry, untracked());
      for (const RoverStats& st : r.roverStats) {
        dropoffs += st.dropoffs;
        for (const StateTime& t : st.stateTime)
          if (t.state == "dropoff") dropoffSeconds += t.seconds;
      }
    }
    return std::make_pair(dropoffs, dropoffSeconds);
  };
  const auto [seen, seenSeconds] = delivered(0.04);
  EXPECT_GT(seen, 0);
  // Nest tags too small to detect: the rovers reach the estimate and spiral, but never enter.
  const auto [unseen, unseenSeconds] = delivered(0.002);
  EXPECT_EQ(unseen, 0);
  EXPECT_GT(unseenSeconds, 60.0);
}

TEST(BaseCode, EveryStrategyRunsUnderItAndTheTimeUseAddsUp) {
  const StrategyRegistry registry = builtinStrategies();
  for (const std::string& name : registry.names()) {
    Scenario s;
    s.seed = 2;
    s.minutes = 2.0;
    s.strategy = name;
    s.profile = "gazebo";
    applyWorldProfile(s.world, "gazebo");
    s.controller = "base-code";
    const RunResult r = runSimulation(s, registry, untracked());
    int carried = 0, field = 0;
    for (const CubeTruth& c : r.finalCubes) {
      carried += c.state == CubeState::Carried ? 1 : 0;
      field += c.state == CubeState::Field ? 1 : 0;
    }
    EXPECT_EQ(r.collected + carried + field, r.cubesTotal) << name;
    for (const RoverStats& st : r.roverStats) {
      double total = 0.0;
      for (const StateTime& t : st.stateTime) {
        EXPECT_GE(t.episodes, 1) << name;
        total += t.seconds;
      }
      EXPECT_NEAR(total, r.simSeconds, 1e-6) << name;
    }
  }
}

}  // namespace
}  // namespace swarmplan
