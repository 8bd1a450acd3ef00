// Fuzz harness: shared map files (maps/SharedMap.hpp SharedMap::parse), .bt (OctoMap binary)
// and .ot (OctoMap full), as `swarmplan map --map` reads them. The first byte picks the kind.
#include "FuzzInput.hpp"
#include "swarmplan/maps/SharedMap.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  if (size == 0) return 0;
  const char* name = (data[0] & 1) != 0 ? "fuzz.ot" : "fuzz.bt";
  (void)fuzz::readsOrRefuses([&] {
    const SharedMap map = SharedMap::parse(fuzz::text(data + 1, size - 1), name);
    fuzz::require(map.resolution() >= 0.001 && map.resolution() <= 100.0,
                  "a map that was read has a resolution in [0.001, 100] m");
  });
  return 0;
}
