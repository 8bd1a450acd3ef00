// Layout files (scenario/Layout.hpp): the Gazebo world reader (inline and include models, the
// <state> block's poses winning, SDF 1.6's frame=''), the CSV reader and writer, rock
// footprints, and the checks of a layout against its field; and the scenario's `layout:`.

#include <gtest/gtest.h>

#include <cmath>

#include "ErrorOf.hpp"
#include "TempFolderTest.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/WorkLimits.hpp"
#include "swarmplan/scenario/Layout.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"

namespace swarmplan {
namespace {

using testing::errorOf;

// A world in the structure of the competition's files (SDF 1.4): inline models directly under
// <world>, a light, the ground plane, and a <state> block at the end.
const char* kWorld14 = R"(<?xml version="1.0" ?>
<sdf version="1.4">
  <world name="default">
    <light name="sun" type="directional"><pose>0 0 10 0 0 0</pose></light>
    <model name="ground_plane"><static>true</static><pose>0 0 0 0 0 0</pose></model>
    <model name="at0">
      <pose>1.0 2.0 0.025 0 0 0.3</pose>
      <link name="link"><pose>9 9 9 0 0 0</pose>
        <collision name="c"><geometry><box><size>0.05 0.05 0.05</size></box></geometry></collision>
      </link>
    </model>
    <model name="at1"><pose>-2.5 1.5 0.025 0 0 0</pose></model>
    <model name="at2"><pose>3 -3 0.025 0 0 0</pose></model>
    <model name="rock_barrier"><pose>4 4 0 0 0 0</pose></model>
    <model name="rock_barrier_0"><pose>-4 -4 0 0 0 1.5707963267948966</pose></model>
    <model name="mystery_box"><pose>0 5 0 0 0 0</pose></model>
    <state world_name="default">
      <sim_time>12 0</sim_time>
      <model name="at1"><pose>-2.0 1.0 0.025 0 0 0.5</pose>
        <link name="link"><pose>7 7 7 0 0 0</pose></link></model>
      <model name="rock_barrier"><pose>4.5 4.0 0 0 0 0.25</pose></model>
      <model name="not_declared"><pose>1 1 0 0 0 0</pose></model>
    </state>
  </world>
</sdf>
)";

const LayoutObject* named(const std::vector<LayoutObject>& objects, const std::string& name) {
  for (const LayoutObject& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

TEST(SdfLayout, ReadsCubesAndRocksByNameAndTheStatePosesWin) {
  const Layout l = parseSdfLayout(kWorld14, "w.world");
  ASSERT_EQ(l.cubes.size(), 3u);
  ASSERT_EQ(l.rocks.size(), 2u);
  // Declared pose kept where the state has none; the model's own pose, not its link's.
  const LayoutObject* at0 = named(l.cubes, "at0");
  ASSERT_NE(at0, nullptr);
  EXPECT_DOUBLE_EQ(at0->position.x(), 1.0);
  EXPECT_DOUBLE_EQ(at0->position.y(), 2.0);
  EXPECT_DOUBLE_EQ(at0->yaw, 0.3);
  // The state's pose wins over the declared one.
  const LayoutObject* at1 = named(l.cubes, "at1");
  ASSERT_NE(at1, nullptr);
  EXPECT_DOUBLE_EQ(at1->position.x(), -2.0);
  EXPECT_DOUBLE_EQ(at1->position.y(), 1.0);
  EXPECT_DOUBLE_EQ(at1->yaw, 0.5);
  const LayoutObject* rock = named(l.rocks, "rock_barrier");
  ASSERT_NE(rock, nullptr);
  EXPECT_DOUBLE_EQ(rock->position.x(), 4.5);
  EXPECT_DOUBLE_EQ(rock->yaw, 0.25);
  // The ground plane and the light silently; the unknown model listed, never dropped.
  ASSERT_EQ(l.unrecognised.size(), 1u);
  EXPECT_EQ(l.unrecognised[0], "mystery_box");
  const std::string warning = unrecognisedWarning(l);
  EXPECT_NE(warning.find("w.world"), std::string::npos);
  EXPECT_NE(warning.find("1 model not recognised"), std::string::npos);
  EXPECT_NE(warning.find("mystery_box"), std::string::npos);
  EXPECT_EQ(warning.find('\n'), std::string::npos);
}

TEST(SdfLayout, ReadsTheIncludeFormAndSdf16Frames) {
  const char* world = R"(<sdf version='1.6'>
  <world name='default'>
    <include><uri>model://sun</uri></include>
    <include><uri>model://ground_plane</uri></include>
    <include><uri>model://at0</uri><name>at7</name><pose frame=''>1 1 0 0 0 0</pose></include>
    <include><uri>model://rock_barrier</uri><pose frame=''>-3 2 0 0 0 0.7</pose></include>
    <include><uri>model://oak_tree</uri><name>tree</name></include>
    <model name='at8'><pose frame=''>2 -1 0.025 0 0 0</pose></model>
    <state world_name='default'>
      <model name='at7'><pose frame=''>1.5 -0.75 0.025 0 0 0</pose></model>
      <model name='rock_barrier'><pose frame=''>-3 2.5 0 0 0 0.7</pose></model>
    </state>
  </world>
</sdf>)";
  const Layout l = parseSdfLayout(world, "w.sdf");
  ASSERT_EQ(l.cubes.size(), 2u);
  ASSERT_EQ(l.rocks.size(), 1u);
  const LayoutObject* at7 = named(l.cubes, "at7");
  ASSERT_NE(at7, nullptr);
  EXPECT_DOUBLE_EQ(at7->position.x(), 1.5);
  EXPECT_DOUBLE_EQ(at7->position.y(), -0.75);
  EXPECT_DOUBLE_EQ(l.rocks[0].position.y(), 2.5);  // an include named by its uri
  ASSERT_EQ(l.unrecognised, std::vector<std::string>{"tree"});
}

TEST(SdfLayout, StateInsertionsAndDeletions) {
  const char* world = R"(<sdf version='1.6'><world name='default'>
    <model name='at0'><pose>1 1 0 0 0 0</pose></model>
    <model name='at1'><pose>2 2 0 0 0 0</pose></model>
    <state world_name='default'>
      <insertions><model name='at2'><pose>3 3 0 0 0 0</pose></model></insertions>
      <deletions><name>at0</name></deletions>
    </state>
  </world></sdf>)";
  const Layout l = parseSdfLayout(world, "w.world");
  ASSERT_EQ(l.cubes.size(), 2u);
  EXPECT_EQ(l.cubes[0].name, "at1");
  EXPECT_EQ(l.cubes[1].name, "at2");
}

TEST(SdfLayout, BadFilesAreOneLineErrorsNamingTheFile) {
  EXPECT_NE(errorOf([] {
              (void)parseSdfLayout("<sdf><world><model name='at0'>", "bad.world");
            }).find("bad.world: malformed XML"),
            std::string::npos);
  EXPECT_NE(errorOf([] { (void)parseSdfLayout("<world/>", "w.world"); }).find("not <sdf>"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)parseSdfLayout("<sdf><world/><world/></sdf>", "w.world");
            }).find("more than one <world>"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)parseSdfLayout(
                  "<sdf><world><model name='at0'><pose>1 2 3</pose></model></world></sdf>", "w");
            }).find("needs 6 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)parseSdfLayout(
                  "<sdf><world><model name='at0'><pose>1 2 0 0 0 x</pose>"
                  "</model></world></sdf>",
                  "w");
            }).find("'x' is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)parseSdfLayout(
                  "<sdf><world><model name='at0'><pose frame='rover'>1 2 0 0 0 "
                  "0</pose></model></world></sdf>",
                  "w");
            }).find("frame 'rover'"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)parseSdfLayout(
                  "<sdf><world><model name='at0'/><model name='at0'/></world>"
                  "</sdf>",
                  "w");
            }).find("two models named 'at0'"),
            std::string::npos);
}

TEST(CsvLayout, ReadsRowsWithOptionalYawAndSize) {
  const Layout l = parseCsvLayout(
      "kind,x,y,yaw,size\n# a comment\n\ncube,1,2\ncube, -1.5 , 0.25 ,0.1\nrock,3,4,0.5,2.154\n",
      "l.csv");
  ASSERT_EQ(l.cubes.size(), 2u);
  ASSERT_EQ(l.rocks.size(), 1u);
  EXPECT_DOUBLE_EQ(l.cubes[1].position.x(), -1.5);
  EXPECT_DOUBLE_EQ(l.cubes[1].yaw, 0.1);
  EXPECT_EQ(l.cubes[0].size, 0.0);
  EXPECT_DOUBLE_EQ(l.rocks[0].size, 2.154);
  EXPECT_EQ(l.cubes[0].name, "line 4");
}

TEST(CsvLayout, MoreCubesOrRocksThanARoundMayHaveAreRefusedWhenRead) {
  // The limits of WorkLimits.hpp, one past each: the checks after reading pair every cube with
  // every rock, so the reader refuses before them.
  std::string cubes = "kind,x,y\n";
  for (int i = 0; i <= limits::kMaxCubes; ++i) cubes += "cube," + std::to_string(i) + ",0\n";
  EXPECT_NE(errorOf([&] {
              (void)parseCsvLayout(cubes, "many.csv");
            }).find("many.csv: " + std::to_string(limits::kMaxCubes + 1) + " cubes, more than"),
            std::string::npos);
  std::string rocks = "kind,x,y\n";
  for (int i = 0; i <= limits::kMaxRocks; ++i) rocks += "rock," + std::to_string(i) + ",0\n";
  EXPECT_NE(errorOf([&] {
              (void)parseCsvLayout(rocks, "rocks.csv");
            }).find("rocks.csv: " + std::to_string(limits::kMaxRocks + 1) + " rocks, more than"),
            std::string::npos);
  // At the limit, read.
  std::string atLimit = "kind,x,y\n";
  for (int i = 0; i < limits::kMaxRocks; ++i) atLimit += "rock," + std::to_string(i) + ",0\n";
  EXPECT_EQ(parseCsvLayout(atLimit, "ok.csv").rocks.size(),
            static_cast<std::size_t>(limits::kMaxRocks));
}

TEST(CsvLayout, BadRowsNameTheLine) {
  EXPECT_NE(errorOf([] {
              (void)parseCsvLayout("cube,1,2\nball,1,2\n", "l.csv");
            }).find("l.csv: line 2: kind 'ball'"),
            std::string::npos);
  EXPECT_NE(errorOf([] { (void)parseCsvLayout("cube,1\n", "l.csv"); }).find("line 1"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)parseCsvLayout("cube,1,two\n", "l.csv");
            }).find("y 'two' is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf([] { (void)parseCsvLayout("rock,1,2,0,-1\n", "l.csv"); }).find("size"),
            std::string::npos);
}

TEST(CsvLayout, WrittenRowsReadBackToTheSameObjects) {
  Layout l;
  l.source = "x";
  l.cubes.push_back({LayoutKind::Cube, "a", Vec2(0.1 + 0.2, -1.0 / 3.0), 0.7, 0.0});
  l.cubes.push_back({LayoutKind::Cube, "b", Vec2(5.123456789012345, 2e-9), 0.0, 0.0});
  l.rocks.push_back({LayoutKind::Rock, "r", Vec2(-3.0, 4.0), kPi / 3.0, 0.0});
  const std::string csv = layoutCsv(l);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "kind,x,y,yaw");
  const Layout back = parseCsvLayout(csv, "back.csv");
  ASSERT_EQ(back.cubes.size(), 2u);
  ASSERT_EQ(back.rocks.size(), 1u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.cubes[i].position, l.cubes[i].position);  // exact: shortest round-trip form
    EXPECT_EQ(back.cubes[i].yaw, l.cubes[i].yaw);
  }
  EXPECT_EQ(back.rocks[0].yaw, l.rocks[0].yaw);

  // A size given on one object brings the fifth column, empty for the others.
  l.rocks[0].size = 1.5;
  const std::string sized = layoutCsv(l);
  EXPECT_EQ(sized.substr(0, sized.find('\n')), "kind,x,y,yaw,size");
  const Layout backSized = parseCsvLayout(sized, "sized.csv");
  EXPECT_EQ(backSized.rocks[0].size, 1.5);
  EXPECT_EQ(backSized.cubes[0].size, 0.0);
}

TEST(LayoutGeometry, ARockIsLongAlongItsModelsY) {
  LayoutParams p;
  LayoutObject rock{LayoutKind::Rock, "r", Vec2(2.0, 3.0), 0.0, 0.0};
  auto extent = [](const Ring& ring) {
    Vec2 lo = ring[0], hi = ring[0];
    for (const Vec2& v : ring) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    return Vec2(hi - lo);
  };
  const Vec2 upright = extent(rockFootprint(rock, p));
  EXPECT_NEAR(upright.x(), 0.635, 1e-12);
  EXPECT_NEAR(upright.y(), 1.077, 1e-12);
  rock.yaw = kPi / 2.0;  // turned a quarter: long along x
  const Vec2 turned = extent(rockFootprint(rock, p));
  EXPECT_NEAR(turned.x(), 1.077, 1e-12);
  EXPECT_NEAR(turned.y(), 0.635, 1e-12);
  // The footprint is a parameter; a row's size is the length, the width keeps the ratio.
  p.rockLength = 2.0;
  p.rockWidth = 1.0;
  rock.yaw = 0.0;
  EXPECT_NEAR(extent(rockFootprint(rock, p)).y(), 2.0, 1e-12);
  rock.size = 3.0;
  EXPECT_NEAR(extent(rockFootprint(rock, p)).x(), 1.5, 1e-12);
}

Field arena15() {
  PolygonWithHoles region;
  region.outer = squareRing(Vec2::Zero(), 15.0);
  return Field::create("arena", region, CollectionZone{});
}

TEST(LayoutGeometry, RocksBecomeHolesAndCubesAreChecked) {
  const LayoutParams p;
  Layout l = parseSdfLayout(kWorld14, "w.world");
  const Field field = withLayoutRocks(arena15(), l, p);
  ASSERT_EQ(field.holes().size(), 2u);
  EXPECT_FALSE(field.contains(Vec2(4.5, 4.0)));
  EXPECT_NEAR(field.area(), 15.0 * 15.0 - 2 * 0.635 * 1.077, 1e-9);
  const std::vector<Vec2> cubes = layoutCubes(l, field, p, 0.05);
  ASSERT_EQ(cubes.size(), 3u);
  EXPECT_EQ(cubes[1], Vec2(-2.0, 1.0));

  Layout outside = l;
  outside.cubes[2].position = Vec2(7.6, 0.0);
  EXPECT_NE(errorOf([&] {
              (void)layoutCubes(outside, field, p, 0.05);
            }).find("w.world: cube at2 at (7.6, 0) is outside the field"),
            std::string::npos);
  Layout inZone = l;
  inZone.cubes[2].position = field.zone().centre + Vec2(0.45, -0.3);
  EXPECT_NE(errorOf([&] {
              (void)layoutCubes(inZone, field, p, 0.05);
            }).find("w.world: cube at2 at (0.45, -0.3) is inside the collection zone"),
            std::string::npos);
  Layout inRock = l;
  inRock.cubes[2].position = Vec2(4.5, 4.3);  // inside the turned rock_barrier
  EXPECT_NE(errorOf([&] {
              (void)layoutCubes(inRock, field, p, 0.05);
            }).find("is inside rock rock_barrier"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { (void)layoutCubes(inRock, p); }).find("inside rock"), std::string::npos);
  Layout twice = l;
  twice.cubes[2].position = twice.cubes[0].position + Vec2(0.004, 0.0);
  EXPECT_NE(errorOf([&] {
              (void)layoutCubes(twice, field, p, 0.05);
            }).find("cubes at0 and at2 are on one spot"),
            std::string::npos);
  // Two cubes side by side in a pile are not one spot.
  Layout pile = l;
  pile.cubes[2].position = pile.cubes[0].position + Vec2(0.05, 0.0);
  EXPECT_EQ(errorOf([&] { (void)layoutCubes(pile, field, p, 0.05); }), "");
  Layout wrongSize = l;
  wrongSize.cubes[0].size = 0.1;
  EXPECT_NE(errorOf([&] { (void)layoutCubes(wrongSize, field, p, 0.05); }).find("cubes.size"),
            std::string::npos);
  // A rock across the wall or in the zone is refused.
  Layout wallRock = l;
  wallRock.rocks[0].position = Vec2(7.3, 0.0);
  EXPECT_NE(errorOf([&] {
              (void)withLayoutRocks(arena15(), wallRock, p);
            }).find("reaches outside the field"),
            std::string::npos);
  Layout zoneRock = l;
  zoneRock.rocks[0].position = Vec2(0.6, 0.0);
  EXPECT_NE(errorOf([&] { (void)withLayoutRocks(arena15(), zoneRock, p); }).find("zone"),
            std::string::npos);
}

class ScenarioLayout : public testing::TempFolderTest {};

TEST_F(ScenarioLayout, TheFilesLayoutPlacesCubesAndRocks) {
  write("round.world", kWorld14);
  const std::string file =
      write("s.yaml", "preset: swarmathon-prelim-rocks\nlayout: round.world\n");
  const Scenario s = loadScenario(file);
  ASSERT_TRUE(s.layout.has_value());
  EXPECT_EQ(s.distribution, "layout");
  EXPECT_EQ(s.layout->cubes.size(), 3u);
  // The layout's two rocks replace the preset's six seeded ones.
  EXPECT_EQ(s.buildField().holes().size(), 2u);
  EXPECT_EQ(s.layoutCubeCentres(s.buildField()).size(), 3u);

  // The footprint is a parameter of the scenario.
  const std::string wide =
      write("wide.yaml", "layout: round.world\nparams:\n  layout:\n    rock_width: 1.0\n");
  const Scenario w = loadScenario(wide);
  EXPECT_EQ(w.layoutParams.rockWidth, 1.0);
  EXPECT_NEAR(w.buildField().area(), 15.0 * 15.0 - 2 * 1.0 * 1.077, 1e-9);

  // --distribution replaces the file's layout; --layout replaces a distribution.
  ScenarioOverrides o;
  o.distribution = "uniform";
  const Scenario generated = resolveScenario(readScenarioSource(file), o);
  EXPECT_FALSE(generated.layout.has_value());
  EXPECT_EQ(generated.buildField().holes().size(), 6u);
  ScenarioOverrides cli;
  cli.layout = (dir_ / "round.world").string();
  const Scenario fromCli = resolveScenario(readScenarioSource("swarmathon-prelim"), cli);
  EXPECT_EQ(fromCli.distribution, "layout");
  ASSERT_TRUE(fromCli.layout.has_value());
  EXPECT_EQ(fromCli.layout->rocks.size(), 2u);
  cli.distribution = "uniform";
  EXPECT_NE(errorOf([&] {
              (void)resolveScenario(readScenarioSource("swarmathon-prelim"), cli);
            }).find("not both"),
            std::string::npos);
}

TEST_F(ScenarioLayout, BadLayoutsAreRefusedWhenTheScenarioResolves) {
  write("round.world", kWorld14);
  EXPECT_NE(
      errorOf([&] {
        (void)loadScenario(write("both.yaml", "layout: round.world\ndistribution: uniform\n"));
      }).find("not both"),
      std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)loadScenario(write("none.yaml", "layout: nowhere.world\n"));
            }).find("nowhere.world"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)loadScenario(write("ext.yaml", "layout: s.yaml\n"));
            }).find(".world, .sdf"),
            std::string::npos);
  // A cube outside the 15 m arena (the 23.1 m rounds' layouts need their arena).
  write("far.csv", "cube,9,0\n");
  EXPECT_NE(errorOf([&] {
              (void)loadScenario(write("far.yaml", "layout: far.csv\n"));
            }).find("outside the field"),
            std::string::npos);
  const std::string big = write("big.yaml", "layout: far.csv\narena:\n  side: 23.1\n");
  EXPECT_EQ(loadScenario(big).layout->cubes.size(), 1u);
}

}  // namespace
}  // namespace swarmplan
