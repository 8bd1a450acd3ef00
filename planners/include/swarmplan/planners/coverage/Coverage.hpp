#pragma once
// Coverage paths inside one part: boustrophedon lawnmower (cell decomposition for non-convex
// parts and holes) or spiral (inward / outward), inset from walls and holes. Field frame,
// metres, radians. Pure functions, thread-safe.

#include <optional>
#include <string>
#include <vector>

#include "swarmplan/maps/Geometry.hpp"

namespace swarmplan {

enum class CoveragePattern { Lawnmower, SpiralIn, SpiralOut };

/// "lawnmower", "spiral" (= spiral-in), "spiral-in", "spiral-out".
[[nodiscard]] CoveragePattern parseCoveragePattern(const std::string& name);
[[nodiscard]] std::string toString(CoveragePattern p);

struct CoverageOptions {
  CoveragePattern pattern = CoveragePattern::Lawnmower;
  double swathWidth = 0.5;        ///< m; default: the camera footprint width
  std::optional<double> heading;  ///< rad, swath direction; empty: the fewest turns
  double inset = 0.3;             ///< m, kept from walls and holes (the rover's clearance)
};

struct CoverageCertificate {
  double maxExcursion = 0.0;     ///< m, largest distance by which the path leaves its part
  double coveredFraction = 0.0;  ///< share of the part's area within swath/2 of the path
  /// Share of the part's area any path could cover: within swath/2 of the part inset by the
  /// clearance (the rest is a band along walls when the inset exceeds half a swath, or corners
  /// and necks the inset closes). NaN when not computed (plans written before it existed).
  double reachableFraction = 0.0;
  /// What is left uncovered and why, one line (empty when everything reachable is covered).
  std::string left;
};

/// covered / reachable (1 when nothing is reachable).
[[nodiscard]] double coveredOfReachable(const CoverageCertificate& c);

struct CoveragePath {
  std::vector<Vec2> waypoints;
  double length = 0.0;  ///< m
  int turns = 0;
  double heading = 0.0;  ///< rad, swath direction used
  CoverageCertificate certificate;
};

/// Plans a path covering `part` (or each piece in turn), starting near `start` if given.
[[nodiscard]] CoveragePath planCoverage(const std::vector<PolygonWithHoles>& part,
                                        const CoverageOptions& options,
                                        std::optional<Vec2> start = std::nullopt);

}  // namespace swarmplan
