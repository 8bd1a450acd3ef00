#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/sim/CubeLayout.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "TempFolderTest.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"

namespace swarmplan {
namespace {

namespace fs = std::filesystem;

/// The repository root (set by tests/CMakeLists.txt).
fs::path sourceRoot() {
  return fs::path(SWARMPLAN_SOURCE_ROOT);
}

class ScenarioFiles : public testing::TempFolderTest {
 protected:
  /// Loads `text` as a scenario file and returns the error message ("" if it loaded).
  std::string errorOf(const std::string& text) {
    const std::string path = write("bad.yaml", text);
    try {
      (void)loadScenario(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST(Scenario, PresetsGiveNameArenaRoversMinutes) {
  const Scenario prelim = loadScenario("swarmathon-prelim");
  EXPECT_EQ(prelim.name, "swarmathon-prelim");
  EXPECT_EQ(prelim.rovers, 3);
  EXPECT_DOUBLE_EQ(prelim.minutes, 30.0);
  EXPECT_DOUBLE_EQ(prelim.arena.side, 15.0);
  EXPECT_FALSE(prelim.customField.has_value());
  const Scenario final_ = loadScenario("swarmathon-final");
  EXPECT_EQ(final_.rovers, 6);
  EXPECT_DOUBLE_EQ(final_.arena.side, 22.0);
  EXPECT_NEAR(final_.buildField().area(), 22.0 * 22.0, 1e-9);
  EXPECT_NO_THROW(final_.validate());
}

TEST(Scenario, UnknownPresetOrMissingFileListsPresets) {
  try {
    (void)loadScenario("swarmathon-semi");
    FAIL() << "no exception";
  } catch (const UnknownNameError& e) {
    EXPECT_NE(std::string(e.what()).find("swarmathon-prelim-rocks"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("swarmathon-semi"), std::string::npos);
  }
}

TEST(Scenario, DescribeBindsWorldArenaRoversMinutes) {
  Scenario s;
  ParameterTable t;
  s.describe(t);
  for (const char* name : {"world.tick", "sonar.noise_sigma", "cubes.count", "arena.side",
                           "arena.rocks", "arena.start.axis_radius", "rovers", "minutes"})
    EXPECT_TRUE(t.has(name)) << name;
  std::set<std::string> names;
  for (const auto& e : t.entries()) EXPECT_TRUE(names.insert(e.name).second) << e.name;
  t.set("rovers", "5");
  t.set("arena.side", "18");
  EXPECT_EQ(s.rovers, 5);
  EXPECT_DOUBLE_EQ(s.arena.side, 18.0);
  EXPECT_THROW(t.set("rovers", "0"), InputError);
  EXPECT_THROW(t.set("minutes", "0"), InputError);
}

TEST(Scenario, BuildFieldKeepsRocksClearOfEveryRover) {
  Scenario s = loadScenario("swarmathon-prelim-rocks");
  s.rovers = 8;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    s.seed = seed;
    const Field f = s.buildField();
    EXPECT_EQ(f.holes().size(), 6u);
    for (const Pose2& p : s.resolvedStartPoses())
      for (const Ring& rock : f.holes())
        EXPECT_GE(distanceToBoundary(rock, p.position), s.arena.rockStartClearance - 1e-9);
  }
  s.seed = 3;
  const Field a = s.buildField();
  const Field b = s.buildField();
  EXPECT_EQ(a.holes()[0], b.holes()[0]);
  s.seed = 4;
  EXPECT_NE(s.buildField().holes()[0], a.holes()[0]);
}

TEST(Scenario, ResolvedStartPosesAreTheRulesUnlessGiven) {
  Scenario s;
  s.rovers = 5;
  const auto poses = s.resolvedStartPoses();
  const auto rules = swarmathonStartPoses(5);
  ASSERT_EQ(poses.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(poses[i].position, rules[i].position);
  s.startPoses = {Pose2{Vec2(2, 2), 0.0}};
  s.rovers = 1;
  ASSERT_EQ(s.resolvedStartPoses().size(), 1u);
  EXPECT_EQ(s.resolvedStartPoses()[0].position, Vec2(2, 2));
}

TEST(Scenario, ValidateRejectsImpossibleValues) {
  auto messageOf = [](const Scenario& s) {
    try {
      s.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Scenario ok;
  EXPECT_EQ(messageOf(ok), "");
  Scenario s = ok;
  s.rovers = 0;
  EXPECT_NE(messageOf(s).find("rovers"), std::string::npos);
  s = ok;
  s.minutes = 0.0;
  EXPECT_NE(messageOf(s).find("minutes"), std::string::npos);
  s = ok;
  s.minutes = std::numeric_limits<double>::infinity();
  EXPECT_NE(messageOf(s).find("minutes"), std::string::npos);
  s = ok;
  s.startPoses = {Pose2{Vec2(2, 2), 0.0}};
  EXPECT_NE(messageOf(s).find("start_poses"), std::string::npos);
  s = ok;
  s.startPoses = {Pose2{Vec2(2, 2), 0.0}, Pose2{Vec2(-2, 2), 0.0}, Pose2{Vec2(20, 0), 0.0}};
  EXPECT_NE(messageOf(s).find("start pose 3"), std::string::npos);
  s = ok;
  s.distribution = "gaussian";
  EXPECT_NE(messageOf(s).find("gaussian"), std::string::npos);
  s = ok;
  s.profile = "loud";
  EXPECT_NE(messageOf(s).find("loud"), std::string::npos);
  // The field frame's origin is the zone's centre: controllers start with home at (0, 0).
  s = ok;
  PolygonWithHoles region;
  region.outer = squareRing(Vec2::Zero(), 15.0);
  s.customField = Field::create("offset", region, CollectionZone{Vec2(2.0, 0.0), 1.0});
  EXPECT_NE(messageOf(s).find("centred at the origin"), std::string::npos);
  s.customField = Field::create("centred", region, CollectionZone{Vec2::Zero(), 1.0});
  EXPECT_EQ(messageOf(s), "");
}

TEST_F(ScenarioFiles, FullFileOverridesEverything) {
  write(
      "field.geojson",
      R"({"type":"Polygon","frame":"local-metres","coordinates":[[[-6,-6],[6,-6],[6,6],[-6,6],[-6,-6]],
      [[3,3],[3,4],[4,4],[4,3],[3,3]]]})");
  const std::string path = write("round.yaml", R"(
preset: swarmathon-final
name: my-round
rovers: 2
minutes: 12.5
seed: 18446744073709551615
strategy: anthill
distribution: clustered
noise: ideal
arena: {side: 16, rocks: 2, start: {axis_radius: 1.4}}
start_poses: [[-1.308, 0, 0], [1.308, 0]]
params:
  sonar: {noise_sigma: 0.01}
  gps.rate: 2
  cubes: {count: 64, clusters: 2}
  world.push_cubes: false
  strategy.step_length: 0.6
  strategy: {turn_sigma: 0.3}
)");
  const Scenario s = loadScenario(path);
  EXPECT_EQ(s.name, "my-round");
  EXPECT_EQ(s.rovers, 2);
  EXPECT_DOUBLE_EQ(s.minutes, 12.5);
  EXPECT_EQ(s.seed, 18446744073709551615ULL);
  EXPECT_EQ(s.strategy, "anthill");
  EXPECT_EQ(s.distribution, "clustered");
  EXPECT_EQ(s.profile, "ideal");
  EXPECT_DOUBLE_EQ(s.arena.side, 16.0);
  EXPECT_EQ(s.arena.rocks, 2);
  EXPECT_DOUBLE_EQ(s.arena.start.axisRadius, 1.4);
  // The profile first, then params: the sonar override wins, the rest stays ideal.
  EXPECT_DOUBLE_EQ(s.world.sonar.noiseSigma, 0.01);
  EXPECT_EQ(s.world.gps.noiseSigma, 0.0);
  EXPECT_EQ(s.world.gripper.successProbability, 1.0);
  EXPECT_DOUBLE_EQ(s.world.gps.rate, 2.0);
  EXPECT_EQ(s.world.cubes.count, 64);
  EXPECT_EQ(s.world.cubes.clusters, 2);
  EXPECT_FALSE(s.world.pushCubes);
  ASSERT_EQ(s.strategyParams.size(), 2u);
  EXPECT_EQ(s.strategyParams[0],
            std::make_pair(std::string("strategy.step_length"), std::string("0.6")));
  EXPECT_EQ(s.strategyParams[1].first, "strategy.turn_sigma");
  ASSERT_EQ(s.startPoses.size(), 2u);
  EXPECT_NEAR(s.startPoses[1].yaw, kPi, 1e-12);  // no yaw given: faces the centre
  const Field field = s.buildField();
  EXPECT_EQ(field.holes().size(), 2u);
  double rockArea = 0.0;
  for (const Ring& h : field.holes()) rockArea += std::abs(signedArea(h));
  EXPECT_NEAR(field.area() + rockArea, 16.0 * 16.0, 1e-9);
}

TEST_F(ScenarioFiles, DefaultsComeFromThePrelimPreset) {
  const Scenario s = loadScenario(write("empty-round.yaml", ""));
  EXPECT_EQ(s.name, "empty-round");
  EXPECT_EQ(s.rovers, 3);
  EXPECT_DOUBLE_EQ(s.arena.side, 15.0);
  EXPECT_EQ(s.distribution, "power-law");
  EXPECT_EQ(s.profile, "swarmathon");
  const WorldParams defaults;
  EXPECT_EQ(s.world.gps.noiseSigma, defaults.gps.noiseSigma);
}

TEST_F(ScenarioFiles, CustomFieldIsRelativeToTheScenario) {
  fs::create_directories(dir_ / "fields");
  write("fields/yard.geojson",
        R"({"type":"Feature","properties":{"name":"yard","frame":"local-metres"},
    "geometry":{"type":"Polygon","coordinates":[[[-5,-5],[5,-5],[5,5],[-5,5],[-5,-5]]]}})");
  const Scenario s = loadScenario(write("r.yaml", "field: {geojson: fields/yard.geojson}\n"));
  ASSERT_TRUE(s.customField.has_value());
  EXPECT_EQ(s.buildField().name(), "yard");
  EXPECT_NEAR(s.buildField().area(), 100.0, 1e-9);
  const Scenario inline_ = loadScenario(
      write("i.yaml", "field: {outer: [[-3,-3],[3,-3],[3,3],[-3,3]], name: box}\nrovers: 4\n"));
  EXPECT_EQ(inline_.buildField().name(), "box");
  EXPECT_NO_THROW(inline_.validate());
}

TEST_F(ScenarioFiles, EveryErrorNamesTheFileAndTheKey) {
  const struct {
    const char* text;
    const char* word;
  } cases[] = {
      {"rovers: [3\n", "malformed YAML"},
      {"- a\n- b\n", "mapping"},
      {"rover: 3\n", "unknown key 'rover'"},
      {"preset: swarmathon-semi\n", "swarmathon-semi"},
      {"rovers: three\n", "rovers"},
      {"rovers: 0\n", "rovers"},
      {"minutes: -1\n", "minutes"},
      {"seed: -4\n", "seed"},
      {"seed: 1.5\n", "seed"},
      {"distribution: gaussian\n", "gaussian"},
      {"noise: loud\n", "loud"},
      {"strategy: [a, b]\n", "strategy"},
      {"arena: {sdie: 12}\n", "arena.sdie"},
      {"arena: {side: -12}\n", "arena.side"},
      {"arena: 12\n", "arena"},
      {"params: {sonar: {noise_sigmaa: 0.1}}\n", "sonar.noise_sigmaa"},
      {"params: {sonar.noise_sigma: [1, 2]}\n", "sonar.noise_sigma"},
      {"params: {gripper.success_probability: 1.5}\n", "gripper.success_probability"},
      {"params: {arena.side: abc}\n", "arena.side"},
      {"params: 3\n", "params"},
      {"field: {outr: [[0,0],[1,0],[1,1]]}\n", "outr"},
      {"field: {geojson: none.geojson}\n", "none.geojson"},
      {"field: [1, 2]\n", "field"},
      {"start_poses: [[0, 0, 0, 0]]\nrovers: 1\n", "start_poses[0]"},
      {"start_poses: [[x, 0]]\nrovers: 1\n", "start_poses[0]"},
      {"start_poses: [[1.5, 0]]\n", "start_poses"},
      {"start_poses: [[-1.3, 0], [1.3, 0], [30, 0]]\n", "start pose 3"},
      {"start_poses: 4\n", "start_poses"},
      {"? [a, b]\n: 1\n", "conversion"},  // a sequence as a key
  };
  const std::string file = (dir_ / "bad.yaml").string();
  for (const auto& c : cases) {
    const std::string msg = errorOf(c.text);
    EXPECT_NE(msg.find(file), std::string::npos) << c.text << "-> " << msg;
    EXPECT_NE(msg.find(c.word), std::string::npos) << c.text << "-> " << msg;
  }
}

TEST_F(ScenarioFiles, UnknownNamesStayTyped) {
  const std::string path = write("u.yaml", "params: {sonar.bogus: 1}\n");
  EXPECT_THROW((void)loadScenario(path), UnknownNameError);
  const std::string d = write("d.yaml", "distribution: gaussian\n");
  EXPECT_THROW((void)loadScenario(d), UnknownNameError);
}

TEST(ScenarioExamples, EveryExampleScenarioLoadsAndValidates) {
  const fs::path examples = sourceRoot() / "examples";
  ASSERT_TRUE(fs::is_directory(examples)) << examples;
  int scenarios = 0, fields = 0;
  for (const auto& entry : fs::directory_iterator(examples)) {
    const fs::path p = entry.path();
    if (p.extension() == ".geojson") {
      EXPECT_NO_THROW((void)readFieldFile(p.string())) << p;
      ++fields;
    } else if (p.extension() == ".yaml") {
      // By convention NAME.field.yaml is a field file, every other .yaml a scenario.
      if (p.stem().extension() == ".field") {
        EXPECT_NO_THROW((void)readFieldFile(p.string())) << p;
        ++fields;
      } else {
        try {
          const Scenario s = loadScenario(p.string());
          s.validate();
          (void)placeCubes(s.buildField(), parseDistribution(s.distribution), s.world.cubes,
                           s.resolvedStartPoses(), s.seed);
        } catch (const InputError& e) {
          ADD_FAILURE() << p << ": " << e.what();
        }
        ++scenarios;
      }
    }
  }
  EXPECT_GE(scenarios, 2);
  EXPECT_GE(fields, 1);
}

TEST(ScenarioDocs, EveryDocumentedParameterExistsAndEveryParameterIsDocumented) {
  const std::string whole = readTextFile((sourceRoot() / "docs" / "SCENARIOS.md").string());
  const std::size_t section = whole.find("\n## Parameters");
  ASSERT_NE(section, std::string::npos);
  const std::string doc = whole.substr(section);
  // The parameter list: table rows that start with a back-quoted name.
  const std::regex row("\\n\\| `([a-z0-9_.]+)` \\|");
  std::set<std::string> documented;
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), row); it != std::sregex_iterator();
       ++it)
    documented.insert((*it)[1].str());
  Scenario s;
  ParameterTable t;
  s.describe(t);
  ASSERT_GT(documented.size(), 40u);
  for (const std::string& name : documented)
    EXPECT_TRUE(t.has(name)) << name << " is documented but not a parameter";
  // A missing parameter's message is the table row to paste into the document.
  auto bound = [](double v) {
    if (std::abs(v) >= 1e299) return std::string();
    std::ostringstream os;
    os << v;
    return os.str();
  };
  for (const auto& e : t.entries()) {
    const bool numeric =
        std::holds_alternative<double*>(e.value) || std::holds_alternative<int*>(e.value);
    const std::string range = numeric ? "[" + bound(e.min) + ", " + bound(e.max) + "]"
                              : std::holds_alternative<bool*>(e.value) ? "true/false"
                                                                       : "";
    EXPECT_TRUE(documented.count(e.name))
        << e.name << " is a parameter but not in docs/SCENARIOS.md; its row:\n| `" << e.name
        << "` | " << e.unit << " | " << t.get(e.name) << " | " << range << " | " << e.help << " |";
  }
}

}  // namespace
}  // namespace swarmplan
