// Layout files against the simulator: a generated power-law layout written as CSV and as a
// Gazebo world reads back to the same cubes (and single linkage at 0.16 m finds its 85 piles),
// and a round run from a layout starts from exactly its cubes and accounts for every one.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "CubesAccountedFor.hpp"
#include "TempFolderTest.hpp"
#include "swarmplan/scenario/Layout.hpp"
#include "swarmplan/scenario/LayoutClusters.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"
#include "swarmplan/sim/CubeLayout.hpp"
#include "swarmplan/sim/Simulation.hpp"

namespace swarmplan {
namespace {

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// A world in the competition's structure, written here independently of the reader: the
/// first half of the cubes inline, the rest as includes; every declared pose off by 1 m and
/// the true ones in the <state> block, which must win.
std::string worldOf(const std::vector<Vec2>& cubes) {
  std::string declared, state;
  for (std::size_t i = 0; i < cubes.size(); ++i) {
    const std::string name = "at" + std::to_string(i);
    const std::string off = exact(cubes[i].x() + 1.0) + " " + exact(cubes[i].y()) + " 0.025 0 0 0";
    const std::string pose = exact(cubes[i].x()) + " " + exact(cubes[i].y()) + " 0.025 0 0 0";
    if (i % 2 == 0)
      declared += "    <model name='" + name + "'><pose frame=''>" + off + "</pose></model>\n";
    else
      declared += "    <include><uri>model://at0</uri><name>" + name + "</name><pose>" + off +
                  "</pose></include>\n";
    state += "      <model name='" + name + "'><pose frame=''>" + pose + "</pose></model>\n";
  }
  return "<?xml version='1.0'?>\n<sdf version='1.6'>\n  <world name='default'>\n"
         "    <include><uri>model://ground_plane</uri></include>\n"
         "    <light name='sun' type='directional'/>\n" +
         declared + "    <state world_name='default'>\n" + state +
         "    </state>\n  </world>\n</sdf>\n";
}

std::vector<Vec2> sorted(std::vector<Vec2> v) {
  std::sort(v.begin(), v.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  return v;
}

class LayoutRoundTrip : public testing::TempFolderTest {};

TEST_F(LayoutRoundTrip, APowerLawLayoutReadsBackFromCsvAndSdf) {
  const Scenario s = loadScenario("swarmathon-prelim");
  const Field field = s.buildField();
  const CubeLayout generated =
      placeCubes(field, CubeDistribution::PowerLaw, s.world.cubes, s.resolvedStartPoses(), 11);
  ASSERT_EQ(generated.cubes.size(), 256u);

  Layout layout;
  layout.source = "generated";
  for (std::size_t i = 0; i < generated.cubes.size(); ++i)
    layout.cubes.push_back(
        {LayoutKind::Cube, "at" + std::to_string(i), generated.cubes[i], 0.0, 0.0});
  const std::string csv = write("power.csv", layoutCsv(layout));
  const std::string world = write("power.world", worldOf(generated.cubes));

  for (const std::string& path : {csv, world}) {
    const Layout back = readLayout(path);
    EXPECT_TRUE(back.unrecognised.empty()) << path;
    EXPECT_TRUE(back.rocks.empty()) << path;
    std::vector<Vec2> cubes;
    for (const LayoutObject& c : back.cubes) cubes.push_back(c.position);
    EXPECT_EQ(sorted(cubes), sorted(generated.cubes)) << path;
    // Every cube is where the generator put it, so the checks of a run pass...
    EXPECT_EQ(layoutCubes(back, field, s.layoutParams, s.world.cubes.size).size(), 256u);
    // ...and single linkage at 0.16 m finds the piles: 1 x 64, 4 x 16, 16 x 4, 64 singles.
    const auto counts = clusterSizeCounts(singleLinkageClusters(cubes, 0.16));
    EXPECT_EQ(counts, (std::map<int, int>{{1, 64}, {4, 16}, {16, 4}, {64, 1}})) << path;
  }
}

TEST_F(LayoutRoundTrip, ARunStartsFromTheLayoutAndConservesItsCubes) {
  write("round.csv",
        "kind,x,y,yaw\ncube,1.5,0.5,0\ncube,1.55,0.5,0\ncube,-2,2,0\ncube,3,-3,0\n"
        "cube,-1.6,-0.3,0\nrock,4,1,0.5\nrock,-4,-4,0\n");
  const std::string file = write("round.yaml", "layout: round.csv\nminutes: 2\nseed: 5\n");
  const Scenario s = loadScenario(file);
  const RunResult r = runSimulation(s, builtinStrategies());
  EXPECT_EQ(r.distribution, "layout");
  ASSERT_EQ(r.cubesTotal, 5);
  EXPECT_EQ(r.initialCubes[1], Vec2(1.55, 0.5));
  ASSERT_TRUE(r.field.has_value());
  EXPECT_EQ(r.field->holes().size(), 2u);
  EXPECT_FALSE(r.field->contains(Vec2(4.0, 1.0)));
  testing::expectCubesAccountedFor(r);
}

}  // namespace
}  // namespace swarmplan
