#pragma once
// Internal to planners/src/partition: the joints between the partition's sources. No CGAL in
// this header (PartitionCgal.hpp has it), so that the plain sources (Partition.cpp,
// Repartition.cpp, RelayLayout.cpp) compile without it.
//   PartitionArrangement.cpp (CGAL)  cutting a region into slabs, wedges or grid cells, exactly
//   PartitionCertificate.cpp (CGAL)  exact regions: the certificate, what is left after sweeping
//   Partition.cpp                    checks, rover assignment, partitionField
//   Repartition.cpp                  the re-partition of what is left
//   RelayLayout.cpp                  the relay team's band and search parts
// Rings have their interior on the left (outer rings counter-clockwise, holes clockwise).
// Field frame, metres, radians. Pure functions; thread-safe.

#include <memory>
#include <string>
#include <vector>

#include "PartitionCuts.hpp"
#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan::partition_detail {

// ---- PartitionArrangement.cpp

/// Slab k (k = 0..cuts.size()) is the part of the region with normal . p in
/// [cuts[k-1], cuts[k]]; each slab's pieces.
[[nodiscard]] std::vector<std::vector<PolygonWithHoles>> cutIntoSlabs(
    const RingSet& rings, const Vec2& normal, const std::vector<double>& cuts);
/// Wedge k lies between the rays at start + sweeps[k-1] and start + sweeps[k] (sweeps[-1] = 0,
/// sweeps[n-1] = 2 pi), counter-clockwise about the centre.
[[nodiscard]] std::vector<std::vector<PolygonWithHoles>> cutIntoWedges(
    const RingSet& rings, const Vec2& centre, double start, const std::vector<double>& sweeps);
/// `balanced`: grid cells clipped exactly to the region, grown and rebalanced as a graph.
[[nodiscard]] std::vector<std::vector<PolygonWithHoles>> balancedParts(const RingSet& rings, int n,
                                                                       double swath,
                                                                       const Vec2& home);
/// Parts k = 0.. of the pieces (rover k), with area, work, connectivity and exact convexity.
[[nodiscard]] std::vector<Part> makeParts(std::vector<std::vector<PolygonWithHoles>> pieces,
                                          double swath, const Vec2& home);
/// The three methods on any set of rings.
[[nodiscard]] std::vector<Part> partitionRings(const RingSet& rings, int n, PartitionMethod method,
                                               const PartitionOptions& options, const Vec2& home);

// ---- PartitionCertificate.cpp

/// A region in exact arithmetic (a CGAL polygon set, behind a pointer). Move-only.
class ExactRegion {
 public:
  /// The region of the rings: counter-clockwise rings are outers; each hole goes to the
  /// smallest outer that contains it.
  explicit ExactRegion(const RingSet& rings);
  ~ExactRegion();
  ExactRegion(ExactRegion&&) noexcept;
  ExactRegion& operator=(ExactRegion&&) noexcept;

  /// Takes the union of the polygons away (outer rings counter-clockwise, holes clockwise).
  void subtract(const std::vector<PolygonWithHoles>& polygons);
  /// The region as double rings, leaving out pieces whose twice area is at most
  /// `negligibleTwiceArea`, and rings of fewer than three vertices.
  [[nodiscard]] RingSet rings(double negligibleTwiceArea) const;
  /// Its area in m^2 (exact, rounded to a double once).
  [[nodiscard]] double area() const;

 private:
  friend PartitionCertificate certify(const std::vector<Part>& parts, const ExactRegion& region);
  struct Set;
  std::unique_ptr<Set> set_;
};

/// Disjointness and union of the parts against the region, exactly (one union: the parts are
/// disjoint iff the union's area is the sum of theirs); area and work imbalance; whether every
/// part is connected and convex.
[[nodiscard]] PartitionCertificate certify(const std::vector<Part>& parts,
                                           const ExactRegion& region);

// ---- Partition.cpp

/// Distance from p to the nearest piece (0 inside one).
[[nodiscard]] double distanceToPieces(const std::vector<PolygonWithHoles>& pieces, const Vec2& p);
/// Rovers (rows) to parts (columns) by least total distance from the rover's start to the
/// nearest point of the part (Hungarian); extra rovers get dummy columns (no part).
void assignRovers(std::vector<Part>& parts, const std::vector<Pose2>& starts);
/// The outer ring and the holes of p.
[[nodiscard]] RingSet ringsOf(const PolygonWithHoles& p);
/// Throws InputError (prefixed with `where`) for a swath that is not a positive number of
/// metres, or a heading that is not finite.
void checkOptions(const PartitionOptions& options, const std::string& where);
/// Throws InputError when n < 1, or when a part of n would be smaller than a swath squared.
void checkCount(int n, double freeArea, double swath, const std::string& fieldName);

}  // namespace swarmplan::partition_detail
