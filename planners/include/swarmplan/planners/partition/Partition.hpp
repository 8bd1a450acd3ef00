#pragma once
// Partition plans: a field's free area split into N parts, one per rover, with a certificate.
// Field frame, metres, radians. CGAL is used inside planners/src/partition only; nothing here
// exposes it. All functions are pure and thread-safe.

#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Field.hpp"
#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

enum class PartitionMethod { Strips, Sectors, Balanced };

/// "strips", "sectors", "balanced"; throws UnknownNameError otherwise.
[[nodiscard]] PartitionMethod parsePartitionMethod(const std::string& name);
[[nodiscard]] std::string toString(PartitionMethod method);

struct PartitionOptions {
  PartitionMethod method = PartitionMethod::Sectors;
  std::optional<double> heading;  ///< rad, strip direction; empty: the one with fewest turns
  double swathWidth = 0.5;        ///< m, used to estimate sweep work (balanced) and turns
  std::vector<Pose2> starts;      ///< rover start poses for assignment; empty: all at home
};

/// One rover's part. `pieces` holds one polygon when the part is connected.
struct Part {
  int index = 0;
  int rover = 0;  ///< assigned rover (Hungarian, least total travel)
  std::vector<PolygonWithHoles> pieces;
  double area = 0.0;  ///< m^2
  double work = 0.0;  ///< m, area / swath + 2 x distance from home
  bool connected = true;
  bool convex = false;
};

struct PartitionCertificate {
  bool disjoint = false;            ///< pairwise intersections have zero area
  double unionRelativeError = 1;    ///< |area(union) - area(field)| / area(field); and the
                                    ///< symmetric difference of union and field is empty
  double areaImbalancePercent = 0;  ///< (max - min) / mean area, in %
  double workImbalancePercent = 0;  ///< (max - min) / mean work, in %
  bool allConnected = false;
  bool allConvex = false;
};

struct PartitionPlan {
  PartitionMethod method = PartitionMethod::Sectors;
  std::vector<Part> parts;
  PartitionCertificate certificate;
};

/// Splits the field's free area into n parts. Throws InputError for n < 1 or n too large for
/// the field (parts smaller than a swath squared).
[[nodiscard]] PartitionPlan partitionField(const Field& field, int n,
                                           const PartitionOptions& options);

/// What has already been swept: polygons, and/or paths with a swath width.
struct SweptArea {
  std::vector<PolygonWithHoles> polygons;
  std::vector<std::vector<Vec2>> paths;
  double pathWidth = 0.5;  ///< m
};

/// Partitions what is left of the field (free area minus swept) among the free rovers (their
/// poses set the assignment). The plan's parts may be unions of several pieces.
[[nodiscard]] PartitionPlan repartition(const Field& field, const SweptArea& swept,
                                        const std::vector<Pose2>& freeRovers,
                                        const PartitionOptions& options);

/// The relay team layout (seed §III-B): a central drop-off band and search parts left and right.
struct RelayLayout {
  PolygonWithHoles band;          ///< the central drop-off band
  std::vector<Part> searchParts;  ///< left and right of the band
  std::vector<Part> bandParts;    ///< the band split among the drop-off rovers
  int searchRovers = 0;
  int dropoffRovers = 0;
};

struct RelayOptions {
  double bandFraction = 1.0 / 3.0;  ///< share of the field's width taken by the band
  int dropoffRovers = 0;            ///< 0: N/3 rounded, at least 1
  std::vector<Pose2> starts;
};

[[nodiscard]] RelayLayout relayLayout(const Field& field, int n, const RelayOptions& options);
/// Re-splits the band among `dropoffRovers` rovers (as search rovers finish and join it).
[[nodiscard]] std::vector<Part> splitBand(const Field& field, const PolygonWithHoles& band,
                                          int dropoffRovers);

/// Hungarian method: the assignment of rows to columns with least total cost (square matrix).
/// Returns assignment[row] = column.
[[nodiscard]] std::vector<int> hungarianAssignment(const std::vector<std::vector<double>>& cost);

}  // namespace swarmplan
