// Fuzz harness: GeoJSON fields (maps/FieldIO.hpp, maps/FieldGeometry.hpp), as `--field
// F.geojson` reads them: local metres, WGS84 geometry, a feature by index and by name.
#include "FuzzInput.hpp"
#include "swarmplan/maps/FieldGeometry.hpp"
#include "swarmplan/maps/FieldIO.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  const std::string text = fuzz::text(data, size);
  (void)fuzz::readsOrRefuses([&] { (void)parseGeoJsonField(text, "fuzz.geojson"); });
  for (const char* feature : {"", "1", "north"})
    (void)fuzz::readsOrRefuses(
        [&] { (void)parseGeoJsonGeometry(text, "fuzz.geojson", feature, FieldCrs::Wgs84); });
  return 0;
}
