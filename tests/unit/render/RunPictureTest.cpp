// RunPicture: the picture of a round. Checked through the files it writes (PNG header, SVG
// text) and its layout functions: containment of everything drawn, aspect ratio, determinism,
// colours per rover, captions, and all-or-nothing writing.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>  // getpid: one scratch directory per test process

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Field.hpp"
#include "swarmplan/render/Canvas.hpp"
#include "swarmplan/render/RunPicture.hpp"

extern "C" void cairo_debug_reset_static_data(void);

namespace swarmplan {
namespace {

namespace fs = std::filesystem;

// Cairo's toy text API caches fonts in fontconfig, which LeakSanitizer reports at exit (and
// the sanitizer pass treats as a failure). Release both caches once all tests have run.
// FcFini is looked up at run time: fontconfig is only linked indirectly, through cairo.
class FontCacheCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    cairo_debug_reset_static_data();
    if (auto* fcFini = reinterpret_cast<void (*)()>(dlsym(RTLD_DEFAULT, "FcFini"))) fcFini();
  }
};
[[maybe_unused]] ::testing::Environment* const kFontCacheCleanup =
    ::testing::AddGlobalTestEnvironment(new FontCacheCleanup);

class RunPictureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        fs::temp_directory_path() / ("swarmplan-RunPictureTest-" + std::string(info->name()) + "-" +
                                     std::to_string(static_cast<unsigned long>(::getpid())));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t bigEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// PNG: 8-byte signature, then the IHDR chunk whose data starts with width and height.
struct PngSize {
  std::uint32_t width = 0, height = 0;
};
PngSize pngSize(const std::string& bytes) {
  EXPECT_GE(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  return {bigEndian32(bytes, 16), bigEndian32(bytes, 20)};
}

Field rectangleField(double width, double height) {
  PolygonWithHoles region;
  region.outer = {{-width / 2, -height / 2},
                  {width / 2, -height / 2},
                  {width / 2, height / 2},
                  {-width / 2, height / 2}};
  // One rock, so that holes are drawn too.
  region.holes.push_back(regularPolygon(Vec2(width / 4, height / 4), 0.2, 12));
  return Field::create("test", region, CollectionZone{});
}

// A small synthetic round: rovers walking straight out from home, cubes on a grid, a few
// collected in the zone and one carried.
RunResult syntheticRun(int rovers, double side = 10.0) {
  RunResult run;
  run.scenario = "unit-scenario";
  run.strategy = "unit-strategy";
  run.distribution = "clustered";
  run.noise = "ideal";
  run.rovers = rovers;
  run.seed = 4242;
  run.simSeconds = 600;
  run.field = rectangleField(side, side);
  for (int i = 0; i < 20; ++i) {
    const Vec2 p(-3.0 + 0.3 * i, -3.0);
    run.initialCubes.push_back(p);
    CubeTruth c;
    c.position = p;
    if (i < 3) {
      c.state = CubeState::Collected;
      c.position = Vec2(-0.3 + 0.3 * i, 0.0);
    }
    run.finalCubes.push_back(c);
  }
  run.finalCubes.back().state = CubeState::Carried;
  run.finalCubes.back().carrier = 0;
  run.cubesTotal = 20;
  run.collected = 3;
  run.contacts.wall = 5;
  run.contacts.rover = 6;
  run.contacts.rock = 7;
  for (int r = 0; r < rovers; ++r) {
    std::vector<Vec2> track;
    const double a = 2 * kPi * r / rovers;
    for (int k = 0; k < 30; ++k) track.emplace_back(0.1 * k * std::cos(a), 0.1 * k * std::sin(a));
    run.tracks.push_back(track);
  }
  return run;
}

TEST_F(RunPictureTest, PngHasTheRequestedWidthAndATallerHeightForTheLegend) {
  RunPictureOptions options;
  options.widthPx = 640;
  RunPicture(options).save(syntheticRun(3), path("run.png"));
  const PngSize size = pngSize(readBytes(path("run.png")));
  EXPECT_EQ(size.width, 640u);
  // A square world fills the width; the caption strip comes on top of that.
  EXPECT_GT(size.height, size.width);
  EXPECT_LT(size.height, 2 * size.width);
}

TEST_F(RunPictureTest, HeightFollowsTheFieldsAspectRatio) {
  RunResult square = syntheticRun(2);
  RunResult wide = syntheticRun(2);
  wide.field = rectangleField(20.0, 8.0);
  const RunPicture picture;
  picture.save(square, path("square.png"));
  picture.save(wide, path("wide.png"));
  const PngSize s = pngSize(readBytes(path("square.png")));
  const PngSize w = pngSize(readBytes(path("wide.png")));
  EXPECT_EQ(s.width, w.width);
  // 20 x 8 m is much flatter than 10 x 10 m: at least 300 px less map height at 1000 px.
  EXPECT_LT(w.height + 300, s.height);
}

TEST_F(RunPictureTest, WorldBoxContainsFieldTracksCubesAndStartPoses) {
  RunResult run = syntheticRun(4);
  // A track point and a cube outside the field must still be inside the picture.
  run.tracks[1].push_back(Vec2(9.0, -7.5));
  run.finalCubes.push_back({Vec2(-8.0, 6.0), CubeState::Field, -1});
  RunPictureOptions options;
  options.startPoses = {{Vec2(1.3, 0.0), kPi}, {Vec2(-1.3, 0.0), 0.0}};
  const Box2 box = RunPicture(options).worldBox(run);
  EXPECT_TRUE(box.contains(run.field->bounds().min));
  EXPECT_TRUE(box.contains(run.field->bounds().max));
  for (const auto& track : run.tracks)
    for (const Vec2& p : track) EXPECT_TRUE(box.contains(p)) << p.transpose();
  for (const CubeTruth& c : run.finalCubes) EXPECT_TRUE(box.contains(c.position));
  for (const Vec2& c : run.initialCubes) EXPECT_TRUE(box.contains(c));
  for (const Pose2& s : options.startPoses) EXPECT_TRUE(box.contains(s.position));
  // ... with a margin, so that nothing sits on the picture's edge.
  EXPECT_LT(box.min.x(), -8.0);
  EXPECT_GT(box.max.x(), 9.0);
}

TEST_F(RunPictureTest, WorldBoxWithoutAFieldStillCoversTheTracks) {
  RunResult run = syntheticRun(3);
  run.field.reset();
  const Box2 box = RunPicture().worldBox(run);
  for (const auto& track : run.tracks)
    for (const Vec2& p : track) EXPECT_TRUE(box.contains(p));
  RunPicture().save(run, path("nofield.png"));
  EXPECT_EQ(pngSize(readBytes(path("nofield.png"))).width, 1000u);
}

TEST_F(RunPictureTest, NothingToDrawIsAnInputError) {
  RunResult empty;
  EXPECT_THROW((void)RunPicture().worldBox(empty), InputError);
  EXPECT_THROW(RunPicture().save(empty, path("empty.png")), InputError);
  EXPECT_FALSE(fs::exists(path("empty.png")));
}

TEST_F(RunPictureTest, SameRunGivesIdenticalBytesAndAnotherRunDifferentOnes) {
  const RunResult run = syntheticRun(3);
  RunPicture().save(run, path("a.png"));
  RunPicture().save(run, path("b.png"));
  EXPECT_EQ(readBytes(path("a.png")), readBytes(path("b.png")));
  RunResult moved = run;
  moved.tracks[2].push_back(Vec2(3.0, 3.0));
  RunPicture().save(moved, path("c.png"));
  EXPECT_NE(readBytes(path("a.png")), readBytes(path("c.png")));
}

// Cairo's SVG writes colours as rgb(R%,G%,B%); collect the stroke colours of the drawing.
// (A plain search rather than std::regex, which trips GCC 12's -Wmaybe-uninitialized.)
std::set<std::string> strokeColours(const std::string& svg) {
  std::set<std::string> out;
  const std::string key = "stroke:rgb(";
  for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    const std::size_t end = svg.find(')', at);
    if (end == std::string::npos) break;
    out.insert(svg.substr(at + 7, end - at - 6));
  }
  return out;
}

TEST_F(RunPictureTest, SvgDrawsEveryRoversTrackInItsOwnColour) {
  const RunPicture picture;
  picture.save(syntheticRun(1), path("one.svg"));
  picture.save(syntheticRun(6), path("six.svg"));
  const std::string one = readBytes(path("one.svg"));
  const std::string six = readBytes(path("six.svg"));
  ASSERT_NE(one.find("<svg"), std::string::npos);
  ASSERT_NE(six.find("<svg"), std::string::npos);
  // Five more rovers: five more distinct stroke colours (tracks and start arrows).
  EXPECT_EQ(strokeColours(six).size(), strokeColours(one).size() + 5);
}

double colourDistance(const Colour& a, const Colour& b) {
  return std::sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) +
                   (a.b - b.b) * (a.b - b.b));
}

TEST_F(RunPictureTest, LegendColoursOfRoversAreNotMistakenForCubesRocksOrTheZone) {
  const std::vector<std::pair<std::string, Colour>> legend = RunPicture().legend(syntheticRun(12));
  ASSERT_EQ(legend.size(), 4u + 12u);
  EXPECT_EQ(legend[0].first, "cube in field");
  EXPECT_EQ(legend[1].first, "cube collected");
  EXPECT_EQ(legend[2].first, "rock");
  EXPECT_EQ(legend[3].first, "collection zone");
  // Every rover named in the legend is clearly apart from the fixed colours (RGB distance;
  // rover 2's green used to sit 0.08 from the collected cubes' green), and from each other.
  for (std::size_t r = 4; r < legend.size(); ++r) {
    EXPECT_EQ(legend[r].first, "rover " + std::to_string(r - 4));
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_GT(colourDistance(legend[r].second, legend[k].second), 0.2)
          << legend[r].first << " vs " << legend[k].first;
    for (std::size_t q = 4; q < r; ++q)
      EXPECT_GT(colourDistance(legend[r].second, legend[q].second), 0.1)
          << legend[r].first << " vs " << legend[q].first;
  }
}

TEST_F(RunPictureTest, CaptionNamesTheRunAndItsScore) {
  const RunResult run = syntheticRun(2);
  std::string all;
  for (const std::string& line : RunPicture().captionLines(run)) all += line + "\n";
  for (const char* word : {"unit-scenario", "unit-strategy", "clustered", "4242", "3/20", "wall 5",
                           "rover 6", "rock 7"})
    EXPECT_NE(all.find(word), std::string::npos) << word << " missing from: " << all;
}

TEST_F(RunPictureTest, CaptionShowsWhereTheSwarmsTimeWentLargestShareFirst) {
  RunResult run = syntheticRun(2);
  EXPECT_EQ(RunPicture().captionLines(run).size(), 2u);  // no time use recorded: no line
  run.roverStats.resize(2);
  run.roverStats[0].stateTime = {{"search", 30.0, 2}, {"return", 10.0, 1}};
  run.roverStats[1].stateTime = {{"return", 50.0, 1}, {"avoid", 10.0, 4}};
  const std::vector<std::string> lines = RunPicture().captionLines(run);
  ASSERT_EQ(lines.size(), 3u);
  // The swarm's 100 s: return 60, search 30, avoid 10.
  EXPECT_EQ(lines[2], "time use: return 60 %, search 30 %, avoid 10 %");
}

TEST_F(RunPictureTest, ManyRoversAreSummarisedInTheLegendAndStillDrawn) {
  RunPictureOptions options;
  options.maxLegendRovers = 4;
  RunPicture(options).save(syntheticRun(40), path("many.png"));
  RunPicture().save(syntheticRun(40), path("many-full.png"));
  const PngSize capped = pngSize(readBytes(path("many.png")));
  const PngSize full = pngSize(readBytes(path("many-full.png")));
  // Fewer legend rows when rovers are summarised; the map itself is the same size.
  EXPECT_EQ(capped.width, full.width);
  EXPECT_LT(capped.height, full.height);
}

TEST_F(RunPictureTest, BadExtensionOrUnwritablePlaceThrowsAndLeavesNothing) {
  const RunResult run = syntheticRun(2);
  EXPECT_THROW(RunPicture().save(run, path("run.jpg")), InputError);
  EXPECT_THROW(RunPicture().save(run, path("missing-dir/run.png")), InputError);
  EXPECT_THROW(RunPicture().save(run, path("missing-dir/run.svg")), InputError);
  EXPECT_TRUE(fs::is_empty(dir_)) << "a partial or temporary file was left";
}

}  // namespace
}  // namespace swarmplan
