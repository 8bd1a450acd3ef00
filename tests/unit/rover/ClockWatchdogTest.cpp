#include "ClockWatchdog.hpp"

#include <gtest/gtest.h>

namespace swarmplan::ros1 {
namespace {

using Change = ClockWatchdog::Change;

TEST(ClockWatchdog, AClockThatMovesNeverStalls) {
  // Simulated time at 5x real time, /clock every 20 ms of wall time, watched for 100 s.
  ClockWatchdog w(1.0, 0.1);
  for (int k = 0; k <= 5000; ++k) {
    EXPECT_EQ(w.observe(0.02 * k, 0.1 * k), Change::None);
    EXPECT_FALSE(w.stopDue(0.02 * k));
  }
  EXPECT_FALSE(w.stalled());
}

TEST(ClockWatchdog, StallsOnceTimeStandsStillForTheTimeout) {
  ClockWatchdog w(1.0, 0.1);
  EXPECT_EQ(w.observe(10.0, 50.0), Change::None);
  EXPECT_EQ(w.observe(10.2, 50.1), Change::None);  // the last advance
  EXPECT_DOUBLE_EQ(w.deadline(), 11.2);
  EXPECT_EQ(w.observe(11.19, 50.1), Change::None);
  EXPECT_FALSE(w.stalled());
  EXPECT_EQ(w.observe(11.2, 50.1), Change::Stalled);
  EXPECT_TRUE(w.stalled());
  EXPECT_DOUBLE_EQ(w.sinceAdvance(11.2), 1.0);
  // Said once: later observations of the same stall change nothing.
  EXPECT_EQ(w.observe(12.0, 50.1), Change::None);
  EXPECT_EQ(w.observe(30.0, 50.1), Change::None);
  EXPECT_TRUE(w.stalled());
}

TEST(ClockWatchdog, TheFirstObservationIsOnlyTheOrigin) {
  ClockWatchdog w(1.0, 0.1);
  EXPECT_EQ(w.observe(100.0, 7.0), Change::None);
  EXPECT_EQ(w.observe(100.9, 7.0), Change::None);
  EXPECT_EQ(w.observe(101.0, 7.0), Change::Stalled);
}

TEST(ClockWatchdog, ResumesWhenTimeAdvancesAgain) {
  ClockWatchdog w(0.5, 0.1);
  w.observe(0.0, 1.0);
  EXPECT_EQ(w.observe(0.6, 1.0), Change::Stalled);
  EXPECT_EQ(w.observe(3.0, 1.05), Change::Resumed);  // a pause or a jump: either moves
  EXPECT_FALSE(w.stalled());
  EXPECT_DOUBLE_EQ(w.deadline(), 3.5);
  EXPECT_EQ(w.observe(3.4, 1.05), Change::None);
  EXPECT_EQ(w.observe(3.5, 1.05), Change::Stalled);  // and can stall again
}

TEST(ClockWatchdog, AClockGoingBackAdvancesOnlyPastWhereItWas) {
  ClockWatchdog w(1.0, 0.1);
  w.observe(0.0, 100.0);
  EXPECT_EQ(w.observe(0.5, 3.0), Change::None);  // a simulator restarted from 0
  EXPECT_EQ(w.observe(0.9, 4.0), Change::None);
  EXPECT_EQ(w.observe(1.0, 5.0), Change::Stalled);  // the driver's next tick is past 100 s
  EXPECT_EQ(w.observe(2.0, 99.0), Change::None);
  EXPECT_EQ(w.observe(2.1, 100.1), Change::Resumed);
}

TEST(ClockWatchdog, ZeroCommandsAtTheStallThenEveryStopPeriod) {
  ClockWatchdog w(1.0, 0.1);
  w.observe(0.0, 1.0);
  EXPECT_FALSE(w.stopDue(0.5));  // not stalled: the controllers drive
  ASSERT_EQ(w.observe(1.0, 1.0), Change::Stalled);
  EXPECT_TRUE(w.stopDue(1.0));
  EXPECT_FALSE(w.stopDue(1.05));
  EXPECT_FALSE(w.stopDue(1.099));
  EXPECT_TRUE(w.stopDue(1.1));
  int sent = 0;
  for (int k = 0; k < 1000; ++k) sent += w.stopDue(1.1 + 0.002 * (k + 1)) ? 1 : 0;
  EXPECT_NEAR(sent, 20, 1);  // 2 s of wall time polled every 2 ms: one every 0.1 s
  ASSERT_EQ(w.observe(3.2, 1.1), Change::Resumed);
  EXPECT_FALSE(w.stopDue(3.3));
  ASSERT_EQ(w.observe(4.2, 1.1), Change::Stalled);
  EXPECT_TRUE(w.stopDue(4.2));  // a new stall stops at once
}

}  // namespace
}  // namespace swarmplan::ros1
