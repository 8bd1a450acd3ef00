#include "swarmplan/maps/Arena.hpp"

#include <cmath>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Random.hpp"
#include "swarmplan/maps/WorkLimits.hpp"

namespace swarmplan {

void StartPoseParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "axis_radius", &axisRadius, "m", "distance of the N/E/S/W start poses from the centre",
        0.0, 1e6);
  t.add(p + "diagonal_offset", &diagonalOffset, "m", "|x| = |y| of the diagonal start poses", 0.0,
        1e6);
  t.add(p + "ring_spacing", &ringSpacing, "m", "spacing of extra start rings beyond 8 rovers", 0.05,
        1e6);
}

void ArenaParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "side", &side, "m", "wall-to-wall side of the square arena", 1e-3, 1e6);
  t.add(p + "zone_side", &zoneSide, "m", "side of the square collection zone", 1e-3, 1e6);
  t.add(p + "rocks", &rocks, "", "number of rocks placed by seed", 0, limits::kMaxRocks);
  t.add(p + "rock_min_diameter", &rockMinDiameter, "m", "smallest rock diameter", 1e-3, 1e6);
  t.add(p + "rock_max_diameter", &rockMaxDiameter, "m", "largest rock diameter", 1e-3, 1e6);
  t.add(p + "rock_sides", &rockSides, "", "vertices of a rock polygon", 3, 256);
  t.add(p + "rock_wall_clearance", &rockWallClearance, "m", "gap between rocks and walls", 0, 1e6);
  t.add(p + "rock_zone_clearance", &rockZoneClearance, "m", "gap between rocks and the zone", 0,
        1e6);
  t.add(p + "rock_start_clearance", &rockStartClearance, "m", "gap between rocks and start poses",
        0, 1e6);
  t.add(p + "rock_rock_clearance", &rockRockClearance, "m", "gap between two rocks", 0, 1e6);
  start.describe(t, p + "start.");
}

const std::vector<ArenaPreset>& arenaPresets() {
  static const std::vector<ArenaPreset> presets = [] {
    std::vector<ArenaPreset> v;
    ArenaPreset prelim;
    prelim.name = "swarmathon-prelim";
    prelim.description = "preliminary round: 15 m walled square, 3 rovers, 30 min";
    prelim.arena.side = 15.0;
    prelim.rovers = 3;
    prelim.minutes = 30.0;
    v.push_back(prelim);

    ArenaPreset final_ = prelim;
    final_.name = "swarmathon-final";
    final_.description = "final round: 22 m walled square, 6 rovers, 30 min";
    final_.arena.side = 22.0;
    final_.rovers = 6;
    v.push_back(final_);

    ArenaPreset rocks = prelim;
    rocks.name = "swarmathon-prelim-rocks";
    rocks.description = "preliminary round with 6 rocks placed by seed";
    rocks.arena.rocks = 6;
    v.push_back(rocks);
    return v;
  }();
  return presets;
}

const ArenaPreset& arenaPreset(const std::string& name) {
  std::string names;
  for (const ArenaPreset& p : arenaPresets()) {
    if (p.name == name) return p;
    names += (names.empty() ? "" : ", ") + p.name;
  }
  throw UnknownNameError("unknown scenario preset '" + name + "' (known: " + names + ")");
}

std::vector<Pose2> swarmathonStartPoses(int n, const StartPoseParams& params) {
  std::vector<Pose2> poses;
  if (n <= 0) return poses;
  const double r = params.axisRadius;
  const double d = params.diagonalOffset;
  const Vec2 first[8] = {{-r, 0}, {r, 0}, {0, r}, {0, -r}, {d, d}, {-d, -d}, {-d, d}, {d, -d}};
  auto facing = [](const Vec2& p) { return Pose2{p, std::atan2(-p.y(), -p.x())}; };
  for (int i = 0; i < n && i < 8; ++i) poses.push_back(facing(first[i]));
  double radius = std::max(r, std::hypot(d, d));
  while (static_cast<int>(poses.size()) < n) {
    radius += params.ringSpacing;
    const int count =
        std::max(8, static_cast<int>(std::floor(2.0 * kPi * radius / params.ringSpacing)));
    for (int k = 0; k < count && static_cast<int>(poses.size()) < n; ++k) {
      const double a = kPi + 2.0 * kPi * k / count;
      poses.push_back(facing(Vec2(radius * std::cos(a), radius * std::sin(a))));
    }
  }
  return poses;
}

Field buildArena(const ArenaParams& params, std::uint64_t seed, const std::string& name) {
  if (!(params.side > 0.0)) throw InputError(name + ": arena side must be positive");
  if (!(params.rockMinDiameter > 0.0) || params.rockMaxDiameter < params.rockMinDiameter)
    throw InputError(name + ": rock diameters must satisfy 0 < min <= max");
  // Before placing: every rock is a ring of the field (WorkLimits.hpp).
  const long vertices = 4 + static_cast<long>(params.rocks) * params.rockSides;
  if (vertices > limits::kMaxFieldVertices)
    throw InputError(name + ": " + std::to_string(params.rocks) + " rocks of " +
                     std::to_string(params.rockSides) + " sides make " + std::to_string(vertices) +
                     " vertices; a field has at most " + std::to_string(limits::kMaxFieldVertices));
  PolygonWithHoles region;
  region.outer = squareRing(Vec2::Zero(), params.side);
  const std::vector<Pose2> starts = swarmathonStartPoses(params.startPoseCount, params.start);

  struct Disc {
    Vec2 c;
    double r;
  };
  std::vector<Disc> placed;
  Rng rng(seed, RngCategory::Layout, 1000);
  const double half = 0.5 * params.side;
  const double zoneHalf = 0.5 * params.zoneSide;
  for (int k = 0; k < params.rocks; ++k) {
    bool ok = false;
    for (int attempt = 0; attempt < 10000 && !ok; ++attempt) {
      const double radius = 0.5 * rng.uniform(params.rockMinDiameter, params.rockMaxDiameter);
      const double lim = half - params.rockWallClearance - radius;
      if (lim <= 0.0) break;
      const Vec2 c(rng.uniform(-lim, lim), rng.uniform(-lim, lim));
      // Distance from the rock centre to the zone square.
      const Vec2 q = (c.cwiseAbs() - Vec2(zoneHalf, zoneHalf)).cwiseMax(0.0);
      if (q.norm() < radius + params.rockZoneClearance) continue;
      bool clear = true;
      for (const Pose2& s : starts)
        if ((s.position - c).norm() < radius + params.rockStartClearance) clear = false;
      for (const Disc& o : placed)
        if ((o.c - c).norm() < radius + o.r + params.rockRockClearance) clear = false;
      if (!clear) continue;
      placed.push_back({c, radius});
      ok = true;
    }
    if (!ok)
      throw InputError(name + ": cannot place rock " + std::to_string(k + 1) + " of " +
                       std::to_string(params.rocks) + " with the clearances asked for");
  }
  for (const Disc& d : placed) region.holes.push_back(regularPolygon(d.c, d.r, params.rockSides));
  return Field::create(name, std::move(region), CollectionZone{Vec2::Zero(), params.zoneSide},
                       name);
}

}  // namespace swarmplan
