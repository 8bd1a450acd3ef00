#pragma once
// The GDAL adapter: a field polygon from any vector format GDAL reads (Shapefile, GeoPackage,
// KMZ, ...), with its CRS. GDAL types and headers stay in GdalFieldReader.cpp, built as a
// plugin (libswarmplan_gdal.so) that this function loads with dlopen on its first call: no
// other command loads GDAL. The plugin is looked for at $SWARMPLAN_GDAL_PLUGIN when set, else
// where the build put it; when it cannot be loaded the call throws InputError saying so.
// The result is a FieldGeometry in WGS84 longitude, latitude (every
// geographic or projected CRS with linear units is transformed to WGS84 by GDAL/PROJ), or in
// local metres for a local (engineering) CRS in metres.
//
// Layer and feature: `layer` empty takes the first layer with a polygon; digits take that
// 0-based layer, anything else the layer of that name. `feature` as in FieldGeometry.hpp
// (0-based position in the layer, or the value of its "name" attribute). Holes from the
// polygon's inner rings. Errors are InputErrors naming the path (no CRS or an unknown one, a
// projected CRS without linear units, no polygon, GDAL's own message when it cannot open).
// Thread-safe: GDAL's error handler is pushed per call (thread-local in GDAL).

#include <string>

#include "swarmplan/maps/FieldGeometry.hpp"

namespace swarmplan {

[[nodiscard]] FieldGeometry readGdalFieldGeometry(const std::string& path, const std::string& layer,
                                                  const std::string& feature);

}  // namespace swarmplan
