// Fuzz harness: YAML fields (maps/FieldIO.hpp parseYamlField), as `--field F.yaml` reads them.
// Relative `geojson:` paths are taken from a folder that does not exist.
#include "FuzzInput.hpp"
#include "swarmplan/maps/FieldIO.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  const std::string text = fuzz::text(data, size);
  (void)fuzz::readsOrRefuses(
      [&] { (void)parseYamlField(text, "fuzz.yaml", "/nonexistent-fuzz-folder", 7); });
  return 0;
}
