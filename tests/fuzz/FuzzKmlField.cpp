// Fuzz harness: KML fields (maps/FieldGeometry.hpp parseKmlGeometry), then the local field a
// geometry in metres would make of it.
#include "FuzzInput.hpp"
#include "swarmplan/maps/FieldGeometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  const std::string text = fuzz::text(data, size);
  for (const char* feature : {"", "0", "field"}) {
    FieldGeometry geometry;
    if (!fuzz::readsOrRefuses([&] { geometry = parseKmlGeometry(text, "fuzz.kml", feature); }))
      continue;
    fuzz::require(geometry.crs == FieldCrs::Wgs84, "a KML geometry is WGS84");
    geometry.crs = FieldCrs::LocalMetres;
    (void)fuzz::readsOrRefuses([&] { (void)localField(geometry, "fuzz.kml"); });
  }
  return 0;
}
