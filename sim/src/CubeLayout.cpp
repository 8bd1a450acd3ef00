#include "swarmplan/sim/CubeLayout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"

namespace swarmplan {

namespace {

// Draws per pile before the layout is declared too crowded. A 15 m arena with 256 uniform
// cubes needs a handful per cube; this only stops impossible requests.
constexpr int kAttemptsPerPile = 20000;
// Bins of the placed piles: 1 m cells, or coarser in a field so large that 1 m would make more
// than kMaxPileCells per side. Any size gives the same layout; this only bounds the work of a
// draw (it was every placed pile: 65 million comparisons for 11,378 uniform cubes).
constexpr double kPileCell = 1.0;
constexpr double kMaxPileCells = 256.0;

struct PileShape {
  int rows = 1;
  int cols = 1;
  int count = 1;
};

/// A near-square grid holding n cubes: the factorisation rows x cols with cols the largest
/// divisor up to sqrt(n) (64 -> 8x8, 32 -> 8x4, 16 -> 4x4), unless that is more than twice as
/// long as wide (primes); then a ceil(sqrt(n)) wide grid with a partly filled last row.
PileShape nearSquare(int n) {
  int cols = 1;
  for (int c = 1; c * c <= n; ++c)
    if (n % c == 0) cols = c;
  int rows = n / cols;
  if (rows > 2 * cols) {
    cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    rows = (n + cols - 1) / cols;
  }
  return {rows, cols, n};
}

/// Offsets of a pile's cubes from its centre, row-major from the south-west corner.
std::vector<Vec2> pileOffsets(const PileShape& s, double pitch) {
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(s.count));
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.cols && static_cast<int>(out.size()) < s.count; ++c)
      out.emplace_back((c - 0.5 * (s.cols - 1)) * pitch, (r - 0.5 * (s.rows - 1)) * pitch);
  return out;
}

struct PlacedPile {
  Vec2 centre;
  double radius;  ///< clearance radius covering the pile's extent
};

class PilePlacer {
 public:
  PilePlacer(const Field& field, const CubeLayoutParams& params,
             const std::vector<Pose2>& startPoses, std::uint64_t seed)
      : field_(field), params_(params), starts_(startPoses), seed_(seed) {
    const Box2& b = field.bounds();
    const Vec2 margin(params.placementMargin, params.placementMargin);
    lo_ = b.min + margin;
    hi_ = b.max - margin;
    if (lo_.x() < hi_.x() && lo_.y() < hi_.y()) {
      const Vec2 size = hi_ - lo_;
      cell_ = std::max(kPileCell, std::max(size.x(), size.y()) / kMaxPileCells);
      nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_)));
      ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_)));
      bins_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    }
  }

  void place(const PileShape& shape, int total, CubeLayout& layout) {
    const std::vector<Vec2> offsets = pileOffsets(shape, params_.pilePitch);
    const double extent = 0.5 * params_.pilePitch * std::hypot(shape.cols - 1.0, shape.rows - 1.0);
    const double radius = extent + params_.cubeClearance;
    const std::uint64_t index = layout.piles.size();
    Rng rng(seed_, RngCategory::Layout, index);
    if (lo_.x() < hi_.x() && lo_.y() < hi_.y()) {
      for (int attempt = 0; attempt < kAttemptsPerPile; ++attempt) {
        const Vec2 c(rng.uniform(lo_.x(), hi_.x()), rng.uniform(lo_.y(), hi_.y()));
        if (!clearOfPiles(c, radius) || !cubesFree(c, offsets)) continue;
        bins_[bin(c)].push_back(static_cast<std::uint32_t>(placed_.size()));
        placed_.push_back({c, radius});
        maxRadius_ = std::max(maxRadius_, radius);
        CubePile pile{c, shape.rows, shape.cols, shape.count};
        layout.piles.push_back(pile);
        for (const Vec2& o : offsets) layout.cubes.push_back(c + o);
        return;
      }
    }
    throw InputError("cannot place " + std::to_string(total) + " cubes in field " + field_.name() +
                     ": too crowded (pile " + std::to_string(index + 1) + ", " +
                     std::to_string(shape.rows) + "x" + std::to_string(shape.cols) +
                     ", found no free spot in " + std::to_string(kAttemptsPerPile) + " draws)");
  }

 private:
  /// No placed pile within the sum of the two radii. Only the piles binned within reach of c
  /// (the largest radius placed plus this one, and one more cell) are compared, with the same
  /// test: a pile in a cell outside that range lies more than a cell beyond any clearance.
  bool clearOfPiles(const Vec2& c, double radius) const {
    const double reach = radius + maxRadius_;
    const int x0 = std::max(0, cellX(c.x() - reach) - 1);
    const int x1 = std::min(nx_ - 1, cellX(c.x() + reach) + 1);
    const int y0 = std::max(0, cellY(c.y() - reach) - 1);
    const int y1 = std::min(ny_ - 1, cellY(c.y() + reach) + 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (const std::uint32_t k : bins_[static_cast<std::size_t>(y) * nx_ + x]) {
          const PlacedPile& p = placed_[k];
          if ((p.centre - c).norm() < p.radius + radius) return false;
        }
    return true;
  }

  [[nodiscard]] int cellX(double x) const {
    return static_cast<int>(std::clamp(std::floor((x - lo_.x()) / cell_), 0.0, nx_ - 1.0));
  }
  [[nodiscard]] int cellY(double y) const {
    return static_cast<int>(std::clamp(std::floor((y - lo_.y()) / cell_), 0.0, ny_ - 1.0));
  }
  [[nodiscard]] std::size_t bin(const Vec2& c) const {
    return static_cast<std::size_t>(cellY(c.y())) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(cellX(c.x()));
  }

  /// Every cube of the pile must satisfy the exclusions on its own: free area, wall and rock
  /// gap, outside the zone and its clearance disc, clear of the start poses.
  bool cubesFree(const Vec2& c, const std::vector<Vec2>& offsets) const {
    const CollectionZone& zone = field_.zone();
    const double zoneHalf = 0.5 * zone.side + 0.5 * params_.size;
    const double zoneGap = params_.zoneClearance + params_.cubeClearance;
    const double startGap = params_.roverClearance + params_.cubeClearance;
    for (const Vec2& o : offsets) {
      const Vec2 q = c + o;
      const Vec2 d = q - zone.centre;
      if (d.norm() < zoneGap) return false;
      if (std::abs(d.x()) <= zoneHalf && std::abs(d.y()) <= zoneHalf) return false;
      for (const Pose2& s : starts_)
        if ((s.position - q).norm() < startGap) return false;
      if (!field_.contains(q) || field_.clearance(q) < params_.wallExclusion) return false;
    }
    return true;
  }

  const Field& field_;
  const CubeLayoutParams& params_;
  const std::vector<Pose2>& starts_;
  std::uint64_t seed_;
  Vec2 lo_, hi_;
  std::vector<PlacedPile> placed_;
  // The placed piles' indices binned by centre (cells of cell_ metres over [lo_, hi_]).
  double cell_ = kPileCell;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::uint32_t>> bins_;
  double maxRadius_ = 0.0;
};

std::vector<PileShape> pileShapes(CubeDistribution distribution, const CubeLayoutParams& p) {
  std::vector<PileShape> shapes;
  switch (distribution) {
    case CubeDistribution::Uniform:
      shapes.assign(static_cast<std::size_t>(std::max(0, p.count)), PileShape{});
      break;
    case CubeDistribution::Clustered: {
      if (p.clusters < 1) throw InputError("cubes.clusters must be at least 1");
      const int base = std::max(0, p.count) / p.clusters;
      const int extra = std::max(0, p.count) % p.clusters;
      // Bigger piles (the remainder) first: they are the hardest to fit.
      for (int k = 0; k < p.clusters; ++k) {
        const int n = base + (k < extra ? 1 : 0);
        if (n > 0) shapes.push_back(nearSquare(n));
      }
      break;
    }
    case CubeDistribution::PowerLaw: {
      // The competition's fixed 256: 1 x 64, 4 x 16, 16 x 4, 64 singles, biggest first.
      const struct { int piles, side; } tiers[] = {{1, 8}, {4, 4}, {16, 2}, {64, 1}};
      for (const auto& tier : tiers)
        for (int k = 0; k < tier.piles; ++k)
          shapes.push_back({tier.side, tier.side, tier.side * tier.side});
      break;
    }
  }
  return shapes;
}

}  // namespace

CubeLayout placeCubes(const Field& field, CubeDistribution distribution,
                      const CubeLayoutParams& params, const std::vector<Pose2>& startPoses,
                      std::uint64_t seed) {
  if (!(params.pilePitch > 0.0)) throw InputError("cubes.pile_pitch must be positive");
  const std::vector<PileShape> shapes = pileShapes(distribution, params);
  int total = 0;
  for (const PileShape& s : shapes) total += s.count;

  CubeLayout layout;
  layout.cubes.reserve(static_cast<std::size_t>(total));
  layout.piles.reserve(shapes.size());
  PilePlacer placer(field, params, startPoses, seed);
  for (const PileShape& s : shapes) placer.place(s, total, layout);
  return layout;
}

}  // namespace swarmplan
