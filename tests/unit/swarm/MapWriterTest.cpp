// MapWriter: an echo is another rover when that rover's broadcast poses (before or after the
// echo, within the hold) put it there; a silent rover's echoes are obstacles; echoes at the
// known walls are the walls; a broadcast pose clears the disc the rover stands on; an echo is
// decided only after its hold.
#include "swarmplan/swarm/MapWriter.hpp"

#include <gtest/gtest.h>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"

namespace swarmplan {
namespace {

Envelope pose(int from, double t, const Vec2& p) {
  return Envelope{RoverId{from}, SimTime{t}, PoseMessage{Pose2{p, 0.0}}};
}
Envelope echo(int from, double t, const Vec2& p) {
  return Envelope{RoverId{from}, SimTime{t}, ObstacleMessage{p}};
}

Field arena15() {
  ArenaParams a;
  a.side = 15.0;
  return buildArena(a, 1, "test");
}

MapWriterParams params() {
  MapWriterParams p;
  p.peerRadius = 0.7;
  p.peerSpeed = 0.5;
  p.peerMaxAge = 2.0;
  p.hold = 1.0;
  p.clearRadius = 0.0;  // off unless a test turns it on
  p.wallMargin = 0.3;
  p.obstacleLifetime = 0.0;
  return p;
}

TEST(MapWriter, AnEchoWhereAnotherRoverWasIsThatRover) {
  SharedMap map;
  const Field field = arena15();
  MapWriter writer(map, params(), &field);
  writer.hear(pose(1, 0.0, Vec2(3.0, 0.0)));
  writer.hear(echo(0, 0.5, Vec2(3.4, 0.3)));    // 0.5 m from rover 1's pose, 0.5 s later
  writer.hear(echo(0, 0.5, Vec2(-3.0, -2.0)));  // nobody there
  writer.update(SimTime{1.5});
  EXPECT_EQ(writer.counts().echoes, 2u);
  EXPECT_EQ(writer.counts().peerEchoes, 1u);
  EXPECT_EQ(writer.counts().recorded, 1u);
  std::vector<Vec2> cells;
  map.obstacles(cells);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_NEAR(cells[0].x(), -2.95, 1e-9);
}

TEST(MapWriter, ThePoseSentAfterTheEchoExplainsItToo) {
  SharedMap map;
  MapWriter writer(map, params(), nullptr);
  writer.hear(pose(1, 0.0, Vec2(0.0, 0.0)));  // far from the echo
  writer.hear(echo(0, 0.4, Vec2(5.0, 5.0)));
  writer.update(SimTime{0.5});  // within the hold: undecided
  EXPECT_EQ(writer.counts().peerEchoes + writer.counts().recorded, 0u);
  writer.hear(pose(1, 1.0, Vec2(5.2, 5.1)));  // rover 1 turns out to have been there
  writer.update(SimTime{1.4});
  EXPECT_EQ(writer.counts().peerEchoes, 1u);
  EXPECT_EQ(map.obstacleCells(), 0u);
}

TEST(MapWriter, TheReachGrowsWithTheTimeBetweenPoseAndEchoUpToTheMaxAge) {
  SharedMap map;
  MapWriter writer(map, params(), nullptr);
  writer.hear(pose(1, 0.0, Vec2(0.0, 0.0)));
  // 1.5 s later rover 1 may be 0.7 + 0.5 * 1.5 = 1.45 m away.
  writer.hear(echo(0, 1.5, Vec2(1.4, 0.0)));
  writer.hear(echo(0, 1.5, Vec2(1.5, 0.0)));
  // 2.5 s later (beyond the max age) the pose explains nothing.
  writer.hear(echo(2, 2.5, Vec2(0.1, 0.0)));
  writer.update(SimTime{4.0});
  EXPECT_EQ(writer.counts().peerEchoes, 1u);
  EXPECT_EQ(writer.counts().recorded, 2u);
}

TEST(MapWriter, ARoverNeverExplainsItsOwnEchoes) {
  SharedMap map;
  MapWriter writer(map, params(), nullptr);
  writer.hear(pose(0, 0.0, Vec2(0.0, 0.0)));
  writer.hear(echo(0, 0.0, Vec2(0.4, 0.0)));
  writer.update(SimTime{2.0});
  EXPECT_EQ(writer.counts().recorded, 1u);
}

TEST(MapWriter, EchoesAtOrBeyondTheKnownWallsAreTheWalls) {
  SharedMap map;
  const Field field = arena15();  // walls at +-7.5 m
  MapWriter writer(map, params(), &field);
  writer.hear(echo(0, 0.0, Vec2(7.3, 0.0)));  // 0.2 m inside
  writer.hear(echo(0, 0.0, Vec2(7.9, 1.0)));  // outside
  writer.hear(echo(0, 0.0, Vec2(7.0, 0.0)));  // 0.5 m inside: an obstacle
  writer.update(SimTime{1.0});
  EXPECT_EQ(writer.counts().wallEchoes, 2u);
  EXPECT_EQ(writer.counts().recorded, 1u);
  EXPECT_EQ(map.obstacleCells(), 1u);
}

TEST(MapWriter, ABroadcastPoseClearsTheDiscTheRoverStandsOn) {
  SharedMap map;
  MapWriterParams p = params();
  p.clearRadius = 0.25;
  MapWriter writer(map, p, nullptr);
  writer.hear(echo(0, 0.0, Vec2(2.05, 2.05)));
  writer.update(SimTime{1.0});
  ASSERT_EQ(map.obstacleCells(), 1u);
  writer.hear(pose(3, 5.0, Vec2(2.1, 2.0)));  // long after: explains nothing, but stands there
  writer.update(SimTime{5.1});
  EXPECT_EQ(map.obstacleCells(), 0u);
  EXPECT_EQ(writer.counts().poses, 1u);
}

TEST(MapWriter, VisitedPointsGoStraightIn) {
  SharedMap map;
  MapWriter writer(map, params(), nullptr);
  writer.hear(Envelope{RoverId{0}, SimTime{0.0}, VisitedMessage{Vec2(1.0, 1.0)}});
  writer.hear(Envelope{RoverId{0}, SimTime{0.0}, PickupMessage{Vec2(2.0, 2.0)}});  // not the map's
  writer.update(SimTime{0.1});
  EXPECT_EQ(map.visitedCells(), 1u);
  EXPECT_EQ(map.obstacleCells(), 0u);
}

TEST(MapWriter, ExplainsExactlyTheEchoesABruteForceSearchOfEveryPoseExplains) {
  // Many rovers in a 30 m field: the writer's cell index must find what a scan of every pose
  // sample finds, neither more nor less.
  SharedMap map(0.05);
  MapWriterParams p = params();
  MapWriter writer(map, p, nullptr);
  Rng rng(17);
  std::vector<Envelope> poses;
  for (int t = 0; t < 4; ++t)
    for (int id = 0; id < 40; ++id)
      poses.push_back(pose(id, t * 1.0 + rng.uniform(0.0, 0.1),
                           Vec2(rng.uniform(-15.0, 15.0), rng.uniform(-15.0, 15.0))));
  for (const Envelope& e : poses) writer.hear(e);
  std::size_t expected = 0;
  for (int k = 0; k < 400; ++k) {
    const int from = static_cast<int>(rng.uniform(0.0, 40.0));
    const double t = rng.uniform(2.5, 3.5);  // the samples of t = 0 are too old to count
    const Vec2 point(rng.uniform(-15.0, 15.0), rng.uniform(-15.0, 15.0));
    bool explained = false;
    for (const Envelope& e : poses) {
      if (e.from.value == from) continue;
      const double dt = std::abs(e.sent.seconds - t);
      const double reach = p.peerRadius + p.peerSpeed * dt;
      if (dt <= p.peerMaxAge &&
          (std::get<PoseMessage>(e.message).pose.position - point).norm() <= reach)
        explained = true;
    }
    expected += explained ? 1 : 0;
    writer.hear(echo(from, t, point));
  }
  writer.update(SimTime{10.0});
  ASSERT_GT(expected, 20u);
  ASSERT_LT(expected, 380u);
  EXPECT_EQ(writer.counts().peerEchoes, expected);
}

TEST(MapWriter, RefusesImpossibleParameters) {
  SharedMap map;
  MapWriterParams p = params();
  p.hold = -1.0;
  EXPECT_THROW(MapWriter(map, p, nullptr), InputError);
  p = params();
  p.obstacleLifetime = -5.0;
  EXPECT_THROW(MapWriter(map, p, nullptr), InputError);
}

}  // namespace
}  // namespace swarmplan
