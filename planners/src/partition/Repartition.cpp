// The re-partition of what is left of a field once the swept area (polygons, and paths
// buffered to their width) is taken away, among the rovers that are free. The exact difference
// and the certificate are PartitionCertificate.cpp's; no CGAL in this file (docs/PARTITION.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "PartitionDetail.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {

using namespace partition_detail;

namespace {

// Sides of the polygon that stands for the disc swept around each path vertex.
constexpr int kPathDiscSides = 16;

}  // namespace

PartitionPlan repartition(const Field& field, const SweptArea& swept,
                          const std::vector<Pose2>& freeRovers, const PartitionOptions& options) {
  const std::string where = "repartition of " + field.name();
  checkOptions(options, where);
  if (freeRovers.empty()) throw InputError(where + ": no free rovers");
  if (!swept.paths.empty() && (!(swept.pathWidth > 0.0) || !std::isfinite(swept.pathWidth)))
    throw InputError(where + ": pathWidth must be a positive number of metres, got " +
                     formatNumber(swept.pathWidth));
  std::vector<PolygonWithHoles> sweptPolygons;  // taken away in this order (exactly)
  for (std::size_t i = 0; i < swept.polygons.size(); ++i) {
    PolygonWithHoles p = swept.polygons[i];
    const std::string what = where + ": swept polygon " + std::to_string(i + 1);
    removeRepeatedVertices(p.outer);
    if (p.outer.size() < 3 || !isSimple(p.outer) || std::abs(signedArea(p.outer)) <= 0.0)
      throw InputError(what + " is not a simple polygon");
    if (signedArea(p.outer) < 0.0) std::reverse(p.outer.begin(), p.outer.end());
    for (Ring& h : p.holes) {
      removeRepeatedVertices(h);
      if (h.size() < 3 || !isSimple(h)) throw InputError(what + " has a hole that is not simple");
      if (signedArea(h) > 0.0) std::reverse(h.begin(), h.end());
    }
    sweptPolygons.push_back(std::move(p));
  }
  // Paths are buffered a hair wider than half the width: neighbouring swaths of a lawnmower
  // (spacing = width) abut exactly only in exact arithmetic; from rotated doubles they leave
  // hairline gaps (~1e-15 m) that would become slivers and spikes of the remainder.
  const double half = 0.5 * swept.pathWidth * (1.0 + 1e-9) + 1e-12 * std::sqrt(field.area());
  // The polygon about each vertex circumscribes the disc (so it covers the rectangles' end
  // edges and the outside of every turn, leaving no notches), with a vertex on the normal of
  // the incoming segment (so no polygon edge runs along a rectangle side).
  const double discRadius = half / std::cos(kPi / kPathDiscSides);
  for (const auto& path : swept.paths) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (!std::isfinite(path[i].x()) || !std::isfinite(path[i].y()))
        throw InputError(where + ": swept path point is not finite");
    }
    for (std::size_t i = 0; i < path.size(); ++i) {
      double phase = 0.0;
      for (std::size_t j : {i, i + 1}) {  // incoming segment, else outgoing
        if (j == 0 || j >= path.size()) continue;
        const Vec2 d = path[j] - path[j - 1];
        if (d.norm() <= 0.0) continue;
        phase = std::atan2(d.y(), d.x()) + 0.5 * kPi;
        break;
      }
      sweptPolygons.push_back({regularPolygon(path[i], discRadius, kPathDiscSides, phase), {}});
      if (i + 1 == path.size()) continue;
      const Vec2 d = path[i + 1] - path[i];
      if (d.norm() <= 0.0) continue;
      const Vec2 side = half * Vec2(-d.y(), d.x()) / d.norm();
      sweptPolygons.push_back(
          {Ring{path[i] - side, path[i + 1] - side, path[i + 1] + side, path[i] + side}, {}});
    }
  }
  ExactRegion remaining(ringsOf(field.region()));
  remaining.subtract(sweptPolygons);
  // Pieces of negligible area are dropped: swaths that abut in exact arithmetic rarely do in
  // rotated doubles, and the hairline gaps between them would otherwise become pieces (of
  // ~1e-15 m^2) of some part. The certificate below still compares with the exact remainder,
  // so what is dropped shows in unionRelativeError.
  const RingSet rings = remaining.rings(2e-12 * field.area());
  const double left = remaining.area();
  PartitionPlan plan;
  plan.method = options.method;
  if (rings.empty() || !(left > 1e-12 * field.area())) {  // nothing left to search
    plan.certificate = certify(plan.parts, remaining);
    plan.certificate.unionRelativeError = 0.0;
    return plan;
  }
  const double swath2 = options.swathWidth * options.swathWidth;
  const int n = static_cast<int>(
      std::clamp(std::floor(left / swath2), 1.0, static_cast<double>(freeRovers.size())));
  const Vec2 home = field.home();
  PartitionMethod method = options.method;
  if (method == PartitionMethod::Sectors) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const Ring& r : rings) clearance = std::min(clearance, distanceToBoundary(r, home));
    if (!(clearance > 1e-9 * std::sqrt(field.area()))) method = PartitionMethod::Balanced;
  }
  plan.parts = partitionRings(rings, n, method, options, home);
  const bool empty = std::any_of(plan.parts.begin(), plan.parts.end(),
                                 [](const Part& p) { return p.pieces.empty() || !(p.area > 0.0); });
  if (empty && method != PartitionMethod::Balanced) {
    method = PartitionMethod::Balanced;
    plan.parts = partitionRings(rings, n, method, options, home);
  }
  plan.method = method;
  assignRovers(plan.parts, freeRovers);
  plan.certificate = certify(plan.parts, remaining);
  return plan;
}

}  // namespace swarmplan
