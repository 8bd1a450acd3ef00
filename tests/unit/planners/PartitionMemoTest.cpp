// PartitionMemo: repartition() once per distinct input, the same plan as computed afresh; any
// difference in the inputs (one ulp, the sign of a zero, another field object, the method)
// computes again; the oldest result goes first; a call that throws remembers nothing. The same
// for relayLayout() and splitBand().

#include "swarmplan/planners/partition/PartitionMemo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {
namespace {

Field prelim() {
  return buildArena(arenaPreset("swarmathon-prelim").arena, 1, "prelim");
}

SweptArea someSwept() {
  SweptArea swept;
  swept.polygons.push_back({Ring{{-7.0, -7.0}, {-3.0, -7.0}, {-3.0, -3.0}, {-7.0, -3.0}}, {}});
  swept.paths.push_back({{1.0, -6.0}, {6.0, -6.0}, {6.0, -4.5}});
  swept.pathWidth = 0.5;
  return swept;
}

void expectSamePlan(const PartitionPlan& a, const PartitionPlan& b) {
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    EXPECT_EQ(a.parts[i].rover, b.parts[i].rover) << i;
    EXPECT_EQ(a.parts[i].area, b.parts[i].area) << i;
    EXPECT_TRUE(a.parts[i].pieces == b.parts[i].pieces) << i;
  }
}

TEST(PartitionMemo, TheSameInputsComputeOnceAndGiveThePlanComputedAfresh) {
  const Field field = prelim();
  const std::vector<Pose2> rovers{{{-5, 5}, 0}, {{5, -1}, 0}, {{0, 6}, 0}};
  PartitionOptions options;
  const PartitionPlan afresh = repartition(field, someSwept(), rovers, options);
  PartitionMemo memo;
  for (int k = 0; k < 4; ++k)
    expectSamePlan(memo.repartition(field, someSwept(), rovers, options), afresh);
  EXPECT_EQ(memo.computed(), 1u);
  EXPECT_EQ(memo.reused(), 3u);
}

TEST(PartitionMemo, AnyDifferenceInTheInputsComputesAgain) {
  const Field field = prelim();
  const Field copy = field;  // the same field, another object
  const std::vector<Pose2> rovers{{{-5, 5}, 0.0}, {{5, -1}, 0.0}};
  PartitionOptions options;
  PartitionMemo memo(16);
  (void)memo.repartition(field, someSwept(), rovers, options);
  std::size_t expected = 1;
  auto again = [&](const Field& f, const SweptArea& s, const std::vector<Pose2>& r,
                   const PartitionOptions& o, const char* what) {
    (void)memo.repartition(f, s, r, o);
    EXPECT_EQ(memo.computed(), ++expected) << what;
    EXPECT_EQ(memo.reused(), 0u) << what;
  };
  std::vector<Pose2> ulp = rovers;
  ulp[1].position.x() = std::nextafter(ulp[1].position.x(), 10.0);
  again(field, someSwept(), ulp, options, "a pose one ulp away");
  std::vector<Pose2> negativeZero = rovers;
  negativeZero[0].yaw = -0.0;
  again(field, someSwept(), negativeZero, options, "a yaw of -0");
  again(copy, someSwept(), rovers, options, "another field object");
  SweptArea longer = someSwept();
  longer.paths[0].push_back({6.5, -4.5});
  again(field, longer, rovers, options, "a longer swept path");
  SweptArea wider = someSwept();
  wider.pathWidth = 0.6;
  again(field, wider, rovers, options, "a wider swath");
  PartitionOptions strips = options;
  strips.method = PartitionMethod::Strips;
  again(field, someSwept(), rovers, strips, "another method");
  PartitionOptions heading = options;
  heading.heading = 0.0;
  again(field, someSwept(), rovers, heading, "a heading given");
}

TEST(PartitionMemo, TheOldestResultGoesFirst) {
  const Field field = prelim();
  PartitionOptions options;
  const std::vector<Pose2> a{{{-5, 5}, 0}}, b{{{5, -5}, 0}}, c{{{5, 5}, 0}};
  PartitionMemo memo(2);
  for (const auto* rovers : {&a, &b, &c}) (void)memo.repartition(field, {}, *rovers, options);
  EXPECT_EQ(memo.computed(), 3u);
  (void)memo.repartition(field, {}, c, options);  // still held
  (void)memo.repartition(field, {}, b, options);  // still held
  EXPECT_EQ(memo.reused(), 2u);
  (void)memo.repartition(field, {}, a, options);  // gone: computed again
  EXPECT_EQ(memo.computed(), 4u);
}

TEST(PartitionMemo, ACallThatThrowsRemembersNothing) {
  const Field field = prelim();
  PartitionMemo memo;
  for (int k = 0; k < 2; ++k)
    EXPECT_THROW((void)memo.repartition(field, someSwept(), {}, PartitionOptions{}), InputError);
  EXPECT_EQ(memo.computed(), 0u);
  EXPECT_EQ(memo.reused(), 0u);
}

void expectSameParts(const std::vector<Part>& a, const std::vector<Part>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].rover, b[i].rover) << i;
    EXPECT_EQ(a[i].area, b[i].area) << i;
    EXPECT_TRUE(a[i].pieces == b[i].pieces) << i;
  }
}

TEST(PartitionMemo, RelayLayoutsAndBandSplitsAreTheOnesComputedAfresh) {
  const Field field = prelim();
  const RelayLayout afresh = relayLayout(field, 7, RelayOptions{});
  PartitionMemo memo;
  for (int k = 0; k < 3; ++k) {
    const RelayLayout layout = memo.relayLayout(field, 7, RelayOptions{});
    EXPECT_TRUE(layout.band == afresh.band);
    expectSameParts(layout.searchParts, afresh.searchParts);
    expectSameParts(layout.bandParts, afresh.bandParts);
    EXPECT_EQ(layout.searchRovers, afresh.searchRovers);
    EXPECT_EQ(layout.dropoffRovers, afresh.dropoffRovers);
  }
  EXPECT_EQ(memo.computed(), 1u);
  EXPECT_EQ(memo.reused(), 2u);
  // Another swarm size, band share, drop-off team or start poses is another layout.
  (void)memo.relayLayout(field, 8, RelayOptions{});
  (void)memo.relayLayout(field, 7, RelayOptions{0.25, 0, {}});
  (void)memo.relayLayout(field, 7, RelayOptions{1.0 / 3.0, 3, {}});
  RelayOptions given;
  given.starts = swarmathonStartPoses(7);
  (void)memo.relayLayout(field, 7, given);
  RelayOptions moved = given;
  moved.starts[2].position.y() = std::nextafter(moved.starts[2].position.y(), 10.0);
  (void)memo.relayLayout(field, 7, moved);
  EXPECT_EQ(memo.computed(), 6u);
  (void)memo.relayLayout(field, 7, given);
  EXPECT_EQ(memo.reused(), 3u);

  for (int k = 1; k <= 4; ++k) {
    const std::vector<Part> once = memo.splitBand(field, afresh.band, k);
    expectSameParts(once, splitBand(field, afresh.band, k));
    expectSameParts(memo.splitBand(field, afresh.band, k), once);
  }
  EXPECT_EQ(memo.computed(), 10u);
  EXPECT_EQ(memo.reused(), 7u);
  PolygonWithHoles other = afresh.band;
  other.outer[0].x() = std::nextafter(other.outer[0].x(), -100.0);
  (void)memo.splitBand(field, other, 2);
  EXPECT_EQ(memo.computed(), 11u);
}

}  // namespace
}  // namespace swarmplan
