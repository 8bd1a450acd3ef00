#pragma once
// plan.json and plan.geojson: writing and reading a Plan (docs/PLAN_FORMAT.md, docs/FORMATS.md).
// Apart from makePlan (planners/plan/Plan.hpp) so that a reader of plan.json needs no planner
// (tests/fuzz/). Thread-safe: no shared state.

#include <string>

#include "swarmplan/planners/plan/Plan.hpp"

namespace swarmplan {

[[nodiscard]] std::string planToJson(const Plan& plan);
/// Reads plan.json; throws InputError naming the source and key.
[[nodiscard]] Plan planFromJson(const std::string& text, const std::string& source);
/// The plan as one GeoJSON FeatureCollection: the field (kind "field"), a Feature per part
/// (Polygon, kind "part") and per path (LineString, kind "path"), each with properties.rover.
/// In WGS84 longitude, latitude (RFC 7946, 7 decimals) when the plan has a datum, else in
/// local metres marked with the member "frame": "local-metres" (docs/FORMATS.md).
[[nodiscard]] std::string planToGeoJson(const Plan& plan);

}  // namespace swarmplan
