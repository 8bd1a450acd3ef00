// The simulated inbox is filled lazily (only when a controller reads it). These tests pin the
// semantics that must not depend on that: a message sent in tick k is heard in tick k + 1 by
// every other rover, whatever their ids, exactly once; a tick's messages that a rover does not
// read are gone by the next tick.

#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "WorldTestSupport.hpp"

namespace swarmplan {
namespace {

using testing::idealParams;
using testing::ScriptedController;
using testing::squareField;

std::vector<Pose2> threeStarts() {
  return {Pose2{{-2.0, 0.0}, 0.0}, Pose2{{2.0, 0.0}, kPi}, Pose2{{0.0, 2.0}, -kPi / 2}};
}

/// Each rover broadcasts its tick number (as ClaimMessage::task) every tick and, when `reads`
/// says so, records what it hears as (tick heard, sender, tick sent).
struct Log {
  std::vector<std::vector<std::array<int, 3>>> heard{3};
};

std::vector<std::unique_ptr<Controller>> talkers(Log& log, std::function<bool(int, long)> reads) {
  std::vector<std::unique_ptr<Controller>> out;
  for (int id = 0; id < 3; ++id) {
    out.push_back(std::make_unique<ScriptedController>([&log, reads, id](SimTime now, RoverIO& io) {
      const long tick = std::lround(now.seconds / 0.1);
      if (reads(id, tick)) {
        for (const Envelope& e : io.inbox()) {
          const auto* claim = std::get_if<ClaimMessage>(&e.message);
          ASSERT_NE(claim, nullptr);
          log.heard[static_cast<std::size_t>(id)].push_back(
              {static_cast<int>(tick), e.from.value, claim->task});
        }
      }
      io.broadcast(ClaimMessage{static_cast<int>(tick), Vec2::Zero()});
    }));
  }
  return out;
}

TEST(WorldInbox, EveryMessageIsHeardOnceOnTheNextTickByEveryOtherRover) {
  World world(squareField(10.0), idealParams(), threeStarts(), {}, 3);
  Log log;
  world.setControllers(talkers(log, [](int, long) { return true; }));
  const int ticks = 20;
  for (int k = 0; k < ticks; ++k) world.tick();
  for (int id = 0; id < 3; ++id) {
    std::map<std::pair<int, int>, int> count;  // (sender, tick sent) -> times heard
    for (const auto& [heardAt, from, sent] : log.heard[static_cast<std::size_t>(id)]) {
      EXPECT_NE(from, id) << "a rover heard itself";
      EXPECT_EQ(heardAt, sent + 1) << "rover " << id << " heard " << from << "'s tick " << sent;
      ++count[{from, sent}];
    }
    // Every other rover's messages of ticks 0 .. ticks-2 were heard exactly once.
    for (int from = 0; from < 3; ++from) {
      if (from == id) continue;
      for (int sent = 0; sent + 1 < ticks; ++sent)
        EXPECT_EQ((count[{from, sent}]), 1) << "rover " << id << " from " << from << " @" << sent;
    }
  }
}

TEST(WorldInbox, UnreadTicksAreForgottenNotDeliveredLater) {
  World world(squareField(10.0), idealParams(), threeStarts(), {}, 3);
  Log log;
  // Rover 0 reads only on even ticks; the others never read.
  world.setControllers(talkers(log, [](int id, long tick) { return id == 0 && tick % 2 == 0; }));
  for (int k = 0; k < 21; ++k) world.tick();
  ASSERT_FALSE(log.heard[0].empty());
  for (const auto& [heardAt, from, sent] : log.heard[0]) {
    EXPECT_EQ(heardAt % 2, 0);
    EXPECT_EQ(sent, heardAt - 1) << "an unread tick's message arrived late";
    EXPECT_NE(from, 0);
  }
  EXPECT_EQ(log.heard[0].size(), 2u * 10u);  // ticks 2, 4, ..., 20: two senders each
}

}  // namespace
}  // namespace swarmplan
