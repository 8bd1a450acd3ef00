// ContactSolver on its own: overlapping rovers end a contact diameter apart and the contact is
// counted once per tick; a stopped rover takes none of the push; a rover pressed into a wall is
// put back on the free side and the wall contact counted.

#include <gtest/gtest.h>

#include <vector>

#include "WorldTestSupport.hpp"
#include "swarmplan/maps/Random.hpp"
#include "world/ContactSolver.hpp"
#include "world/StaticObstacles.hpp"

namespace swarmplan {
namespace {

using testing::squareField;

struct ContactScene {
  Field field;
  double radius = 0.2;
  detail::StaticObstacles statics;
  detail::PointBins bins;
  detail::ContactSolver solver;
  std::vector<RoverTruth> truth;
  std::vector<Pose2> previous;

  ContactScene(Field f, const std::vector<Vec2>& before) : field(std::move(f)) {
    const Box2 box = testing::worldBox(field);
    statics = detail::StaticObstacles(field, detail::UniformGrid(box, 1.0));
    bins = detail::PointBins(detail::UniformGrid(box, 2.0));
    solver = detail::ContactSolver(box, radius, static_cast<int>(before.size()));
    for (const Vec2& p : before) {
      previous.push_back(Pose2{p, 0.0});
      truth.push_back(RoverTruth{Pose2{p, 0.0}});
    }
    bins.rebuild(static_cast<int>(before.size()), [&](int i) { return before[i]; });
  }
  void moveTo(int i, const Vec2& p) { truth[i].pose.position = p; }
  void resolve() { solver.resolve(truth, previous, bins, statics); }
  [[nodiscard]] double gap() const {
    return (truth[1].pose.position - truth[0].pose.position).norm();
  }
};

TEST(ContactSolver, OverlappingRoversEndADiameterApartAndCountOnce) {
  ContactScene s(squareField(10.0), {Vec2(0.0, 0.0), Vec2(1.0, 0.0)});
  s.moveTo(1, Vec2(0.3, 0.0));  // 0.3 m apart, 0.4 m needed
  s.resolve();
  EXPECT_NEAR(s.gap(), 2.0 * s.radius, 1e-9);
  // Each took half the push.
  EXPECT_NEAR(s.truth[0].pose.position.x(), -0.05, 1e-9);
  EXPECT_EQ(s.solver.counts().rover, 1);
  EXPECT_EQ(s.solver.counts().wall, 0);
}

TEST(ContactSolver, AStoppedRoverTakesNoneOfThePush) {
  ContactScene s(squareField(10.0), {Vec2(0.0, 0.0), Vec2(1.0, 0.0)});
  s.truth[0].stopped = true;
  s.moveTo(1, Vec2(0.3, 0.0));
  s.resolve();
  EXPECT_EQ(s.truth[0].pose.position, Vec2(0.0, 0.0));
  EXPECT_NEAR(s.truth[1].pose.position.x(), 2.0 * s.radius, 1e-9);
}

TEST(ContactSolver, ARoverPressedIntoAWallIsPutBackOnTheFreeSide) {
  // The east wall at x = 5.
  ContactScene s(squareField(10.0), {Vec2(4.5, 0.0)});
  s.moveTo(0, Vec2(4.9, 0.0));
  s.resolve();
  EXPECT_NEAR(s.truth[0].pose.position.x(), 5.0 - s.radius, 1e-9);
  EXPECT_EQ(s.solver.counts().wall, 1);
  EXPECT_EQ(s.solver.counts().rock, 0);
  // Resting against it is a contact again on the next tick, not a new push.
  s.previous[0] = s.truth[0].pose;
  s.resolve();
  EXPECT_NEAR(s.truth[0].pose.position.x(), 5.0 - s.radius, 1e-9);
}

TEST(ContactSolver, TestingEveryPairAndTheGridsListsResolveACrowdAlike) {
  // A crowd pushed together near a wall and a rock, tick after tick: the solver that tests every
  // pair and the one that takes candidates from its grid give bitwise the same positions and
  // counts (the same candidate pairs in the same order).
  for (const int crowd : {12, 40}) {
    const Field field = squareField(8.0, {squareRing(Vec2(1.5, 1.5), 0.5)});
    Rng layout(11, RngCategory::Layout, static_cast<std::uint64_t>(crowd));
    std::vector<Vec2> start;
    while (static_cast<int>(start.size()) < crowd) {
      const Vec2 p(layout.uniform(-3.5, 3.5), layout.uniform(-3.5, 3.5));
      if ((p - Vec2(1.5, 1.5)).cwiseAbs().maxCoeff() > 0.8) start.push_back(p);
    }
    ContactScene every(field, start), lists(field, start);
    // Each crowd both ways, whatever the default threshold: every pair tested, or the lists.
    every.solver = detail::ContactSolver(testing::worldBox(field), every.radius, crowd, crowd);
    lists.solver = detail::ContactSolver(testing::worldBox(field), lists.radius, crowd, 0);
    for (int tick = 0; tick < 30; ++tick) {
      for (ContactScene* s : {&every, &lists}) {
        for (int i = 0; i < crowd; ++i) {
          s->previous[i] = s->truth[i].pose;
          const Vec2 p = s->truth[i].pose.position;
          s->moveTo(i, p + 0.15 * (Vec2(0.5, -0.5) - p).normalized());  // towards one point
        }
        s->bins.rebuild(crowd, [&](int i) { return s->previous[i].position; });
        s->resolve();
      }
      for (int i = 0; i < crowd; ++i)
        ASSERT_EQ(every.truth[i].pose.position, lists.truth[i].pose.position)
            << crowd << " rovers, tick " << tick << ", rover " << i;
    }
    EXPECT_EQ(every.solver.counts().rover, lists.solver.counts().rover);
    EXPECT_EQ(every.solver.counts().wall, lists.solver.counts().wall);
    EXPECT_EQ(every.solver.counts().rock, lists.solver.counts().rock);
    EXPECT_GT(every.solver.counts().rover, crowd) << "the crowd must press together";
  }
}

}  // namespace
}  // namespace swarmplan
