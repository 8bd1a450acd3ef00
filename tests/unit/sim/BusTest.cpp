// SimBus: delivery rules (never to the sender, latency, order), loss statistics, the views of
// collectRuns() against the copies of collect(), and message passing between controllers
// through the World.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "WorldTestSupport.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/sim/SimBus.hpp"
#include "swarmplan/sim/World.hpp"

namespace swarmplan {
namespace {

using testing::ScriptedController;
using testing::squareField;

Message visited(double x) {
  return VisitedMessage{Vec2(x, 0.0)};
}
double xOf(const Envelope& e) {
  return std::get<VisitedMessage>(e.message).point.x();
}

TEST(Bus, NeverDeliversToTheSenderAndOrdersBySendTimeThenSender) {
  SimBus bus(BusParams{}, 1, 3);
  bus.publish(RoverId{2}, SimTime{0.0}, visited(1));
  bus.publish(RoverId{0}, SimTime{0.0}, visited(2));
  bus.publish(RoverId{0}, SimTime{0.0}, visited(3));
  bus.publish(RoverId{1}, SimTime{0.1}, visited(4));
  std::vector<Envelope> got;
  bus.collect(RoverId{0}, SimTime{1.0}, got);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(xOf(got[0]), 1);
  EXPECT_EQ(xOf(got[1]), 4);
  got.clear();
  bus.collect(RoverId{1}, SimTime{1.0}, got);
  ASSERT_EQ(got.size(), 3u);
  // Same delivery time: sender 0 (in its send order) before sender 2.
  EXPECT_EQ(xOf(got[0]), 2);
  EXPECT_EQ(xOf(got[1]), 3);
  EXPECT_EQ(xOf(got[2]), 1);
  EXPECT_EQ(got[2].from, RoverId{2});
  got.clear();
  bus.collect(RoverId{1}, SimTime{2.0}, got);
  EXPECT_TRUE(got.empty()) << "collected messages are forgotten";
}

TEST(Bus, HoldsMessagesForTheirLatency) {
  BusParams params;
  params.latency = 0.5;
  SimBus bus(params, 1, 2);
  bus.publish(RoverId{0}, SimTime{1.0}, visited(7));
  std::vector<Envelope> got;
  bus.collect(RoverId{1}, SimTime{1.4}, got);
  EXPECT_TRUE(got.empty());
  bus.collect(RoverId{1}, SimTime{1.5}, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].sent.seconds, 1.0);
}

TEST(Bus, LosesMessagesAtTheConfiguredRateAndReproducibly) {
  BusParams params;
  params.lossProbability = 0.25;
  auto run = [&](std::uint64_t seed) {
    SimBus bus(params, seed, 4);
    std::vector<Envelope> got;
    std::vector<int> counts(4, 0);
    for (int k = 0; k < 2000; ++k) {
      const SimTime t{0.1 * k};
      bus.publish(RoverId{k % 4}, t, visited(k));
      for (int r = 0; r < 4; ++r) {
        got.clear();
        bus.collect(RoverId{r}, t, got);
        counts[static_cast<std::size_t>(r)] += static_cast<int>(got.size());
      }
    }
    return counts;
  };
  const auto a = run(3);
  EXPECT_EQ(a, run(3));
  EXPECT_NE(a, run(4));
  for (int c : a) {
    // Each rover is offered 1500 messages (those not its own).
    EXPECT_NEAR(c / 1500.0, 0.75, 4.0 * std::sqrt(0.25 * 0.75 / 1500.0));
  }
}

TEST(Bus, RejectsImpossibleParameters) {
  BusParams bad;
  bad.lossProbability = 1.5;
  EXPECT_THROW(SimBus(bad, 1, 2), InputError);
  bad = BusParams{};
  bad.latency = -1.0;
  EXPECT_THROW(SimBus(bad, 1, 2), InputError);
}

TEST(Bus, ControllersHearEachOtherThroughTheWorldOneTickLater) {
  WorldParams p;
  p.bus.latency = 0.3;
  World world(squareField(10.0), p, {{Vec2(-2.0, 2.0), 0.0}, {Vec2(2.0, 2.0), 0.0}}, {}, 1);
  std::vector<std::pair<double, Envelope>> heard;
  std::vector<std::unique_ptr<Controller>> cs;
  cs.push_back(std::make_unique<ScriptedController>([](SimTime now, RoverIO& io) {
    if (std::abs(now.seconds - 1.0) < 1e-9) io.broadcast(PickupMessage{Vec2(1.0, 2.0)});
    EXPECT_TRUE(io.inbox().empty()) << "a sender never hears itself";
  }));
  cs.push_back(std::make_unique<ScriptedController>([&heard](SimTime now, RoverIO& io) {
    for (const Envelope& e : io.inbox()) heard.emplace_back(now.seconds, e);
  }));
  world.setControllers(std::move(cs));
  world.runUntil(SimTime{3.0});
  ASSERT_EQ(heard.size(), 1u);
  EXPECT_NEAR(heard[0].first, 1.3, 1e-9);
  EXPECT_EQ(heard[0].second.from, RoverId{0});
  EXPECT_TRUE(std::holds_alternative<PickupMessage>(heard[0].second.message));
}

std::vector<Envelope> flatten(const std::vector<std::span<const Envelope>>& runs) {
  std::vector<Envelope> out;
  for (const Inbox::Run& r : runs) out.insert(out.end(), r.begin(), r.end());
  return out;
}
bool sameEnvelopes(const std::vector<Envelope>& a, const std::vector<Envelope>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].from != b[i].from || a[i].sent.seconds != b[i].sent.seconds || xOf(a[i]) != xOf(b[i]))
      return false;
  return true;
}

// Two buses fed the same publishes, one read by collect() and one by collectRuns(), rovers in
// a random order each tick, some skipping ticks (discard), a listener reading every tick, and
// now and then a publish out of time order: every read gives the same envelopes in the same
// order, and a view still holds them after its rover published (publishes wait outside the
// log until the next read).
TEST(Bus, ViewsOfTheLogHoldWhatCopiesHold) {
  constexpr int kRovers = 7;
  for (const double latency : {0.0, 0.25}) {
    BusParams params;
    params.latency = latency;
    SimBus copied(params, 3, kRovers), viewed(params, 3, kRovers);
    const RoverId listenerA = copied.addListener(), listenerB = viewed.addListener();
    ASSERT_EQ(listenerA, listenerB);
    Rng rng(11);
    std::vector<int> order(kRovers);
    for (int i = 0; i < kRovers; ++i) order[static_cast<std::size_t>(i)] = i;
    int reads = 0, multiRun = 0;
    std::vector<std::span<const Envelope>> held;
    std::vector<Envelope> heldExpected;
    for (int tick = 0; tick < 400; ++tick) {
      const SimTime now{0.1 * tick};
      const std::uint64_t limit = viewed.published();
      ASSERT_EQ(copied.published(), limit);
      for (std::size_t i = order.size(); i > 1; --i)
        std::swap(order[i - 1], order[static_cast<std::size_t>(rng.below(i))]);
      for (const int r : order) {
        const RoverId id{r};
        if (rng.bernoulli(0.2)) {  // does not look at its inbox this tick
          copied.discard(id, now, limit);
          viewed.discard(id, now, limit);
        } else {
          std::vector<Envelope> expected;
          copied.collect(id, now, expected, limit);
          std::vector<std::span<const Envelope>> runs;
          ASSERT_TRUE(viewed.collectRuns(id, now, runs, limit));
          ASSERT_TRUE(sameEnvelopes(flatten(runs), expected)) << "tick " << tick << " rover " << r;
          ++reads;
          multiRun += static_cast<int>(runs.size() > 1);
          held = std::move(runs);
          heldExpected = std::move(expected);
        }
        // Each rover broadcasts a few messages, sometimes stamped a tick early (out of order).
        const int count = static_cast<int>(rng.below(4));
        for (int k = 0; k < count; ++k) {
          const SimTime sent{rng.bernoulli(0.05) && tick > 0 ? now.seconds - 0.1 : now.seconds};
          const Message m = visited(static_cast<double>(tick * 100 + r * 10 + k));
          copied.publish(id, sent, m);
          viewed.publish(id, sent, m);
        }
        // The rover's view still holds after its own broadcasts (read again, as a controller
        // may, later in its step); the next rover's read may move the log.
        ASSERT_TRUE(sameEnvelopes(flatten(held), heldExpected)) << "tick " << tick;
        held.clear();
        heldExpected.clear();
      }
      std::vector<Envelope> a, b;
      copied.collect(listenerA, now, a);
      viewed.collect(listenerB, now, b);
      ASSERT_TRUE(sameEnvelopes(a, b)) << "listener, tick " << tick;
      ASSERT_EQ(copied.pending(), viewed.pending());
    }
    EXPECT_GT(reads, 2000);
    EXPECT_GT(multiRun, 100) << "own messages split the views";
  }
}

TEST(Bus, CollectRunsLeavesLossyDeliveryToCollect) {
  BusParams params;
  params.lossProbability = 0.5;
  SimBus bus(params, 1, 2);
  bus.publish(RoverId{0}, SimTime{0.0}, visited(1));
  std::vector<std::span<const Envelope>> runs;
  EXPECT_FALSE(bus.collectRuns(RoverId{1}, SimTime{1.0}, runs, UINT64_MAX));
  EXPECT_TRUE(runs.empty());
  EXPECT_EQ(bus.pending(), 1u) << "nothing was read";
}

}  // namespace
}  // namespace swarmplan
