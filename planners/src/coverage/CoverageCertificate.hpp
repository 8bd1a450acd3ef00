#pragma once
// Internal to planners/src/coverage. Checks a coverage path against its (un-inset) part,
// independently of how the path was made.
// - maxExcursion: each path segment is cut where it meets the part's boundary; a piece whose
//   midpoint is outside is sampled (every swath/10, at least 16 samples) for its largest
//   distance to the part. Distances within `tolerance` of the boundary count as inside.
// - coveredFraction: the part is cut into rows swath/5 apart in the sweep frame; on each row the
//   set within swath/2 of the path (a union of capsule chords, exact along the row) is
//   intersected with the part's inside intervals. The share of row length covered estimates the
//   share of area covered (a midpoint rule across rows, exact along them).
// - reachableFraction: on the same rows, the part within swath/2 of any point of `reach` (the
//   region the rover's centre may use: the part inset by the clearance), sampled at 17 offsets
//   across the swath; what no path could cover (a band along walls when the inset exceeds half
//   a swath, corners and necks the inset closes).
// Metres, field frame. Pure.

#include <vector>

#include "swarmplan/maps/Geometry.hpp"
#include "swarmplan/planners/coverage/Coverage.hpp"

namespace swarmplan::coverage {

[[nodiscard]] CoverageCertificate certifyCoverage(const std::vector<PolygonWithHoles>& part,
                                                  const std::vector<PolygonWithHoles>& reach,
                                                  const std::vector<Vec2>& path, double swathWidth,
                                                  double sweepHeading, double tolerance);

}  // namespace swarmplan::coverage
