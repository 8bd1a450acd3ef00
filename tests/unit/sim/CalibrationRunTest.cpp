// The behaviour's calibration of the field's frame in the simulator (docs/BEHAVIOUR.md
// "Calibration"): under the physical profile, with the field turned in the rovers' GPS/compass
// frame by 0, 17, 45 and 90 degrees, the estimated heading is within 5 degrees of the truth
// after the start phase on at least 9 of 10 seeds; without calibration the error is the
// rotation; told the rotation, there is no phase and the GPS frame is exact.

#include <gtest/gtest.h>

#include <cmath>

#include "WorldTestSupport.hpp"
#include "swarmplan/scenario/WorldProfiles.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

Scenario physicalRound(std::uint64_t seed, double rotationDeg) {
  Scenario s;
  s.seed = seed;
  s.strategy = "partitioned";
  s.minutes = 2.0;
  applyWorldProfile(s, "physical");
  s.world.field.rotationRandom = false;
  s.world.field.rotation = rotationDeg;
  return s;
}

RunOptions everyTenSeconds() {
  RunOptions o;
  o.recordTrace = false;
  o.recordTracks = false;
  o.calibrationInterval = 10.0;
  return o;
}

// The largest heading error of any rover after the phase (samples and the end).
double worstHeadingErrorAfterPhase(const RunResult& r, double phaseEnd) {
  double worst = 0.0;
  for (const RoverStats& s : r.roverStats) {
    EXPECT_TRUE(s.calibration.has_value());
    if (!s.calibration) continue;
    EXPECT_TRUE(s.calibration->estimated);
    for (const CalibrationSample& x : s.calibration->overTime)
      if (x.t > phaseEnd) worst = std::max(worst, std::abs(x.headingErrorDeg));
    worst = std::max(worst, std::abs(s.calibration->end.headingErrorDeg));
  }
  return worst;
}

TEST(CalibrationRun, HeadingWithinFiveDegreesAfterThePhaseOnNineOfTenSeeds) {
  const StrategyRegistry registry = builtinStrategies();
  for (const double rotation : {0.0, 17.0, 45.0, 90.0}) {
    int within = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Scenario s = physicalRound(seed, rotation);
      const double phaseEnd = s.behaviour.calibration.duration + s.behaviour.calibration.teamWait;
      const RunResult r = runSimulation(s, registry, everyTenSeconds());
      const double worst = worstHeadingErrorAfterPhase(r, phaseEnd);
      if (worst < 5.0) ++within;
      for (const RoverStats& st : r.roverStats) {
        if (st.calibration) {
          EXPECT_EQ(st.calibration->teamHeard, s.rovers) << "seed " << seed;
        }
      }
    }
    EXPECT_GE(within, 9) << "rotation " << rotation << " deg";
  }
}

TEST(CalibrationRun, WithoutCalibrationTheErrorIsTheRotation) {
  const StrategyRegistry registry = builtinStrategies();
  // The GPS frame stays turned by the whole rotation; the heading, fused from it and the
  // odometry, ends near it: every rover far from the calibrated rounds' 5 degrees, the mean
  // within a few degrees of 45.
  double sum = 0.0;
  int rovers = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Scenario s = physicalRound(seed, 45.0);
    s.behaviour.calibration.enabled = false;
    const RunResult r = runSimulation(s, registry, everyTenSeconds());
    for (const RoverStats& st : r.roverStats) {
      ASSERT_TRUE(st.calibration.has_value());
      EXPECT_FALSE(st.calibration->estimated);
      EXPECT_NEAR(st.calibration->end.rotationErrorDeg, -45.0, 1e-9);
      EXPECT_GT(std::abs(st.calibration->end.headingErrorDeg), 20.0) << "seed " << seed;
      sum += std::abs(st.calibration->end.headingErrorDeg);
      ++rovers;
    }
  }
  EXPECT_NEAR(sum / rovers, 45.0, 8.0);
}

TEST(CalibrationRun, AToldRotationHasNoPhaseAndAnExactGpsFrame) {
  const StrategyRegistry registry = builtinStrategies();
  Scenario s = physicalRound(4, 17.0);
  s.world.field.rotationKnown = true;
  const RunResult r = runSimulation(s, registry, everyTenSeconds());
  for (const RoverStats& st : r.roverStats) {
    ASSERT_TRUE(st.calibration.has_value());
    EXPECT_FALSE(st.calibration->estimated);
    EXPECT_NEAR(st.calibration->end.rotationErrorDeg, 0.0, 1e-9);
    for (const StateTime& t : st.stateTime) EXPECT_NE(t.state, "calibrate");
  }
}

TEST(CalibrationRun, TheRotationIsDrawnPerSeedUnderPhysical) {
  Scenario a, b;
  applyWorldProfile(a, "physical");
  applyWorldProfile(b, "physical");
  EXPECT_TRUE(a.world.field.rotationRandom);
  EXPECT_FALSE(a.world.field.rotationKnown);
  const StrategyRegistry registry = builtinStrategies();
  a.seed = 1;
  b.seed = 2;
  a.minutes = b.minutes = 0.5;
  const RunResult ra = runSimulation(a, registry, everyTenSeconds());
  const RunResult rb = runSimulation(b, registry, everyTenSeconds());
  // Assumed 0 before the phase ends; the rotation errors then differ by the two rotations.
  ASSERT_TRUE(ra.roverStats[0].calibration && rb.roverStats[0].calibration);
  ASSERT_FALSE(ra.roverStats[0].calibration->overTime.empty());
  EXPECT_NE(ra.roverStats[0].calibration->overTime.front().rotationErrorDeg,
            rb.roverStats[0].calibration->overTime.front().rotationErrorDeg);
}

}  // namespace
}  // namespace swarmplan
