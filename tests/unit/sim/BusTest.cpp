// SimBus: delivery rules (never to the sender, latency, order), loss statistics, and
// message passing between controllers through the World.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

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

}  // namespace
}  // namespace swarmplan
