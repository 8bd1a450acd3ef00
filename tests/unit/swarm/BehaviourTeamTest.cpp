// The behaviour's side of the swarm: Bus messages translated into TeamEvents for strategies
// that listen, announcements broadcast, peers told apart from obstacles, cubes a strategy does
// not want left alone, and cubes put down at a strategy's delivery point.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "swarm/FakeRoverIO.hpp"
#include "swarmplan/swarm/BehaviourController.hpp"

using namespace swarmplan;

namespace {

struct TeamRig {
  TeamRig(const Pose2& start, std::vector<Vec2> wps) : io(test::FakeWorldOptions{}, start) {
    auto s = std::make_unique<test::ScriptedStrategy>(std::move(wps));
    strategy = s.get();
    owned = std::move(s);
  }
  BehaviourController& controller() {
    if (!built) built = std::make_unique<BehaviourController>(std::move(owned), params, io.truth);
    return *built;
  }
  test::FakeRoverIO io;
  BehaviourParams params;
  test::ScriptedStrategy* strategy = nullptr;
  std::unique_ptr<SearchStrategy> owned;
  std::unique_ptr<BehaviourController> built;
};

template <class M>
int countSent(const std::vector<Message>& sent) {
  return static_cast<int>(std::count_if(
      sent.begin(), sent.end(), [](const Message& m) { return std::holds_alternative<M>(m); }));
}

}  // namespace

TEST(BehaviourTeam, ListeningStrategyHearsTeamEventsButNotMapUpdates) {
  TeamRig rig(Pose2{{2.0, 0.0}, 0.0}, {{4.0, 0.0}});
  rig.strategy->listens = true;
  rig.io.inboxMessages = {
      Envelope{RoverId{1}, SimTime{0.5}, PoseMessage{Pose2{{3.0, -1.0}, 0.25}}},
      Envelope{RoverId{2}, SimTime{0.6}, VisitedMessage{{1.0, 1.0}}},
      Envelope{RoverId{2}, SimTime{0.6}, ObstacleMessage{{1.5, 1.0}}},
      Envelope{RoverId{3}, SimTime{0.7}, CubeLeftMessage{{-2.0, 0.5}}},
      Envelope{RoverId{3}, SimTime{0.7}, ClaimMessage{42, {1.0, -2.0}}},
      Envelope{RoverId{1}, SimTime{0.8}, PartDoneMessage{5}},
  };
  rig.io.sense(SimTime{1.0});
  rig.controller().step(SimTime{1.0}, rig.io);
  const auto& h = rig.strategy->heard;
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0].kind, TeamEvent::Kind::PeerPose);
  EXPECT_EQ(h[0].from, RoverId{1});
  EXPECT_EQ(h[0].point, Vec2(3.0, -1.0));
  EXPECT_DOUBLE_EQ(h[0].yaw, 0.25);
  EXPECT_DOUBLE_EQ(h[0].sent.seconds, 0.5);
  EXPECT_EQ(h[1].kind, TeamEvent::Kind::CubeLeft);
  EXPECT_EQ(h[1].point, Vec2(-2.0, 0.5));
  EXPECT_EQ(h[2].kind, TeamEvent::Kind::Claim);
  EXPECT_EQ(h[2].value, 42);
  EXPECT_EQ(h[2].point, Vec2(1.0, -2.0));
  EXPECT_EQ(h[3].kind, TeamEvent::Kind::PartDone);
  EXPECT_EQ(h[3].value, 5);
}

TEST(BehaviourTeam, DeafStrategyNeverReadsTheInbox) {
  TeamRig rig(Pose2{{2.0, 0.0}, 0.0}, {{4.0, 0.0}});
  rig.io.inboxMessages = {Envelope{RoverId{1}, SimTime{0.5}, CubeLeftMessage{{1.0, 1.0}}}};
  test::run(rig.controller(), rig.io, 5.0);
  EXPECT_EQ(rig.io.inboxReads, 0);
  EXPECT_TRUE(rig.strategy->heard.empty());
}

TEST(BehaviourTeam, AnnouncementsAreBroadcastAsMessages) {
  TeamRig rig(Pose2{{2.0, 0.0}, 0.0}, {{4.0, 0.0}});
  TeamEvent visited;
  visited.kind = TeamEvent::Kind::Visited;
  visited.point = {2.5, 0.5};
  TeamEvent claim;
  claim.kind = TeamEvent::Kind::Claim;
  claim.value = 7;
  claim.point = {-1.0, 3.0};
  rig.strategy->announce = {visited, claim};
  rig.io.sense(SimTime{0.0});
  rig.controller().step(SimTime{0.0}, rig.io);
  std::vector<Vec2> visitedSent;
  std::vector<ClaimMessage> claims;
  for (const Message& m : rig.io.sent) {
    if (const auto* v = std::get_if<VisitedMessage>(&m)) visitedSent.push_back(v->point);
    if (const auto* c = std::get_if<ClaimMessage>(&m)) claims.push_back(*c);
  }
  ASSERT_EQ(visitedSent.size(), 1u);
  EXPECT_EQ(visitedSent[0], Vec2(2.5, 0.5));
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims[0].task, 7);
  EXPECT_EQ(claims[0].point, Vec2(-1.0, 3.0));
  // Drained: nothing is sent twice.
  rig.io.sense(SimTime{0.1});
  rig.controller().step(SimTime{0.1}, rig.io);
  EXPECT_EQ(countSent<VisitedMessage>(rig.io.sent), 1);
}

// The same rock as in AvoidanceTurnsAwayFromTheNearerSideAndResumes, but another rover says it
// stands right there: the rover still turns away, and reports no obstacle.
TEST(BehaviourTeam, SonarHitOnAHeardRoverIsNotAnObstacle) {
  for (const bool peerThere : {false, true}) {
    TeamRig rig(Pose2{{1.3, 0.0}, 0.0}, {{6.0, 0.0}, {6.0, -3.0}});
    rig.strategy->listens = true;
    rig.io.obstacles = {{{2.7, 0.6}, 0.3}};
    bool avoided = false;
    test::run(rig.controller(), rig.io, 30.0, [&](double t) {
      avoided = avoided || rig.controller().state() == BehaviourState::Avoid;
      rig.io.inboxMessages.clear();
      if (peerThere)
        rig.io.inboxMessages.push_back(
            Envelope{RoverId{1}, SimTime{t}, PoseMessage{Pose2{{2.7, 0.6}, 0.0}}});
      return true;
    });
    EXPECT_TRUE(avoided) << peerThere;
    if (peerThere) {
      EXPECT_EQ(countSent<ObstacleMessage>(rig.io.sent), 0);
      EXPECT_TRUE(rig.strategy->obstacles.empty());
    } else {
      EXPECT_GE(countSent<ObstacleMessage>(rig.io.sent), 1);
      EXPECT_FALSE(rig.strategy->obstacles.empty());
    }
  }
}

TEST(BehaviourTeam, UnwantedCubesAreLeftAlone) {
  TeamRig rig(Pose2{{1.3, 0.0}, 0.0}, {{4.0, 0.0}, {4.0, 2.0}});
  rig.io.cubes = {{1.95, 0.08}};
  rig.strategy->wants = [](const SearchContext&, const Vec2&) { return false; };
  std::vector<std::string> states;
  test::run(rig.controller(), rig.io, 30.0, [&](double) {
    states.emplace_back(rig.controller().stateName());
    return true;
  });
  EXPECT_FALSE(rig.strategy->cubesSeen.empty());                       // seen, reported ...
  EXPECT_EQ(std::count(states.begin(), states.end(), "approach"), 0);  // ... and left alone
  EXPECT_TRUE(rig.strategy->pickups.empty());
}

TEST(BehaviourTeam, CubeIsPutDownAtTheDeliveryPoint) {
  TeamRig rig(Pose2{{1.3, 0.0}, 0.0}, {{4.0, 0.0}, {4.0, 2.0}});
  rig.io.cubes = {{1.95, 0.08}};
  const Vec2 drop(3.0, 1.2);
  rig.strategy->delivery = drop;
  // Once it has been left, the cube is the next rover's business.
  rig.strategy->wants = [&](const SearchContext&, const Vec2& where) {
    return (where - drop).norm() > 0.5;
  };
  rig.strategy->resume = Vec2(3.5, -1.0);
  test::run(rig.controller(), rig.io, 120.0, [&](double) {
    return !(rig.strategy->cubesLeft.size() == 1 &&
             rig.controller().state() == BehaviourState::Search);
  });
  ASSERT_EQ(rig.strategy->pickups.size(), 1u);
  ASSERT_EQ(rig.strategy->cubesLeft.size(), 1u);
  EXPECT_EQ(rig.strategy->dropoffs, 0);
  EXPECT_EQ(rig.io.carried, -1);
  EXPECT_EQ(rig.io.gripper(), GripperState::Open);
  // The cube lies at the delivery point (within the waypoint tolerance and the grasp slack),
  // not in the zone, and the strategy was told where.
  EXPECT_LT((rig.io.cubes[0] - drop).norm(), 0.2) << rig.io.cubes[0].transpose();
  EXPECT_FALSE(rig.io.inZone(rig.io.cubes[0]));
  EXPECT_LT((rig.strategy->cubesLeft[0] - rig.io.cubes[0]).norm(), 0.1);
  EXPECT_EQ(rig.strategy->resumeAsked, 1);
}
