// CoverageGrid: which cells are free (outer minus rocks), what markSeen counts (cells whose
// centre is inside the polygon, against a point-in-polygon test for every cell), the fraction,
// and coverage.json round trips and bad files.
#include "swarmplan/maps/CoverageGrid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "TempFolderTest.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/Random.hpp"

namespace swarmplan {
namespace {

Field square(double side, std::vector<Ring> holes = {}) {
  return Field::create("test", PolygonWithHoles{squareRing(Vec2(0, 0), side), std::move(holes)},
                       CollectionZone{});
}

TEST(CoverageGrid, FreeCellsAreTheFreeArea) {
  const CoverageGrid open(square(15.0), 0.1);
  EXPECT_EQ(open.cols(), 150);
  EXPECT_EQ(open.rows(), 150);
  EXPECT_EQ(open.freeCells(), 22500u);
  // A 1 m rock aligned with the cells removes exactly 100 of them.
  const CoverageGrid rocky(square(15.0, {squareRing(Vec2(3.0, 3.0), 1.0)}), 0.1);
  EXPECT_EQ(rocky.freeCells(), 22400u);
  int col = static_cast<int>((3.0 - rocky.origin().x()) / 0.1);
  EXPECT_FALSE(rocky.isFree(col, col));
  EXPECT_TRUE(rocky.isFree(col + 6, col));
  EXPECT_DOUBLE_EQ(rocky.fraction(), 0.0);
}

TEST(CoverageGrid, MarksTheCellsWhoseCentreIsInside) {
  CoverageGrid grid(square(15.0), 0.1);
  grid.markSeen(Ring{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}});
  EXPECT_EQ(grid.seenFreeCells(), 100u);
  EXPECT_DOUBLE_EQ(grid.fraction(), 100.0 / 22500.0);
  EXPECT_EQ(grid.maxCount(), 1u);
  // Seen again: counts grow, the fraction does not.
  grid.markSeen(Vec2(0.0, 0.0), Vec2(0.5, 0.0), Vec2(0.5, 0.5), Vec2(0.0, 0.5));
  EXPECT_EQ(grid.seenFreeCells(), 100u);
  EXPECT_EQ(grid.maxCount(), 2u);
  std::uint64_t total = 0;
  for (std::uint32_t c : grid.counts()) total += c;
  EXPECT_EQ(total, 125u);
}

TEST(CoverageGrid, CountsMatchAPointInPolygonTestOfEveryCell) {
  const Field field = square(6.0, {squareRing(Vec2(1.5, -1.0), 0.8)});
  CoverageGrid grid(field, 0.1);
  std::vector<std::uint32_t> expected(grid.counts().size(), 0);
  Rng rng(17);
  for (int k = 0; k < 60; ++k) {
    // Camera-like trapezoids and random triangles, some reaching past the walls.
    Ring poly;
    const Vec2 c(rng.uniform(-3.5, 3.5), rng.uniform(-3.5, 3.5));
    const int n = k % 2 == 0 ? 3 : 4;
    for (int v = 0; v < n; ++v) {
      const double a = 2.0 * kPi * (v + rng.uniform(0.0, 0.8)) / n;
      const double r = rng.uniform(0.2, 1.5);
      poly.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
    }
    grid.markSeen(poly);
    for (int row = 0; row < grid.rows(); ++row)
      for (int col = 0; col < grid.cols(); ++col)
        if (contains(poly, grid.cellCentre(col, row)))
          ++expected[static_cast<std::size_t>(row * grid.cols() + col)];
  }
  EXPECT_EQ(grid.counts(), expected);
  std::size_t seenFree = 0;
  for (int row = 0; row < grid.rows(); ++row)
    for (int col = 0; col < grid.cols(); ++col) {
      EXPECT_EQ(grid.isFree(col, row), field.contains(grid.cellCentre(col, row)));
      if (grid.isFree(col, row) && grid.count(col, row) > 0) ++seenFree;
    }
  EXPECT_EQ(grid.seenFreeCells(), seenFree);
  EXPECT_GT(grid.fraction(), 0.1);
  EXPECT_LE(grid.fraction(), 1.0);
}

/// The scan-line marking as it was written before it ran two edges and both span ends at a
/// time (SSE2): scalar, one edge and one end after the other. markSeen must give exactly its
/// counts and first sightings, boundary cells included.
struct ScalarScan {
  const CoverageGrid& grid;
  std::vector<std::uint32_t> counts;
  std::size_t seenFree = 0;

  explicit ScalarScan(const CoverageGrid& g) : grid(g), counts(g.counts().size(), 0) {}

  static int ceilSmall(double v) {
    const int i = static_cast<int>(v);
    return i + static_cast<int>(static_cast<double>(i) < v);
  }
  static int floorSmall(double v) {
    const int i = static_cast<int>(v);
    return i - static_cast<int>(static_cast<double>(i) > v);
  }

  void markRow(int row, double x0, double x1) {
    const double inv = 1.0 / grid.resolution();
    const double hi = static_cast<double>(grid.cols());
    const int c0 =
        std::max(0, ceilSmall(std::clamp((x0 - grid.origin().x()) * inv - 0.5, -1.0, hi)));
    const int c1 = std::min(
        grid.cols() - 1, ceilSmall(std::clamp((x1 - grid.origin().x()) * inv - 0.5, -1.0, hi)) - 1);
    for (int col = c0; col <= c1; ++col) {
      std::uint32_t& c = counts[static_cast<std::size_t>(row) * grid.cols() + col];
      if (c == 0 && grid.isFree(col, row)) ++seenFree;
      if (c != std::numeric_limits<std::uint32_t>::max()) ++c;
    }
  }

  void mark(const Ring& p) {
    if (p.size() < 3) return;
    double yLo = p[0].y(), yHi = p[0].y();
    for (const Vec2& q : p) {
      yLo = std::min(yLo, q.y());
      yHi = std::max(yHi, q.y());
    }
    if (!std::isfinite(yLo) || !std::isfinite(yHi)) return;
    for (const Vec2& q : p)
      if (!std::isfinite(q.x())) return;
    struct Edge {
      double ax, ay, by, dxdy;
    };
    std::vector<Edge> edges;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      if (p[j].y() == p[i].y()) continue;
      edges.push_back(
          {p[j].x(), p[j].y(), p[i].y(), (p[i].x() - p[j].x()) / (p[i].y() - p[j].y())});
    }
    const double inv = 1.0 / grid.resolution();
    const double rows = static_cast<double>(grid.rows());
    const int r0 =
        std::max(0, ceilSmall(std::clamp((yLo - grid.origin().y()) * inv - 0.5, -1.0, rows)));
    const int r1 = std::min(
        grid.rows() - 1, floorSmall(std::clamp((yHi - grid.origin().y()) * inv - 0.5, -1.0, rows)));
    for (int row = r0; row <= r1; ++row) {
      const double y = grid.origin().y() + (row + 0.5) * grid.resolution();
      std::vector<double> xs;
      for (const Edge& e : edges)
        if ((e.ay <= y) != (e.by <= y)) xs.push_back(e.ax + (y - e.ay) * e.dxdy);
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) markRow(row, xs[k], xs[k + 1]);
    }
  }
};

TEST(CoverageGrid, MarksExactlyTheCellsOfTheScalarScan) {
  // Footprints of every kind against the scalar scan: camera trapezoids at any heading,
  // corners on cell centres and cell edges (ties on a scan line or a column centre), horizontal
  // and vertical edges, slivers, points and lines, concave and self-crossing quadrilaterals,
  // footprints reaching past the grid or far outside it; with rocks (first sightings of
  // non-free cells do not count) and two resolutions.
  for (const double res : {0.1, 0.25}) {
    CoverageGrid quads(square(6.0, {squareRing(Vec2(1.0, -1.5), 0.9)}), res);
    CoverageGrid rings(quads.field(), res);
    ScalarScan reference(quads), quadReference(quads);
    Rng rng(res == 0.1 ? 29 : 31);
    auto snapped = [&](double v) {
      switch (static_cast<int>(rng.uniform(0.0, 4.0))) {
        case 0:  // a cell centre
          return (std::round(v / res - 0.5) + 0.5) * res;
        case 1:  // a cell edge
          return std::round(v / res) * res;
        default:
          return v;
      }
    };
    for (int k = 0; k < 6000; ++k) {
      Ring q(4);
      const int kind = k % 6;
      const Vec2 c(rng.uniform(-3.6, 3.6), rng.uniform(-3.6, 3.6));
      if (kind == 0 || kind == 1) {  // a camera footprint, corners as CameraModel makes them
        const double yaw = rng.uniform(-kPi, kPi);
        const Vec2 f(std::cos(yaw), std::sin(yaw)), l(-f.y(), f.x());
        const double n = 0.11, fr = rng.uniform(0.3, 1.5), t = 0.56;
        q = {c + n * f + n * t * l, c + n * f - n * t * l, c + fr * f - fr * t * l,
             c + fr * f + fr * t * l};
      } else if (kind == 2) {  // snapped corners: ties everywhere
        for (Vec2& v : q)
          v = Vec2(snapped(c.x() + rng.uniform(-0.8, 0.8)),
                   snapped(c.y() + rng.uniform(-0.8, 0.8)));
      } else if (kind == 3) {  // an axis-aligned box, or a box with one corner dragged
        const double w = rng.uniform(0.0, 1.0), h = rng.uniform(0.0, 1.0);
        q = {c, c + Vec2(w, 0.0), c + Vec2(w, h), c + Vec2(0.0, h)};
        if (rng.bernoulli(0.5)) q[2] += Vec2(rng.uniform(-1.0, 1.0), 0.0);
      } else if (kind == 4) {  // degenerate: a point, a line, a sliver
        const Vec2 d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        const double e = rng.bernoulli(0.5) ? 0.0 : 1e-12;
        q = {c, c + d, c + d + Vec2(e, -e), c + Vec2(0.0, e)};
      } else {  // anything: concave or crossing, sometimes far out
        const double scale = rng.bernoulli(0.1) ? 40.0 : 1.2;
        for (Vec2& v : q) v = c + Vec2(rng.uniform(-scale, scale), rng.uniform(-scale, scale));
      }
      quads.markSeen(q[0], q[1], q[2], q[3]);
      rings.markSeen(q);
      reference.mark(q);
      quadReference.mark(q);
    }
    // Longer rings (markPolygon with more than four edges).
    for (int k = 0; k < 500; ++k) {
      Ring poly;
      const Vec2 c(rng.uniform(-3.6, 3.6), rng.uniform(-3.6, 3.6));
      const int n = 3 + k % 6;
      for (int v = 0; v < n; ++v)
        poly.push_back(
            Vec2(snapped(c.x() + rng.uniform(-1.0, 1.0)), snapped(c.y() + rng.uniform(-1.0, 1.0))));
      rings.markSeen(poly);
      reference.mark(poly);
      if (n == 4) {
        quads.markSeen(poly[0], poly[1], poly[2], poly[3]);
        quadReference.mark(poly);
      }
    }
    EXPECT_EQ(quads.counts(), quadReference.counts) << "resolution " << res;
    EXPECT_EQ(quads.seenFreeCells(), quadReference.seenFree);
    EXPECT_EQ(rings.counts(), reference.counts) << "resolution " << res;
    EXPECT_EQ(rings.seenFreeCells(), reference.seenFree);
    EXPECT_GT(reference.seenFree, 0u);
    EXPECT_GT(quads.maxCount(), 1u);  // the counts differ from cell to cell
    EXPECT_NE(std::count(quads.counts().begin(), quads.counts().end(), quads.maxCount()),
              static_cast<std::ptrdiff_t>(quads.counts().size()));
  }
}

TEST(CoverageGrid, QuadrilateralsMatchTheScalarScan) {
  CoverageGrid grid(square(4.0), 0.1);
  ScalarScan reference(grid);
  Rng rng(5);
  for (int k = 0; k < 3000; ++k) {
    Ring q(4);
    for (Vec2& v : q)
      v = Vec2(std::round(rng.uniform(-2.5, 2.5) * 20.0) / 20.0,
               std::round(rng.uniform(-2.5, 2.5) * 20.0) / 20.0);
    grid.markSeen(q[0], q[1], q[2], q[3]);
    reference.mark(q);
  }
  EXPECT_EQ(grid.counts(), reference.counts);
  EXPECT_EQ(grid.seenFreeCells(), reference.seenFree);
}

TEST(CoverageGrid, SpansAtTheGridsLastCellsStayInTheGrid) {
  // The last row's last cells (where eight cells from a span's start would run past the
  // counts; the sanitizer build checks the memory) and a row-long span.
  CoverageGrid grid(square(4.0), 0.1);  // 40 x 40
  grid.markSeen(Vec2(1.46, 1.92), Vec2(2.0, 1.92), Vec2(2.0, 2.0), Vec2(1.46, 2.0));
  for (int col = 0; col < 40; ++col) EXPECT_EQ(grid.count(col, 39), col >= 35 ? 1u : 0u) << col;
  EXPECT_EQ(grid.seenFreeCells(), 5u);
  grid.markSeen(Vec2(-2.0, 1.9), Vec2(2.0, 1.9), Vec2(2.0, 2.0), Vec2(-2.0, 2.0));
  for (int col = 0; col < 40; ++col) EXPECT_EQ(grid.count(col, 39), col >= 35 ? 2u : 1u) << col;
  EXPECT_EQ(grid.seenFreeCells(), 40u);
}

TEST(CoverageGrid, BandsOfRowsTogetherMarkWhatMarkSeenMarks) {
  // The threads' split (TickPool): every footprint marked band by band, for splits into 1 to
  // 7 bands (one of them a single row, one empty), gives markSeen()'s counts and first
  // sightings; and a band never touches a cell outside its rows. A grid of 37 columns, so that
  // the eight-cell steps of a row's last span would run into the next band's row.
  const Field field = square(3.7, {squareRing(Vec2(1.1, -1.1), 0.5)});
  CoverageGrid whole(field, 0.1);
  ASSERT_EQ(whole.cols(), 37);
  std::vector<std::array<Vec2, 4>> quads;
  Rng rng(41);
  for (int k = 0; k < 400; ++k) {
    const Vec2 c(rng.uniform(-2.2, 2.2), rng.uniform(-2.2, 2.2));
    const double yaw = rng.uniform(-kPi, kPi);
    const Vec2 f(std::cos(yaw), std::sin(yaw)), l(-f.y(), f.x());
    const double fr = rng.uniform(0.3, 3.0);  // some reach across the grid's width
    quads.push_back({c + 0.1 * f + 0.06 * l, c + 0.1 * f - 0.06 * l, c + fr * f - 0.6 * fr * l,
                     c + fr * f + 0.6 * fr * l});
  }
  for (const auto& q : quads) whole.markSeen(q[0], q[1], q[2], q[3]);
  ASSERT_GT(whole.seenFreeCells(), 0u);
  for (int bands = 1; bands <= 7; ++bands) {
    CoverageGrid split(field, 0.1);
    std::vector<int> edges{0};
    for (int b = 1; b < bands; ++b) edges.push_back(b * split.rows() / bands);
    if (bands >= 3) edges[1] = edges[2] - 1;  // a band of one row
    if (bands >= 5) edges[3] = edges[4];      // and an empty one
    edges.push_back(split.rows());
    std::size_t firstSeen = 0;
    for (int b = 0; b < bands; ++b) {
      const std::vector<std::uint32_t> before = split.counts();
      for (const auto& q : quads)
        firstSeen += split.markSeenInRows(q[0], q[1], q[2], q[3], edges[b], edges[b + 1]);
      for (int row = 0; row < split.rows(); ++row) {
        if (row >= edges[b] && row < edges[b + 1]) continue;
        for (int col = 0; col < split.cols(); ++col)
          ASSERT_EQ(split.count(col, row),
                    before[static_cast<std::size_t>(row) * split.cols() + col])
              << "band " << b << " of " << bands << " touched row " << row;
      }
    }
    EXPECT_EQ(split.seenFreeCells(), 0u);  // the bands report, the caller adds
    split.addFirstSeen(firstSeen);
    EXPECT_EQ(split.counts(), whole.counts()) << bands << " bands";
    EXPECT_EQ(split.seenFreeCells(), whole.seenFreeCells()) << bands << " bands";
  }
}

TEST(CoverageGrid, RocksAndThingsOutsideAreSeenButDoNotCount) {
  CoverageGrid grid(square(4.0, {squareRing(Vec2(1.2, 1.2), 1.0)}), 0.1);
  grid.markSeen(Ring{{0.7, 0.7}, {1.7, 0.7}, {1.7, 1.7}, {0.7, 1.7}});  // exactly the rock
  EXPECT_EQ(grid.seenFreeCells(), 0u);
  EXPECT_EQ(grid.maxCount(), 1u);
  grid.markSeen(Ring{{10.0, 10.0}, {11.0, 10.0}, {11.0, 11.0}});  // off the grid: ignored
  EXPECT_EQ(grid.seenFreeCells(), 0u);
  grid.markSeen(Ring{{-5.0, -5.0}, {5.0, -5.0}, {5.0, 5.0}, {-5.0, 5.0}});  // everything
  EXPECT_DOUBLE_EQ(grid.fraction(), 1.0);
}

TEST(CoverageGrid, RejectsImpossibleResolutions) {
  EXPECT_THROW(CoverageGrid(square(15.0), 0.0), InputError);
  EXPECT_THROW(CoverageGrid(square(15.0), -1.0), InputError);
  EXPECT_THROW(CoverageGrid(square(1000.0), 0.001), InputError);  // 1e12 cells
}

class CoverageGridFiles : public testing::TempFolderTest {};

TEST_F(CoverageGridFiles, RoundTripsCountsFieldAndLabel) {
  CoverageGrid grid(square(8.0, {squareRing(Vec2(2.0, 2.0), 1.0)}), 0.2);
  Rng rng(3);
  for (int k = 0; k < 40; ++k) {
    const Vec2 c(rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0));
    grid.markSeen(c, c + Vec2(0.7, 0.1), c + Vec2(0.6, 0.9), c + Vec2(-0.1, 0.5));
  }
  const std::string path = (dir_ / "coverage.json").string();
  grid.save(path, "a label");
  std::string label;
  const CoverageGrid back = CoverageGrid::load(path, &label);
  EXPECT_EQ(label, "a label");
  EXPECT_EQ(back.counts(), grid.counts());
  EXPECT_EQ(back.cols(), grid.cols());
  EXPECT_DOUBLE_EQ(back.resolution(), 0.2);
  EXPECT_DOUBLE_EQ(back.fraction(), grid.fraction());
  EXPECT_DOUBLE_EQ(back.field().area(), grid.field().area());
  EXPECT_EQ(back.field().holes().size(), 1u);
}

TEST_F(CoverageGridFiles, TheRunLengthsAreTheCountsAsJsonWritesThem) {
  // The file is what nlohmann's dump() of the same object gives, the runs included; a label
  // holding the array's own key text stays a label.
  CoverageGrid grid(square(5.0), 0.1);
  Rng rng(8);
  for (int k = 0; k < 30; ++k) {
    const Vec2 c(rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5));
    grid.markSeen(c, c + Vec2(0.5, 0.1), c + Vec2(0.4, 0.7), c + Vec2(-0.1, 0.4));
  }
  const std::string label = "\"counts_rle\":[] and \"counts_rle\":[1,2]";
  const std::string path = (dir_ / "coverage.json").string();
  grid.save(path, label);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("label"), label);
  nlohmann::json runs = nlohmann::json::array();
  const auto& counts = grid.counts();
  for (std::size_t i = 0; i < counts.size();) {
    std::size_t k = i;
    while (k < counts.size() && counts[k] == counts[i]) ++k;
    runs.push_back(counts[i]);
    runs.push_back(k - i);
    i = k;
  }
  EXPECT_GT(runs.size(), 20u);
  EXPECT_EQ(j.at("counts_rle"), runs);
  EXPECT_EQ(text, j.dump() + "\n");  // byte for byte what dump() writes
}

TEST_F(CoverageGridFiles, CountsSaturateAtTheCeilingAfterALoad) {
  // A grid read back with counts one below 2^32 - 1: marks stop at the ceiling, the cells
  // outside the footprint keep theirs, and a first sighting still counts once.
  CoverageGrid grid(square(2.0), 0.5);  // 4 x 4 cells
  const std::string path = (dir_ / "full.json").string();
  grid.save(path);
  nlohmann::json j;
  {
    std::ifstream in(path);
    j = nlohmann::json::parse(in);
  }
  constexpr std::uint32_t kMax = std::numeric_limits<std::uint32_t>::max();
  j["counts_rle"] = {kMax - 1, 15, 0, 1};  // the last cell (north-east) never seen
  {
    std::ofstream out(path);
    out << j.dump();
  }
  CoverageGrid back = CoverageGrid::load(path);
  EXPECT_EQ(back.maxCount(), kMax - 1);
  EXPECT_EQ(back.seenFreeCells(), 15u);
  for (int k = 0; k < 3; ++k)  // the whole grid, three times
    back.markSeen(Vec2(-1.0, -1.0), Vec2(1.0, -1.0), Vec2(1.0, 1.0), Vec2(-1.0, 1.0));
  back.markSeen(Vec2(-1.0, -1.0), Vec2(0.0, -1.0), Vec2(0.0, 0.0), Vec2(-1.0, 0.0));
  EXPECT_EQ(back.count(0, 0), kMax);
  EXPECT_EQ(back.count(2, 2), kMax);
  EXPECT_EQ(back.count(3, 3), 3u);  // from zero: three marks
  EXPECT_EQ(back.seenFreeCells(), 16u);
  EXPECT_DOUBLE_EQ(back.fraction(), 1.0);
}

TEST_F(CoverageGridFiles, BadFilesAreInputErrors) {
  CoverageGrid grid(square(2.0), 0.5);
  grid.markSeen(Ring{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}});
  const std::string goodPath = (dir_ / "good.json").string();
  grid.save(goodPath);
  const nlohmann::json good = nlohmann::json::parse(readTextFile(goodPath));
  auto variant = [&](const std::string& name, auto change) {
    nlohmann::json j = good;
    change(j);
    return write(name, j.dump());
  };
  const std::vector<std::string> bad = {
      write("not-json.json", "{"),
      variant("format.json", [](nlohmann::json& j) { j["format"] = "other"; }),
      variant("version.json", [](nlohmann::json& j) { j["version"] = 99; }),
      variant("no-field.json", [](nlohmann::json& j) { j.erase("field"); }),
      variant("cols.json", [](nlohmann::json& j) { j["cols"] = 3; }),
      variant("resolution.json", [](nlohmann::json& j) { j["resolution"] = 0.0; }),
      variant("short.json",
              [](nlohmann::json& j) {
                j["counts_rle"] = {0, 3};
              }),
      variant("odd.json", [](nlohmann::json& j) { j["counts_rle"] = {0}; }),
      variant("long.json",
              [](nlohmann::json& j) {
                j["counts_rle"] = {0, 17};
              }),
      variant("type.json",
              [](nlohmann::json& j) {
                j["counts_rle"] = {"a", 16};
              }),
  };
  for (const std::string& path : bad) {
    try {
      (void)CoverageGrid::load(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace swarmplan
