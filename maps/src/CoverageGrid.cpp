#include "swarmplan/maps/CoverageGrid.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/WorkLimits.hpp"

namespace swarmplan {

namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "swarmplan-coverage";
constexpr int kVersion = 1;

/// Appends the x of every crossing of the ring's edges with the line y (half-open in y, so a
/// vertex on the line is counted once and the even-odd rule holds).
void rowCrossings(const Vec2* p, std::size_t n, double y, std::vector<double>& out) {
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = p[j];
    const Vec2& b = p[i];
    if ((a.y() <= y) == (b.y() <= y)) continue;
    out.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
  }
}

}  // namespace

CoverageGrid::CoverageGrid(const Field& field, double resolution)
    : field_(field), resolution_(resolution) {
  if (!(resolution >= 0.001 && resolution <= 100.0))
    throw InputError("coverage.resolution: must be in [0.001, 100] m, got " +
                     formatNumber(resolution));
  const Box2& b = field_.bounds();
  origin_ = b.min;
  const Vec2 size = b.size();
  const double cols = std::max(1.0, std::ceil(size.x() / resolution - 1e-9));
  const double rows = std::max(1.0, std::ceil(size.y() / resolution - 1e-9));
  if (cols * rows > limits::kMaxCoverageCells)
    throw InputError("coverage.resolution: " + formatNumber(resolution) + " m gives " +
                     formatNumber(cols * rows) + " cells over the field (at most " +
                     formatNumber(limits::kMaxCoverageCells) + ")");
  cols_ = static_cast<int>(cols);
  rows_ = static_cast<int>(rows);
  const std::size_t cells = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
  counts_.assign(cells, 0);
  inverse_ = 1.0 / resolution_;
  wordsPerRow_ = (static_cast<std::size_t>(cols_) + 63) / 64;
  freeBits_.assign(wordsPerRow_ * static_cast<std::size_t>(rows_), 0);
  // Free cells by scan lines over every ring (even-odd: outer minus holes).
  std::vector<double> xs;
  for (int row = 0; row < rows_; ++row) {
    const double y = origin_.y() + (row + 0.5) * resolution_;
    xs.clear();
    rowCrossings(field_.outer().data(), field_.outer().size(), y, xs);
    for (const Ring& hole : field_.holes()) rowCrossings(hole.data(), hole.size(), y, xs);
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int c0 =
          std::max(0, static_cast<int>(std::ceil((xs[k] - origin_.x()) / resolution_ - 0.5)));
      const int c1 =
          std::min(cols_ - 1,
                   static_cast<int>(std::ceil((xs[k + 1] - origin_.x()) / resolution_ - 0.5)) - 1);
      std::uint64_t* words = freeBits_.data() + static_cast<std::size_t>(row) * wordsPerRow_;
      for (int col = c0; col <= c1; ++col) words[col >> 6] |= std::uint64_t{1} << (col & 63);
    }
  }
  freeCells_ = 0;
  for (const std::uint64_t w : freeBits_) freeCells_ += static_cast<std::size_t>(std::popcount(w));
}

namespace {
/// Grids of more cells than this (512 KiB of counts) prefetch a footprint's rows.
constexpr std::size_t kPrefetchCells = std::size_t{1} << 17;
/// ceil(v) for v already clamped to a small range: std::ceil is a library call without SSE4.1,
/// and a footprint needs a few dozen of them.
inline int ceilSmall(double v) {
  const int i = static_cast<int>(v);
  return i + static_cast<int>(static_cast<double>(i) < v);
}
inline int floorSmall(double v) {
  const int i = static_cast<int>(v);
  return i - static_cast<int>(static_cast<double>(i) > v);
}
/// std::sort of up to 16 doubles is libstdc++'s insertion sort; this is that sort, step by
/// step (so the same order even for NaN), without the bounds warnings it raises on a
/// fixed-size array.
inline void sortSmall(double* v, std::size_t n) {
  for (std::size_t i = 1; i < n; ++i) {
    const double x = v[i];
    if (x < v[0]) {
      for (std::size_t k = i; k > 0; --k) v[k] = v[k - 1];
      v[0] = x;
      continue;
    }
    std::size_t at = i;
    for (; x < v[at - 1]; --at) v[at] = v[at - 1];
    v[at] = x;
  }
}
}  // namespace

namespace {
/// Marks the columns of one scan line: the grid's row geometry in locals (and, with SSE2, in
/// registers), set up once per polygon.
struct RowMarker {
  std::uint32_t* counts;
  std::size_t cellCount;  ///< counts it may touch: the rows before rowCount (a band's end)
  const std::uint64_t* freeBits;
  std::size_t cols, wordsPerRow;
  int lastCol;
  std::size_t firstSeen = 0;  ///< free cells seen for the first time, for the grid's share
#if defined(__SSE2__)
  __m128d originX, inv, half, lo, hi;
  RowMarker(std::uint32_t* c, const std::uint64_t* f, int columns, std::size_t rowCount,
            std::size_t words, double ox, double inverse)
      : counts(c),
        cellCount(static_cast<std::size_t>(columns) * rowCount),
        freeBits(f),
        cols(static_cast<std::size_t>(columns)),
        wordsPerRow(words),
        lastCol(columns - 1),
        originX(_mm_set1_pd(ox)),
        inv(_mm_set1_pd(inverse)),
        half(_mm_set1_pd(0.5)),
        lo(_mm_set1_pd(-1.0)),
        hi(_mm_set1_pd(static_cast<double>(columns))) {}
#else
  double originX, inv, hi;
  RowMarker(std::uint32_t* c, const std::uint64_t* f, int columns, std::size_t rowCount,
            std::size_t words, double ox, double inverse)
      : counts(c),
        cellCount(static_cast<std::size_t>(columns) * rowCount),
        freeBits(f),
        cols(static_cast<std::size_t>(columns)),
        wordsPerRow(words),
        lastCol(columns - 1),
        originX(ox),
        inv(inverse),
        hi(static_cast<double>(columns)) {}
#endif

  /// Adds one to the cells of `row` whose centre x = origin + (col + 0.5) res lies in
  /// [x0, x1) (clamped to the grid).
  [[gnu::always_inline]] void mark(int row, double x0, double x1) {
#if defined(__SSE2__)
    // Both ends at once: per lane the same subtraction, product and subtraction as
    // ceilSmall(std::clamp((x - origin) * inv - 0.5, -1, cols)), the clamp as max then min
    // (the same value for any number; a NaN end clamps to -1, an empty span), and ceilSmall's
    // truncation and correction: the same columns.
    const __m128d v = _mm_sub_pd(_mm_mul_pd(_mm_sub_pd(_mm_set_pd(x1, x0), originX), inv), half);
    const __m128d clamped = _mm_min_pd(_mm_max_pd(v, lo), hi);
    const __m128i truncated = _mm_cvttpd_epi32(clamped);
    const __m128i below =  // -1 in the lanes whose truncation lies below the value
        _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmplt_pd(_mm_cvtepi32_pd(truncated), clamped)),
                          _MM_SHUFFLE(3, 3, 2, 0));
    const __m128i ceiled = _mm_sub_epi32(truncated, below);
    const int c0 = std::max(0, _mm_cvtsi128_si32(ceiled));
    const int c1 = std::min(lastCol, _mm_cvtsi128_si32(_mm_shuffle_epi32(ceiled, 1)) - 1);
#else
    const int c0 = std::max(0, ceilSmall(std::clamp((x0 - originX) * inv - 0.5, -1.0, hi)));
    const int c1 =
        std::min(lastCol, ceilSmall(std::clamp((x1 - originX) * inv - 0.5, -1.0, hi)) - 1);
#endif
    std::uint32_t* __restrict count = counts + static_cast<std::size_t>(row) * cols;
    const std::uint64_t* __restrict isFree = freeBits + static_cast<std::size_t>(row) * wordsPerRow;
    // A free cell seen for the first time adds to the seen share; counts saturate. Consecutive
    // frames of a rover overlap by most of their cells, so a first sighting is the rare branch.
    std::size_t seen = 0;
    int col = c0;
#if defined(__SSE2__)
    // Eight cells at a time, without a branch per cell: each lane of the span gets +1 unless it
    // holds 2^32 - 1, and a lane holding 0 is a first sighting; lanes past the span are written
    // back as they were (nothing else writes those cells meanwhile). The eight cells from col must
    // lie in the marker's rows (they may run into the next row); else the cell loop below.
    const __m128i lanes0 = _mm_set_epi32(3, 2, 1, 0), lanes1 = _mm_set_epi32(7, 6, 5, 4);
    const __m128i full = _mm_set1_epi32(-1), zero = _mm_setzero_si128();
    const std::size_t room = cellCount - static_cast<std::size_t>(row) * cols;  // cells from count
    while (col <= c1 && static_cast<std::size_t>(col) + 8 <= room) {
      const __m128i reach = _mm_set1_epi32(c1 - col + 1);  // lane k is in the span if k < reach
      const __m128i in0 = _mm_cmpgt_epi32(reach, lanes0), in1 = _mm_cmpgt_epi32(reach, lanes1);
      __m128i* at = reinterpret_cast<__m128i*>(count + col);
      __m128i v0 = _mm_loadu_si128(at), v1 = _mm_loadu_si128(at + 1);
      const int zeros =
          _mm_movemask_ps(_mm_castsi128_ps(_mm_and_si128(_mm_cmpeq_epi32(v0, zero), in0))) |
          (_mm_movemask_ps(_mm_castsi128_ps(_mm_and_si128(_mm_cmpeq_epi32(v1, zero), in1))) << 4);
      if (zeros != 0) [[unlikely]] {
        for (int k = 0; k < 8; ++k)
          if ((zeros >> k) & 1) {
            const int c = col + k;
            seen += static_cast<std::size_t>((isFree[c >> 6] >> (c & 63)) & 1U);
          }
      }
      // Subtracting -1 adds one: -1 in the span's lanes that are not at the ceiling.
      v0 = _mm_sub_epi32(v0, _mm_andnot_si128(_mm_cmpeq_epi32(v0, full), in0));
      v1 = _mm_sub_epi32(v1, _mm_andnot_si128(_mm_cmpeq_epi32(v1, full), in1));
      _mm_storeu_si128(at, v0);
      _mm_storeu_si128(at + 1, v1);
      col += 8;
    }
#endif
    for (; col <= c1; ++col) {
      const std::uint32_t c = count[col];
      if (c == 0) [[unlikely]]
        seen += static_cast<std::size_t>((isFree[col >> 6] >> (col & 63)) & 1U);
      count[col] = c + static_cast<std::uint32_t>(c != std::numeric_limits<std::uint32_t>::max());
    }
    firstSeen += seen;
  }
};
}  // namespace

void CoverageGrid::markPolygon(const Vec2* p, std::size_t n) {
  if (n < 3) return;
  double yLo = p[0].y(), yHi = p[0].y();
  for (std::size_t i = 1; i < n; ++i) {
    yLo = std::min(yLo, p[i].y());
    yHi = std::max(yHi, p[i].y());
  }
  if (!std::isfinite(yLo) || !std::isfinite(yHi)) return;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(p[i].x())) return;
  // Each edge's slope once (not once per row): x(y) = a.x + (y - a.y) * dxdy.
  edges_.clear();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = p[j];
    const Vec2& b = p[i];
    if (a.y() == b.y()) continue;  // horizontal: never crossed under the half-open rule
    edges_.push_back({a.x(), a.y(), b.y(), (b.x() - a.x()) / (b.y() - a.y())});
  }
  // Rows whose centre y lies in [yLo, yHi].
  const double inv = inverse_;
  const double rows = static_cast<double>(rows_);
  const int r0 = std::max(0, ceilSmall(std::clamp((yLo - origin_.y()) * inv - 0.5, -1.0, rows)));
  const int r1 =
      std::min(rows_ - 1, floorSmall(std::clamp((yHi - origin_.y()) * inv - 0.5, -1.0, rows)));
  RowMarker marker(counts_.data(), freeBits_.data(), cols_, static_cast<std::size_t>(rows_),
                   wordsPerRow_, origin_.x(), inverse_);
  for (int row = r0; row <= r1; ++row) {
    const double y = origin_.y() + (row + 0.5) * resolution_;
    crossings_.clear();
    for (const Edge& e : edges_)
      if ((e.ay <= y) != (e.by <= y)) crossings_.push_back(e.ax + (y - e.ay) * e.dxdy);
    if (crossings_.size() == 2) {
      marker.mark(row, std::min(crossings_[0], crossings_[1]),
                  std::max(crossings_[0], crossings_[1]));
      continue;
    }
    std::sort(crossings_.begin(), crossings_.end());
    for (std::size_t k = 0; k + 1 < crossings_.size(); k += 2)
      marker.mark(row, crossings_[k], crossings_[k + 1]);
  }
  seenFree_ += marker.firstSeen;
}

void CoverageGrid::markSeen(const Ring& polygon) {
  markPolygon(polygon.data(), polygon.size());
}

void CoverageGrid::markSeen(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  seenFree_ += markSeenInRows(a, b, c, d, 0, rows_);
}

std::size_t CoverageGrid::markSeenInRows(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
                                         int rowBegin, int rowEnd) {
  // markPolygon() for four points, step by step the same arithmetic (so bitwise the same
  // cells), with its scratch on the stack: a camera footprint spans a handful of rows. Only
  // the rows in [rowBegin, rowEnd) are marked, and no cell beyond them is touched (the marker's
  // eight-cell steps stop at rowEnd), so that bands of rows can be marked concurrently.
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, rows_);
  if (rowBegin >= rowEnd) return 0;
  const Vec2 p[4] = {a, b, c, d};
  double yLo = p[0].y(), yHi = p[0].y();
  for (std::size_t i = 1; i < 4; ++i) {
    yLo = std::min(yLo, p[i].y());
    yHi = std::max(yHi, p[i].y());
  }
  if (!std::isfinite(yLo) || !std::isfinite(yHi)) return 0;
  for (std::size_t i = 0; i < 4; ++i)
    if (!std::isfinite(p[i].x())) return 0;
  const double inv = inverse_;
  const double rows = static_cast<double>(rows_);
  const int r0 =
      std::max(rowBegin, ceilSmall(std::clamp((yLo - origin_.y()) * inv - 0.5, -1.0, rows)));
  const int r1 =
      std::min(rowEnd - 1, floorSmall(std::clamp((yHi - origin_.y()) * inv - 0.5, -1.0, rows)));
  if (r0 > r1) return 0;  // no row centre in [yLo, yHi] within the band
  Edge edges[4];
  std::size_t edgeCount = 0;
  for (std::size_t i = 0, j = 3; i < 4; j = i++) {
    const Vec2& from = p[j];
    const Vec2& to = p[i];
    if (from.y() == to.y()) continue;
    edges[edgeCount++] = {from.x(), from.y(), to.y(), (to.x() - from.x()) / (to.y() - from.y())};
  }
  // In a large grid each row of a footprint is a cache miss of its own: ask for all of them
  // before the scan lines need them, so that they load side by side (no effect on a count).
  // A grid whose counts fit the caches (the competition's arenas) skips this.
  if (counts_.size() > kPrefetchCells) {
    double xLo = p[0].x(), xHi = p[0].x();
    for (std::size_t i = 1; i < 4; ++i) {
      xLo = std::min(xLo, p[i].x());
      xHi = std::max(xHi, p[i].x());
    }
    const double hiCol = static_cast<double>(cols_ - 1);
    const int firstCol = static_cast<int>(std::clamp((xLo - origin_.x()) * inv, 0.0, hiCol));
    const int lastCol = static_cast<int>(std::clamp((xHi - origin_.x()) * inv, 0.0, hiCol));
    for (int row = r0; row <= r1; ++row) {
      const std::uint32_t* line = counts_.data() + index(0, row);
      __builtin_prefetch(line + firstCol, 1);
      __builtin_prefetch(line + lastCol, 1);
      __builtin_prefetch(freeBits_.data() + static_cast<std::size_t>(row) * wordsPerRow_ +
                         static_cast<std::size_t>(firstCol >> 6));
    }
  }
  RowMarker marker(counts_.data(), freeBits_.data(), cols_, static_cast<std::size_t>(rowEnd),
                   wordsPerRow_, origin_.x(), inverse_);
  // A y-monotone quadrilateral (every camera footprint: the edges' directions in y change
  // twice around the ring) crosses each scan line between yLo and yHi in exactly two edges,
  // one of the chain that rises from yLo to yHi and one of the chain that falls back. Walking
  // up the rows, each chain's edge is the one whose [lo, hi) in y holds the row's y, found by
  // stepping along the chain: the same edges the test of every edge per row finds, their
  // crossings the same expressions, taken in edge order, so the same cells.
  bool rising[4];
  int turns = 0;
  for (std::size_t e = 0; e < edgeCount; ++e) rising[e] = edges[e].by > edges[e].ay;
  for (std::size_t e = 0; e < edgeCount; ++e)
    turns += static_cast<int>(rising[e] != rising[e + 1 == edgeCount ? 0 : e + 1]);
  if (edgeCount >= 2 && turns == 2) {
    // The chains' edges in rising y: the rising run in ring order, the falling run reversed.
    std::size_t up[4], down[4];
    std::size_t upCount = 0, downCount = 0;
    std::size_t start = 0;
    while (!(rising[start] && !rising[start == 0 ? edgeCount - 1 : start - 1])) ++start;
    for (std::size_t k = 0; k < edgeCount; ++k) {
      const std::size_t e = start + k < edgeCount ? start + k : start + k - edgeCount;
      if (rising[e])
        up[upCount++] = e;
      else
        down[downCount++] = e;
    }
    std::reverse(down, down + downCount);
    std::size_t u = 0, d = 0;
    for (int row = r0; row <= r1; ++row) {
      const double y = origin_.y() + (row + 0.5) * resolution_;
      if (!(y >= yLo && y < yHi)) continue;  // no edge has lo <= y < hi
      while (!(y < edges[up[u]].by)) ++u;    // a rising edge spans [ay, by)
      while (!(y < edges[down[d]].ay)) ++d;  // a falling edge spans [by, ay)
      const Edge& first = edges[std::min(up[u], down[d])];
      const Edge& second = edges[std::max(up[u], down[d])];
      const double c0 = first.ax + (y - first.ay) * first.dxdy;
      const double c1 = second.ax + (y - second.ay) * second.dxdy;
      marker.mark(row, std::min(c0, c1), std::max(c0, c1));
    }
    return marker.firstSeen;
  }
  double crossings[4];
#if defined(__SSE2__)
  // The scan lines two edges at a time: per lane the same comparisons and the same
  // ax + (y - ay) * dxdy as the loop below (no contraction on SSE2), so bitwise the same
  // crossings, taken in edge order. Lanes past edgeCount never cross (+inf never <= y).
  constexpr double kNever = std::numeric_limits<double>::infinity();
  alignas(16) double ax[4] = {0.0, 0.0, 0.0, 0.0}, ay[4] = {kNever, kNever, kNever, kNever},
                     by[4] = {kNever, kNever, kNever, kNever}, dxdy[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t e = 0; e < edgeCount; ++e) {
    ax[e] = edges[e].ax;
    ay[e] = edges[e].ay;
    by[e] = edges[e].by;
    dxdy[e] = edges[e].dxdy;
  }
  const __m128d ax01 = _mm_load_pd(ax), ax23 = _mm_load_pd(ax + 2);
  const __m128d ay01 = _mm_load_pd(ay), ay23 = _mm_load_pd(ay + 2);
  const __m128d by01 = _mm_load_pd(by), by23 = _mm_load_pd(by + 2);
  const __m128d d01 = _mm_load_pd(dxdy), d23 = _mm_load_pd(dxdy + 2);
  // Per mask of crossed edges: how many, and which, in edge order.
  struct Lanes {
    std::uint8_t count, at[4];
  };
  static constexpr Lanes kLanes[16] = {
      {0, {0, 0, 0, 0}}, {1, {0, 0, 0, 0}}, {1, {1, 0, 0, 0}}, {2, {0, 1, 0, 0}},
      {1, {2, 0, 0, 0}}, {2, {0, 2, 0, 0}}, {2, {1, 2, 0, 0}}, {3, {0, 1, 2, 0}},
      {1, {3, 0, 0, 0}}, {2, {0, 3, 0, 0}}, {2, {1, 3, 0, 0}}, {3, {0, 1, 3, 0}},
      {2, {2, 3, 0, 0}}, {3, {0, 2, 3, 0}}, {3, {1, 2, 3, 0}}, {4, {0, 1, 2, 3}}};
  alignas(16) double xs[4];
  for (int row = r0; row <= r1; ++row) {
    const double y = origin_.y() + (row + 0.5) * resolution_;
    const __m128d yy = _mm_set1_pd(y);
    const int mask =
        _mm_movemask_pd(_mm_xor_pd(_mm_cmple_pd(ay01, yy), _mm_cmple_pd(by01, yy))) |
        (_mm_movemask_pd(_mm_xor_pd(_mm_cmple_pd(ay23, yy), _mm_cmple_pd(by23, yy))) << 2);
    _mm_store_pd(xs, _mm_add_pd(ax01, _mm_mul_pd(_mm_sub_pd(yy, ay01), d01)));
    _mm_store_pd(xs + 2, _mm_add_pd(ax23, _mm_mul_pd(_mm_sub_pd(yy, ay23), d23)));
    const Lanes& lanes = kLanes[mask];
    if (lanes.count == 2) {
      const double c0 = xs[lanes.at[0]], c1 = xs[lanes.at[1]];
      marker.mark(row, std::min(c0, c1), std::max(c0, c1));
      continue;
    }
    const std::size_t k = lanes.count;
    for (std::size_t m = 0; m < k; ++m) crossings[m] = xs[lanes.at[m]];
    sortSmall(crossings, k);
    for (std::size_t m = 0; m + 1 < k; m += 2) marker.mark(row, crossings[m], crossings[m + 1]);
  }
#else
  for (int row = r0; row <= r1; ++row) {
    const double y = origin_.y() + (row + 0.5) * resolution_;
    std::size_t k = 0;
    for (std::size_t e = 0; e < edgeCount; ++e) {
      const Edge& edge = edges[e];
      if ((edge.ay <= y) != (edge.by <= y)) crossings[k++] = edge.ax + (y - edge.ay) * edge.dxdy;
    }
    if (k == 2) {
      marker.mark(row, std::min(crossings[0], crossings[1]), std::max(crossings[0], crossings[1]));
      continue;
    }
    sortSmall(crossings, k);
    for (std::size_t m = 0; m + 1 < k; m += 2) marker.mark(row, crossings[m], crossings[m + 1]);
  }
#endif
  return marker.firstSeen;
}

double CoverageGrid::fraction() const {
  return freeCells_ == 0 ? 0.0 : static_cast<double>(seenFree_) / static_cast<double>(freeCells_);
}

std::uint32_t CoverageGrid::maxCount() const {
  return counts_.empty() ? 0 : *std::max_element(counts_.begin(), counts_.end());
}

void CoverageGrid::save(const std::string& path, const std::string& label) const {
  Json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["label"] = label;
  j["resolution"] = resolution_;
  j["origin"] = {origin_.x(), origin_.y()};
  j["cols"] = cols_;
  j["rows"] = rows_;
  j["free_cells"] = freeCells_;
  j["seen_free_cells"] = seenFree_;
  j["fraction"] = fraction();
  j["max_count"] = maxCount();
  j["field"] = Json::parse(fieldToGeoJson(field_));
  // Run-length encoded, row-major from the south-west: value, run, value, run, ... The array
  // is written as text, digits as nlohmann's dump() writes integers, in place of an empty
  // array: a JSON value per number would cost more than the rest of the run's files. The
  // key's text cannot occur earlier (keys are sorted and "cols" is the only one before it;
  // a quote inside a string is escaped).
  j["counts_rle"] = Json::array();
  std::string text = j.dump();
  constexpr std::string_view kEmpty = "\"counts_rle\":[]";
  const std::size_t at = text.find(kEmpty);
  std::string rle;
  rle.reserve(64 + counts_.size() / 4);
  char number[24];
  for (std::size_t i = 0; i < counts_.size();) {
    std::size_t k = i + 1;
    while (k < counts_.size() && counts_[k] == counts_[i]) ++k;
    if (i > 0) rle += ',';
    rle.append(number, std::to_chars(number, number + sizeof number, counts_[i]).ptr);
    rle += ',';
    rle.append(number, std::to_chars(number, number + sizeof number, k - i).ptr);
    i = k;
  }
  text.insert(at + kEmpty.size() - 1, rle);
  text += '\n';
  writeFileAtomic(path, text);
}

CoverageGrid CoverageGrid::load(const std::string& path, std::string* label) {
  const std::string content = readTextFile(path);
  Json j;
  try {
    j = Json::parse(content);
  } catch (const Json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
  auto need = [&](const char* key) -> const Json& {
    if (!j.is_object() || !j.contains(key))
      throw InputError(path + ": missing key '" + std::string(key) + "'");
    return j.at(key);
  };
  try {
    if (need("format") != kFormat)
      throw InputError(path + ": key 'format' is not \"" + std::string(kFormat) + "\"");
    if (need("version") != kVersion)
      throw InputError(path + ": key 'version' " + need("version").dump() + " is not supported");
    const double resolution = need("resolution").get<double>();
    if (!(resolution >= 0.001 && resolution <= 100.0))
      throw InputError(path + ": key 'resolution' " + formatNumber(resolution) +
                       " is outside [0.001, 100]");
    const Field field = parseGeoJsonField(need("field").dump(), path + " (key 'field')");
    CoverageGrid grid(field, resolution);
    if (need("cols").get<long long>() != grid.cols_ || need("rows").get<long long>() != grid.rows_)
      throw InputError(path + ": keys 'cols'/'rows' (" + need("cols").dump() + " x " +
                       need("rows").dump() + ") do not match the field at this resolution (" +
                       std::to_string(grid.cols_) + " x " + std::to_string(grid.rows_) + ")");
    const Json& rle = need("counts_rle");
    if (!rle.is_array() || rle.size() % 2 != 0)
      throw InputError(path + ": key 'counts_rle' must be an array of value, run pairs");
    std::size_t at = 0;
    for (std::size_t k = 0; k < rle.size(); k += 2) {
      const auto value = rle[k].get<std::uint64_t>();
      const auto run = rle[k + 1].get<std::uint64_t>();
      if (value > std::numeric_limits<std::uint32_t>::max() || run == 0 ||
          run > grid.counts_.size() - at)
        throw InputError(path + ": key 'counts_rle': bad pair at " + std::to_string(k) + " (" +
                         std::to_string(value) + ", " + std::to_string(run) + ")");
      std::fill_n(grid.counts_.begin() + static_cast<std::ptrdiff_t>(at), run,
                  static_cast<std::uint32_t>(value));
      at += run;
    }
    if (at != grid.counts_.size())
      throw InputError(path + ": key 'counts_rle' holds " + std::to_string(at) + " cells, not " +
                       std::to_string(grid.counts_.size()));
    for (std::size_t i = 0; i < grid.counts_.size(); ++i)
      grid.seenFree_ += static_cast<std::size_t>(grid.counts_[i] != 0) &
                        static_cast<std::size_t>(grid.freeBit(
                            static_cast<int>(i % static_cast<std::size_t>(grid.cols_)),
                            static_cast<int>(i / static_cast<std::size_t>(grid.cols_))));
    if (label != nullptr) *label = j.value("label", std::string());
    return grid;
  } catch (const Json::exception& e) {
    throw InputError(path + ": a key has the wrong type: " + e.what());
  }
}

}  // namespace swarmplan
