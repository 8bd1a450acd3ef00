// CoveragePicture: the colour scale (unseen cells transparent, more frames never darker on the
// ramp), the caption's fraction, the world box (everything drawn plus the colour bar), PNG and
// SVG files, determinism, a map without a grid, and all-or-nothing writing.
#include "swarmplan/render/CoveragePicture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "TempFolderTest.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/render/NumberText.hpp"

namespace swarmplan {
namespace {

namespace fs = std::filesystem;

std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Field rockyField() {
  return Field::create(
      "unit", PolygonWithHoles{squareRing(Vec2(0, 0), 10.0), {squareRing(Vec2(2.5, 2.5), 1.0)}},
      CollectionZone{});
}

class CoveragePictureTest : public testing::TempFolderTest {
 protected:
  void SetUp() override {
    TempFolderTest::SetUp();
    grid_.emplace(rockyField(), 0.1);
    for (int k = 0; k < 40; ++k) {  // a lawnmower-ish band of footprints, some overlapping
      const Vec2 c(-4.0 + 0.2 * k, -2.0);
      grid_->markSeen(c, c + Vec2(0.6, 0.0), c + Vec2(0.6, 0.8), c + Vec2(0.0, 0.8));
    }
    map_.queueVisited(RoverId{0}, Vec2(-3.0, -1.5));
    map_.queueVisited(RoverId{1}, Vec2(1.0, -1.5));
    map_.queueObstacle(RoverId{1}, Vec2(2.0, 2.0));
    map_.apply();
  }
  std::optional<CoverageGrid> grid_;
  SharedMap map_;
};

TEST(CoveragePictureScale, UnseenIsTransparentAndTheRampRunsFromOneToTheMost) {
  EXPECT_DOUBLE_EQ(CoveragePicture::countColour(0, 50).a, 0.0);
  const Colour one = CoveragePicture::countColour(1, 50);
  const Colour most = CoveragePicture::countColour(50, 50);
  EXPECT_DOUBLE_EQ(one.a, 1.0);
  EXPECT_DOUBLE_EQ(one.r, heatColour(0.0).r);
  EXPECT_DOUBLE_EQ(most.g, heatColour(1.0).g);
  // Brightness (green grows along the ramp) never falls as the count grows.
  double previous = -1.0;
  for (std::uint32_t c = 1; c <= 50; ++c) {
    const double g = CoveragePicture::countColour(c, 50).g;
    EXPECT_GE(g, previous) << c;
    previous = g;
  }
  // Logarithmic: 7 of 50 frames sits near the middle of the ramp, not at a seventh of it.
  EXPECT_NEAR(CoveragePicture::countColour(7, 50).g, heatColour(std::log(7.0) / std::log(50.0)).g,
              1e-12);
}

TEST_F(CoveragePictureTest, CaptionNamesTheFractionTheMapAndTheRun) {
  CoverageScene scene = CoverageScene::ofMap(map_, std::nullopt);
  scene.grid = &*grid_;
  scene.label = "unit label";
  const std::vector<std::string> lines = CoveragePicture().captionLines(scene);
  ASSERT_EQ(lines.size(), 3u);
  const std::string percent = fixedText(100.0 * grid_->fraction(), 1) + "%";
  EXPECT_NE(lines[0].find(percent), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("2 visited, 1 obstacle cells"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2], "unit label");
  // Without a grid there is no coverage line.
  EXPECT_EQ(CoveragePicture().captionLines(CoverageScene::ofMap(map_, std::nullopt)).size(), 1u);
}

TEST_F(CoveragePictureTest, WorldBoxHoldsTheFieldAndLeavesRoomForTheBar) {
  CoverageScene scene = CoverageScene::ofMap(map_, std::nullopt);
  scene.grid = &*grid_;
  const Box2 box = CoveragePicture().worldBox(scene);
  const Box2& field = grid_->field().bounds();
  EXPECT_TRUE(box.contains(field.min));
  EXPECT_TRUE(box.contains(field.max));
  EXPECT_GT(box.max.x() - field.max.x(), 0.1 * field.size().x());  // the colour bar
  // Without a grid there is no bar, and a map alone still has a box.
  const Box2 mapOnly = CoveragePicture().worldBox(CoverageScene::ofMap(map_, std::nullopt));
  EXPECT_TRUE(mapOnly.contains(Vec2(-3.0, -1.5)));
  EXPECT_TRUE(mapOnly.contains(Vec2(2.0, 2.0)));
  EXPECT_THROW((void)CoveragePicture().worldBox(CoverageScene{}), InputError);
}

TEST_F(CoveragePictureTest, WritesPngAndSvgDeterministically) {
  CoverageScene scene = CoverageScene::ofMap(map_, std::nullopt);
  scene.grid = &*grid_;
  scene.label = "unit label";
  const CoveragePicture picture;
  picture.save(scene, (dir_ / "a.png").string());
  picture.save(scene, (dir_ / "b.png").string());
  picture.save(scene, (dir_ / "c.svg").string());
  const std::string a = bytesOf(dir_ / "a.png");
  EXPECT_EQ(a.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(a.size(), 10000u);  // a heat map, not a blank page
  EXPECT_EQ(a, bytesOf(dir_ / "b.png"));
  const std::string svg = bytesOf(dir_ / "c.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<image"), std::string::npos);  // the heat map raster
  // A map alone over a field, and a map alone.
  picture.save(CoverageScene::ofMap(map_, rockyField()), (dir_ / "d.png").string());
  picture.save(CoverageScene::ofMap(map_, std::nullopt), (dir_ / "e.png").string());
  EXPECT_TRUE(fs::exists(dir_ / "d.png"));
  EXPECT_TRUE(fs::exists(dir_ / "e.png"));
}

TEST_F(CoveragePictureTest, BadNamesWriteNothing) {
  CoverageScene scene = CoverageScene::ofMap(map_, std::nullopt);
  scene.grid = &*grid_;
  EXPECT_THROW(CoveragePicture().save(scene, (dir_ / "a.jpg").string()), InputError);
  EXPECT_THROW(CoveragePicture().save(scene, (dir_ / "no" / "a.png").string()), InputError);
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace swarmplan
