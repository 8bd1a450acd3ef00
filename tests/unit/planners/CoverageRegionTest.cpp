// CoverageRegion::mayContainSegment, the router's cheap test before containsSegment: it may
// only say no where containsSegment says no. Checked on what is left of the preliminary arena
// once a lawnmower's swaths (discs and rectangles round its vertices) and a block are taken
// away (the regions the partitioned strategy plans in), for every pair of the remainder's
// vertices (the router's queries), random segments and segments grazing the boundary, at the
// planner's tolerance and at far larger ones.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../../../planners/src/coverage/CoverageRegion.hpp"
#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {
namespace {

std::vector<PolygonWithHoles> remainder() {
  const Field field = buildArena(arenaPreset("swarmathon-prelim").arena, 1, "prelim");
  SweptArea swept;
  swept.pathWidth = 0.5;
  std::vector<Vec2> mower;
  for (int k = 0; k < 9; ++k) {  // legs 0.9 m apart: strips between them are left
    const double y = -6.0 + 0.9 * k;
    mower.emplace_back(k % 2 == 0 ? -6.0 : 1.5, y);
    mower.emplace_back(k % 2 == 0 ? 1.5 : -6.0, y);
  }
  swept.paths.push_back(mower);
  swept.paths.push_back({{3.0, -6.0}, {4.1, -2.3}, {6.0, 1.7}, {2.6, 5.9}});
  swept.polygons.push_back({Ring{{2.0, 2.0}, {4.5, 2.5}, {3.5, 4.5}}, {}});
  const PartitionPlan plan = repartition(field, swept, {Pose2{{0.0, 0.0}, 0.0}}, {});
  std::vector<PolygonWithHoles> pieces;
  for (const Part& part : plan.parts)
    pieces.insert(pieces.end(), part.pieces.begin(), part.pieces.end());
  return pieces;
}

TEST(CoverageRegion, MayContainSegmentNeverRefusesASegmentThatIsInside) {
  const std::vector<PolygonWithHoles> pieces = remainder();
  std::vector<Vec2> vertices;
  for (const PolygonWithHoles& p : pieces) {
    vertices.insert(vertices.end(), p.outer.begin(), p.outer.end());
    for (const Ring& h : p.holes) vertices.insert(vertices.end(), h.begin(), h.end());
  }
  ASSERT_GT(vertices.size(), 150u);  // a region worth routing through
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> coord(-7.5, 7.5), jitter(-1.0, 1.0);
  for (const double tolerance : {1.5e-9, 1e-4, 0.02}) {
    const coverage::CoverageRegion region(pieces, tolerance);
    long inside = 0, refused = 0, tested = 0;
    auto check = [&](const Vec2& a, const Vec2& b) {
      ++tested;
      const bool contains = region.containsSegment(a, b);
      const bool may = region.mayContainSegment(a, b);
      if (contains) ++inside;
      if (!may) ++refused;
      ASSERT_TRUE(may || !contains) << "tolerance " << tolerance << ": (" << a.x() << ", " << a.y()
                                    << ") - (" << b.x() << ", " << b.y() << ")";
    };
    for (std::size_t i = 0; i < vertices.size(); i += 2)
      for (std::size_t j = i + 1; j < vertices.size(); j += 3) check(vertices[i], vertices[j]);
    for (int k = 0; k < 20000; ++k) check({coord(gen), coord(gen)}, {coord(gen), coord(gen)});
    // Grazing: from a vertex along its ring's edge and a hair to either side of it.
    for (std::size_t i = 0; i + 1 < vertices.size(); ++i) {
      const Vec2 d = vertices[i + 1] - vertices[i];
      const Vec2 side = Vec2(-d.y(), d.x()) * (tolerance * jitter(gen) * 3.0 / (d.norm() + 1e-300));
      check(vertices[i] + side, vertices[i + 1] + side);
      check(vertices[i], vertices[i] + 2.0 * d + side);
    }
    EXPECT_GT(inside, 1000) << tolerance;
    EXPECT_GT(refused, tested / 10) << tolerance;  // and it does refuse a share of them
  }
}

}  // namespace
}  // namespace swarmplan
