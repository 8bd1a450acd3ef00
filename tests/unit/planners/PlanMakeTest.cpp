// makePlan: the partition, one coverage path per part from its rover's start, one route per
// rover; and rejection of impossible requests before any geometry is attempted.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/plan/Plan.hpp"

namespace swarmplan::test {
namespace {

struct Request {
  Field field;
  int rovers;
  PartitionOptions partition;
  CoverageOptions coverage;
};

Request prelimRequest(int rovers, PartitionMethod method,
                      const std::string& preset = "swarmathon-prelim") {
  const ArenaPreset& p = arenaPreset(preset);
  Request r{buildArena(p.arena, 7, p.name), rovers, {}, {}};
  r.partition.method = method;
  r.partition.swathWidth = 0.6;
  r.partition.starts = swarmathonStartPoses(rovers);
  r.coverage.swathWidth = 0.6;
  r.coverage.inset = 0.2;
  return r;
}

// Distance by which p lies outside the polygon (0 inside).
double outside(const std::vector<PolygonWithHoles>& pieces, const Vec2& p) {
  double best = 1e300;
  for (const PolygonWithHoles& piece : pieces) {
    if (contains(piece, p)) return 0.0;
    best = std::min(best, distanceToBoundary(piece, p));
  }
  return best;
}

void checkPlan(const Request& r, const Plan& plan) {
  const auto n = static_cast<std::size_t>(r.rovers);
  EXPECT_EQ(plan.fieldName, r.field.name());
  EXPECT_EQ(plan.partition.method, r.partition.method);
  ASSERT_EQ(plan.partition.parts.size(), n);
  ASSERT_EQ(plan.paths.size(), n);
  ASSERT_EQ(plan.routes.size(), n);

  double total = 0.0;
  std::vector<int> partOfRover(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const Part& part = plan.partition.parts[i];
    ASSERT_GE(part.rover, 0);
    ASSERT_LT(part.rover, r.rovers);
    EXPECT_EQ(partOfRover[static_cast<std::size_t>(part.rover)], -1) << "rover with two parts";
    partOfRover[static_cast<std::size_t>(part.rover)] = static_cast<int>(i);
    total += part.area;
    // Paths stay in their part and out of the rocks (up to the planner's own excursion bound).
    for (const Vec2& w : plan.paths[i].waypoints) {
      EXPECT_LE(outside(part.pieces, w), plan.paths[i].certificate.maxExcursion + 1e-6);
      for (const Ring& rock : r.field.holes()) EXPECT_FALSE(contains(rock, w));
    }
    EXPECT_FALSE(plan.paths[i].waypoints.empty()) << "part " << i;
  }
  // Parts share out the field's free area.
  EXPECT_NEAR(total, r.field.area(), 1e-6 * r.field.area());

  for (std::size_t k = 0; k < n; ++k) {
    const RoverRoute& route = plan.routes[k];
    EXPECT_EQ(route.rover, static_cast<int>(k)) << "routes sorted by rover";
    EXPECT_EQ(route.part, partOfRover[k]);
    ASSERT_GE(route.part, 0);
    const auto& path = plan.paths[static_cast<std::size_t>(route.part)].waypoints;
    ASSERT_EQ(route.waypoints.size(), path.size());
    for (std::size_t j = 0; j < path.size(); ++j) EXPECT_EQ(route.waypoints[j], path[j]);
  }
}

TEST(MakePlan, EveryMethodGivesOneRoutePerRoverOverTheWholeField) {
  for (PartitionMethod method :
       {PartitionMethod::Strips, PartitionMethod::Sectors, PartitionMethod::Balanced}) {
    SCOPED_TRACE(toString(method));
    const Request r = prelimRequest(3, method);
    checkPlan(r, makePlan(r.field, r.rovers, r.partition, r.coverage));
  }
}

TEST(MakePlan, WorksAroundRocksAndForSixRovers) {
  for (PartitionMethod method :
       {PartitionMethod::Strips, PartitionMethod::Sectors, PartitionMethod::Balanced}) {
    SCOPED_TRACE(toString(method));
    const Request r = prelimRequest(6, method, "swarmathon-prelim-rocks");
    ASSERT_FALSE(r.field.holes().empty());
    checkPlan(r, makePlan(r.field, r.rovers, r.partition, r.coverage));
  }
}

TEST(MakePlan, EachPathStartsFromItsOwnRoversStart) {
  const Request r = prelimRequest(4, PartitionMethod::Sectors);
  const Plan plan = makePlan(r.field, r.rovers, r.partition, r.coverage);
  for (std::size_t i = 0; i < plan.partition.parts.size(); ++i) {
    const Part& part = plan.partition.parts[i];
    const Vec2 start = r.partition.starts[static_cast<std::size_t>(part.rover)].position;
    const CoveragePath expected = planCoverage(part.pieces, r.coverage, start);
    ASSERT_EQ(plan.paths[i].waypoints.size(), expected.waypoints.size()) << "part " << i;
    for (std::size_t j = 0; j < expected.waypoints.size(); ++j)
      EXPECT_EQ(plan.paths[i].waypoints[j], expected.waypoints[j]);
  }
}

TEST(MakePlan, IsDeterministic) {
  const Request r = prelimRequest(3, PartitionMethod::Balanced, "swarmathon-prelim-rocks");
  EXPECT_EQ(planToJson(makePlan(r.field, r.rovers, r.partition, r.coverage)),
            planToJson(makePlan(r.field, r.rovers, r.partition, r.coverage)));
}

TEST(MakePlan, RejectsImpossibleRequests) {
  Request r = prelimRequest(3, PartitionMethod::Sectors);
  EXPECT_THROW((void)makePlan(r.field, 0, r.partition, r.coverage), InputError);
  EXPECT_THROW((void)makePlan(r.field, -2, r.partition, r.coverage), InputError);
  // 225 m^2 cannot give 1000 parts of at least a swath squared (0.36 m^2).
  EXPECT_THROW((void)makePlan(r.field, 1000, r.partition, r.coverage), InputError);
  CoverageOptions c = r.coverage;
  c.swathWidth = 0.0;
  EXPECT_THROW((void)makePlan(r.field, 3, r.partition, c), InputError);
  c.swathWidth = std::nan("");
  EXPECT_THROW((void)makePlan(r.field, 3, r.partition, c), InputError);
  c = r.coverage;
  c.inset = -0.1;
  EXPECT_THROW((void)makePlan(r.field, 3, r.partition, c), InputError);
  PartitionOptions p = r.partition;
  p.swathWidth = -1.0;
  EXPECT_THROW((void)makePlan(r.field, 3, p, r.coverage), InputError);
}

TEST(MakePlan, RoundTripsThroughPlanJson) {
  const Request r = prelimRequest(3, PartitionMethod::Strips, "swarmathon-prelim-rocks");
  const Plan plan = makePlan(r.field, r.rovers, r.partition, r.coverage);
  const std::string text = planToJson(plan);
  EXPECT_EQ(planToJson(planFromJson(text, "made.json")), text);
}

}  // namespace
}  // namespace swarmplan::test
