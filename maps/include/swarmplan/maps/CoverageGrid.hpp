#pragma once
// CoverageGrid: how often the swarm's cameras have seen each cell of a field, and the share of
// the field's free area seen at least once. Square cells of side resolution() (m) tile the
// field's bounding box from its south-west corner (origin()): cell (col, row) spans
// [origin + (col, row) * res, origin + (col + 1, row + 1) * res), row 0 in the south. A cell is
// *free* when its centre lies in the free area (inside the walls, outside every rock); only
// free cells count towards fraction(), but every cell keeps its count so that pictures show
// what the cameras saw. markSeen() adds one to every cell whose centre lies inside a polygon
// (a camera footprint), by scan lines: its cost is the number of rows it spans plus the cells
// it marks (edge slopes once per polygon, no branch per cell; a quadrilateral without any heap
// scratch, and the free flags as bits so that a footprint touches few cache lines beyond its
// counts). Counts saturate at 2^32 - 1.
//
// File (docs/FORMATS.md, "coverage.json"): JSON with the resolution, origin, size, the field as
// GeoJSON and the counts run-length encoded, so that a run directory can be drawn again.
// Not thread-safe for writing; const access may be shared.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

class CoverageGrid {
 public:
  /// Grid over `field`'s bounds. InputError for a resolution outside [0.001, 100] m or a grid
  /// of more than 50 million cells (message names coverage.resolution).
  explicit CoverageGrid(const Field& field, double resolution = 0.1);

  /// Adds one to every cell whose centre lies inside `polygon` (field frame, any simple ring;
  /// boundary points may go either way). Cells outside the grid are ignored.
  void markSeen(const Ring& polygon);
  /// The same for a quadrilateral (a camera footprint), without building a Ring.
  void markSeen(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
  /// For threads marking one tick's footprints in bands of rows: markSeen(a, b, c, d) for the
  /// rows in [rowBegin, rowEnd) only, touching no cell outside them, and returning the free
  /// cells it saw for the first time instead of adding them to seenFreeCells(). Calls on
  /// disjoint bands may run concurrently; marking every footprint in every band of a split of
  /// [0, rows()), then addFirstSeen() of the returns' sum, gives exactly what markSeen() gives.
  [[nodiscard]] std::size_t markSeenInRows(const Vec2& a, const Vec2& b, const Vec2& c,
                                           const Vec2& d, int rowBegin, int rowEnd);
  void addFirstSeen(std::size_t cells) { seenFree_ += cells; }

  /// Free cells seen at least once / free cells (0 when the field has no free cell).
  [[nodiscard]] double fraction() const;
  [[nodiscard]] std::size_t freeCells() const { return freeCells_; }
  [[nodiscard]] std::size_t seenFreeCells() const { return seenFree_; }

  [[nodiscard]] const Field& field() const { return field_; }
  [[nodiscard]] double resolution() const { return resolution_; }
  [[nodiscard]] const Vec2& origin() const { return origin_; }
  [[nodiscard]] int cols() const { return cols_; }
  [[nodiscard]] int rows() const { return rows_; }
  [[nodiscard]] std::uint32_t count(int col, int row) const { return counts_[index(col, row)]; }
  [[nodiscard]] bool isFree(int col, int row) const { return freeBit(col, row) != 0; }
  [[nodiscard]] Vec2 cellCentre(int col, int row) const {
    return origin_ + resolution_ * Vec2(col + 0.5, row + 0.5);
  }
  /// Row-major counts, row 0 in the south.
  [[nodiscard]] const std::vector<std::uint32_t>& counts() const { return counts_; }
  /// The largest count of any cell (0 before the first markSeen).
  [[nodiscard]] std::uint32_t maxCount() const;

  /// Writes coverage.json (atomically) with `label` (free text, e.g. the run's caption).
  void save(const std::string& path, const std::string& label = "") const;
  /// Reads a file written by save(); `label` (may be null) receives its label. InputError
  /// naming the path and key for anything malformed or inconsistent.
  [[nodiscard]] static CoverageGrid load(const std::string& path, std::string* label = nullptr);

 private:
  [[nodiscard]] std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
           static_cast<std::size_t>(col);
  }
  /// 1 if cell (col, row) is free, else 0: bit col % 64 of word col / 64 of the row's words.
  [[nodiscard]] std::uint64_t freeBit(int col, int row) const {
    const std::size_t word =
        static_cast<std::size_t>(row) * wordsPerRow_ + static_cast<std::size_t>(col >> 6);
    return (freeBits_[word] >> (col & 63)) & 1U;
  }
  void markPolygon(const Vec2* points, std::size_t n);

  Field field_;
  double resolution_;
  Vec2 origin_;
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint32_t> counts_;
  double inverse_ = 1.0;  ///< 1 / resolution_
  std::size_t wordsPerRow_ = 0;
  std::vector<std::uint64_t> freeBits_;  ///< per row, wordsPerRow_ words of free flags
  std::size_t freeCells_ = 0;
  std::size_t seenFree_ = 0;
  struct Edge {
    double ax, ay, by, dxdy;
  };
  std::vector<Edge> edges_;        ///< scratch for markPolygon()
  std::vector<double> crossings_;  ///< scratch for markPolygon()
};

}  // namespace swarmplan
