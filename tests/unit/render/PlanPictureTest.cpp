// PlanPicture: PNG and SVG by extension, the field's aspect kept, every rover's colour used,
// paths drawn on request, the caption carrying the certificate, and nothing left behind on error.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/render/Canvas.hpp"
#include "swarmplan/render/PlanPicture.hpp"

namespace swarmplan::test {
namespace {

namespace fs = std::filesystem;

// A width x height field split into `n` vertical strips, one lawnmower-ish path each; rover
// i gets strip n-1-i so that part and rover order differ.
Plan stripPlan(double width, double height, int n) {
  Plan plan;
  plan.fieldName = "strips";
  plan.fieldRegion.outer = {{-width / 2, -height / 2},
                            {width / 2, -height / 2},
                            {width / 2, height / 2},
                            {-width / 2, height / 2}};
  plan.zone = CollectionZone{{0, 0}, 1.0};
  plan.partition.method = PartitionMethod::Strips;
  plan.partition.certificate = {true, 1e-15, 0.5, 3.25, true, true};
  const double w = width / n;
  for (int i = 0; i < n; ++i) {
    const double x0 = -width / 2 + i * w;
    Part part;
    part.index = i;
    part.rover = n - 1 - i;
    part.pieces = {
        {{{x0, -height / 2}, {x0 + w, -height / 2}, {x0 + w, height / 2}, {x0, height / 2}}, {}}};
    part.area = w * height;
    plan.partition.parts.push_back(part);
    CoveragePath path;
    path.waypoints = {{x0 + 0.3, -height / 2 + 0.3},
                      {x0 + 0.3, height / 2 - 0.3},
                      {x0 + w - 0.3, height / 2 - 0.3},
                      {x0 + w - 0.3, -height / 2 + 0.3}};
    path.certificate.coveredFraction = 0.9 + 0.01 * i;
    plan.paths.push_back(path);
  }
  for (int r = 0; r < n; ++r)
    plan.routes.push_back({r, n - 1 - r, plan.paths[n - 1 - r].waypoints});
  return plan;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t bigEndian32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

// cairo's SVG spelling of a colour: per cent with at most two decimals, trailing zeros dropped,
// e.g. rgb(100%,49.8%,5.5%).
std::string svgColour(const Colour& c) {
  auto percent = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", 100.0 * v);
    std::string s = buf;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s + "%";
  };
  return "rgb(" + percent(c.r) + "," + percent(c.g) + "," + percent(c.b) + ")";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class PlanPictureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarmplan-planpicture-" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  [[nodiscard]] std::size_t filesInDir() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

TEST_F(PlanPictureTest, PngHasTheRequestedWidthAndKeepsTheFieldsAspect) {
  PlanPictureOptions options;
  options.widthPx = 640;
  const fs::path wide = dir_ / "wide.png";
  const fs::path tall = dir_ / "tall.png";
  savePlanPicture(stripPlan(16, 8, 3), wide.string(), options);
  savePlanPicture(stripPlan(8, 16, 3), tall.string(), options);
  const std::string a = slurp(wide);
  const std::string b = slurp(tall);
  ASSERT_GT(a.size(), 24u);
  ASSERT_GT(b.size(), 24u);
  EXPECT_EQ(a.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bigEndian32(a, 16), 640u);
  EXPECT_EQ(bigEndian32(b, 16), 640u);
  const std::uint32_t wideHeight = bigEndian32(a, 20);
  const std::uint32_t tallHeight = bigEndian32(b, 20);
  // Same legend under both, so the map areas differ by the aspect: ~300 px vs ~1200 px.
  EXPECT_GT(tallHeight, wideHeight + 600u);
  EXPECT_EQ(filesInDir(), 2u) << "no temporaries left";
}

TEST_F(PlanPictureTest, SvgUsesADistinctColourPerRover) {
  const int n = 5;
  const fs::path svg = dir_ / "plan.svg";
  savePlanPicture(stripPlan(15, 15, n), svg.string());
  const std::string text = slurp(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  for (int r = 0; r < n; ++r)
    EXPECT_NE(text.find(svgColour(distinctColour(r))), std::string::npos) << "rover " << r;
  // A colour for a rover that is not in the plan does not appear.
  EXPECT_EQ(text.find(svgColour(distinctColour(n + 1))), std::string::npos);
}

TEST_F(PlanPictureTest, PathsAndStartsAddStrokes) {
  const Plan plan = stripPlan(15, 15, 3);
  PlanPictureOptions bare;
  bare.drawPaths = false;
  bare.labelParts = false;
  PlanPictureOptions full;
  full.labelParts = false;
  full.starts = {{{-1.3, 0}, 0.0}, {{1.3, 0}, kPi}, {{0, 1.3}, -kPi / 2}};
  savePlanPicture(plan, (dir_ / "bare.svg").string(), bare);
  savePlanPicture(plan, (dir_ / "full.svg").string(), full);
  const std::size_t barePaths = count(slurp(dir_ / "bare.svg"), "<path");
  const std::size_t fullPaths = count(slurp(dir_ / "full.svg"), "<path");
  // At least one polyline and one start dot per path and per rover.
  EXPECT_GE(fullPaths, barePaths + 2 * plan.paths.size() + 2 * full.starts.size());
}

TEST_F(PlanPictureTest, CaptionCarriesMethodRoversAndCertificate) {
  const std::vector<std::string> lines = planPictureCaption(stripPlan(15, 15, 4));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("strips"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("N = 4"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("area 0.50 %"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("work 3.25 %"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("1e-15"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("min 90.0 %"), std::string::npos) << lines[1];  // least covered part
}

TEST_F(PlanPictureTest, BadNamesAndPlacesThrowAndLeaveNothing) {
  const Plan plan = stripPlan(15, 15, 2);
  EXPECT_THROW(savePlanPicture(plan, (dir_ / "plan.jpg").string()), InputError);
  EXPECT_THROW(savePlanPicture(plan, (dir_ / "plan").string()), InputError);
  EXPECT_THROW(savePlanPicture(plan, (dir_ / "missing" / "plan.png").string()), InputError);
  EXPECT_THROW(savePlanPicture(plan, (dir_ / "missing" / "plan.svg").string()), InputError);
  PlanPictureOptions tiny;
  tiny.widthPx = 10;
  EXPECT_THROW(savePlanPicture(plan, (dir_ / "tiny.png").string(), tiny), InputError);
  EXPECT_EQ(filesInDir(), 0u);
}

}  // namespace
}  // namespace swarmplan::test
