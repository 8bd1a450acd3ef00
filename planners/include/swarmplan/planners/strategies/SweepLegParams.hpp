#pragma once
// SweepLegParams: how the `partitioned` and `relay` strategies sweep their parts, with one set
// of names and defaults for both (strategy.swath, inset, max_leg, reach_tolerance, max_retries):
// lawnmower swaths `swath` apart over the part minus a band `inset` wide along the walls and
// known rocks, legs split into steps no longer than `maxLeg`, and a waypoint given up within
// `reachTolerance` counting as reached (farther away it is proposed again, `maxRetries` times).
// Units: m.

#include <string>

#include "swarmplan/maps/Parameters.hpp"

namespace swarmplan {

struct SweepLegParams {
  double swath = 0.47;          ///< m, the camera footprint's width at mid-range
  double inset = 0.5;           ///< m, band along walls and known rocks left unswept
  double maxLeg = 2.0;          ///< m, path legs are split into steps no longer than this
  double reachTolerance = 0.8;  ///< m, a give-up this close to a waypoint completes it
  int maxRetries = 2;           ///< re-proposals of a waypoint given up farther away

  void describe(ParameterTable& table, const std::string& prefix);
};

}  // namespace swarmplan
