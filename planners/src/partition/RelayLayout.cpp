// The relay team's layout: the band through the collection zone for the drop-off rovers, split
// among them, and the search parts either side of it (docs/STRATEGIES.md, relay). Built from
// the partition's exact cuts (PartitionArrangement.cpp); no CGAL in this file.
#include <algorithm>
#include <cmath>
#include <string>

#include "PartitionCuts.hpp"
#include "PartitionDetail.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/planners/partition/Partition.hpp"

namespace swarmplan {

using namespace partition_detail;

std::vector<Part> splitBand(const Field& field, const PolygonWithHoles& band, int dropoffRovers) {
  if (dropoffRovers < 0)
    throw InputError("splitBand: dropoffRovers must not be negative, got " +
                     std::to_string(dropoffRovers));
  if (dropoffRovers == 0 || band.outer.size() < 3) return {};
  const PartitionOptions defaults;
  const RingSet rings = ringsOf(band);
  const Vec2 home = field.home();
  // Sectors about home, so that every drop-off rover's part touches home; equal-area strips
  // across the band when home is not inside it.
  const bool homeInside = contains(band, home) && distanceToBoundary(band, home) > 0.0;
  PartitionOptions options = defaults;
  options.method = homeInside ? PartitionMethod::Sectors : PartitionMethod::Strips;
  options.heading = 0.0;
  return partitionRings(rings, dropoffRovers, options.method, options, home);
}

RelayLayout relayLayout(const Field& field, int n, const RelayOptions& options) {
  const std::string where = "relay layout of " + field.name();
  const PartitionOptions defaults;
  checkCount(n, field.area(), defaults.swathWidth, field.name());
  if (!(options.bandFraction > 0.0 && options.bandFraction < 1.0))
    throw InputError(where + ": bandFraction must lie in (0, 1), got " +
                     formatNumber(options.bandFraction));
  if (options.dropoffRovers < 0 || (n >= 2 && options.dropoffRovers >= n) ||
      (n == 1 && options.dropoffRovers > 0))
    throw InputError(where + ": dropoffRovers = " + std::to_string(options.dropoffRovers) +
                     " leaves no search rover among " + std::to_string(n));
  if (!options.starts.empty() && options.starts.size() != static_cast<std::size_t>(n))
    throw InputError(where + ": " + std::to_string(options.starts.size()) + " start poses for " +
                     std::to_string(n) + " rovers");
  const RingSet rings = ringsOf(field.region());
  const Vec2 home = field.home();
  const double halfBand =
      std::max(0.5 * options.bandFraction * field.bounds().size().x(), 0.5 * field.zone().side);

  RelayLayout layout;
  layout.dropoffRovers =
      n == 1 ? 0 : (options.dropoffRovers > 0 ? options.dropoffRovers : std::max(1, (n + 1) / 3));
  layout.searchRovers = n - layout.dropoffRovers;
  // slabs: 0 west of the band, 1 the band, 2 east of it
  auto slabs = cutIntoSlabs(rings, Vec2(1.0, 0.0), {home.x() - halfBand, home.x() + halfBand});
  RingSet west;
  RingSet east;
  auto addRings = [](RingSet& to, const PolygonWithHoles& p) {
    const RingSet r = ringsOf(p);
    to.insert(to.end(), r.begin(), r.end());
  };
  for (const auto& p : slabs[0]) addRings(west, p);
  for (const auto& p : slabs[2]) addRings(east, p);
  for (const auto& p : slabs[1]) {  // band pieces cut off from home belong to a search side
    if (layout.band.outer.empty() && contains(p, home)) {
      layout.band = p;
      continue;
    }
    Vec2 mean(0.0, 0.0);
    for (const Vec2& v : p.outer) mean += v;
    addRings(mean.x() / static_cast<double>(p.outer.size()) < home.x() ? west : east, p);
  }
  const PartitionOptions stripOptions = [&] {
    PartitionOptions o;
    o.method = PartitionMethod::Strips;
    o.heading = 0.0;  // cuts along x: every search strip reaches the band
    return o;
  }();
  if (n == 1) {  // one rover searches everything and carries its own cubes home
    layout.searchParts = partitionRings(rings, 1, PartitionMethod::Strips, stripOptions, home);
  } else {
    const double aw = west.empty() ? 0.0 : partition_detail::totalSignedArea(west);
    const double ae = east.empty() ? 0.0 : partition_detail::totalSignedArea(east);
    const int s = layout.searchRovers;
    int nw = 0;
    if (aw > 0.0 && ae > 0.0 && s >= 2)
      nw = std::clamp(static_cast<int>(std::lround(s * aw / (aw + ae))), 1, s - 1);
    else if (aw > 0.0 && (ae <= 0.0 || s == 1))
      nw = s;
    const int ne = s - nw;
    if (s == 1 && aw > 0.0 && ae > 0.0) {  // a single search rover takes both sides
      RingSet both = west;
      both.insert(both.end(), east.begin(), east.end());
      layout.searchParts = partitionRings(both, 1, PartitionMethod::Strips, stripOptions, home);
    } else {
      if (nw > 0)
        layout.searchParts = partitionRings(west, nw, PartitionMethod::Strips, stripOptions, home);
      if (ne > 0) {
        auto eastParts = partitionRings(east, ne, PartitionMethod::Strips, stripOptions, home);
        for (auto& p : eastParts) layout.searchParts.push_back(std::move(p));
      }
    }
    layout.bandParts = splitBand(field, layout.band, layout.dropoffRovers);
  }
  for (std::size_t i = 0; i < layout.searchParts.size(); ++i) {
    layout.searchParts[i].index = static_cast<int>(i);
    layout.searchParts[i].rover = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < layout.bandParts.size(); ++i) {
    layout.bandParts[i].index = static_cast<int>(i);
    layout.bandParts[i].rover = layout.searchRovers + static_cast<int>(i);
  }
  if (!options.starts.empty()) {  // roles by least total travel over all parts
    std::vector<Part> all = layout.searchParts;
    all.insert(all.end(), layout.bandParts.begin(), layout.bandParts.end());
    assignRovers(all, options.starts);
    for (std::size_t i = 0; i < layout.searchParts.size(); ++i)
      layout.searchParts[i].rover = all[i].rover;
    for (std::size_t i = 0; i < layout.bandParts.size(); ++i)
      layout.bandParts[i].rover = all[layout.searchParts.size() + i].rover;
  }
  return layout;
}

}  // namespace swarmplan
