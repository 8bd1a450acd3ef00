#include "FieldOptions.hpp"

#include <iomanip>
#include <ostream>
#include <sstream>

#include "swarmplan/formats/LocalTangentPlane.hpp"

namespace swarmplan::cli {

void addFieldOptions(CLI::App& cmd, FieldArgs& args) {
  cmd.add_option("--field", args.field,
                 "field preset (see `swarmplan scenarios`) or file: .geojson/.json (WGS84 "
                 "unless marked local metres), .kml, .kmz, .shp, .gpkg, .yaml (docs/FORMATS.md)")
      ->required();
  cmd.add_option("--layer", args.layer,
                 "layer of a Shapefile, GeoPackage or KMZ: a name or 0-based index "
                 "(default: the first with a polygon)");
  cmd.add_option("--feature", args.feature,
                 "feature of a file that holds several: a name or 0-based index "
                 "(default: the first polygon)");
  cmd.add_option("--datum", args.datum,
                 "WGS84 origin LAT,LON[,ALT] of the local frame a geographic field is projected "
                 "onto (default: the field's centroid); stored in plan.json");
}

LoadedField loadFieldArgs(const FieldArgs& args, std::uint64_t seed) {
  FieldLoadOptions options;
  options.layer = args.layer;
  options.feature = args.feature;
  options.seed = seed;
  if (!args.datum.empty()) options.datum = parseDatum(args.datum);
  return loadPlanningField(args.field, options);
}

void printDatum(const LoadedField& field, std::ostream& out) {
  if (!field.datum) return;
  std::ostringstream s;
  s << std::fixed << std::setprecision(9) << field.datum->latitude << ", " << field.datum->longitude
    << std::setprecision(3) << ", " << field.datum->altitude << " m";
  out << "datum: " << s.str() << (field.datumFromCentroid ? " (the field's centroid)" : " (given)")
      << "\n";
}

}  // namespace swarmplan::cli
