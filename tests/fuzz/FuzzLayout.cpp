// Fuzz harness: the competition layout readers (scenario/Layout.hpp), a Gazebo world file and a
// kind,x,y[,yaw,size] CSV, as `swarmplan layout FILE` and `sim --layout FILE` read them. What
// a reader accepts must write back as CSV and read back to the same objects, and its cubes
// and rocks must be placeable (or refused) on the default arena.
#include "FuzzInput.hpp"
#include "swarmplan/scenario/Layout.hpp"
#include "swarmplan/scenario/Scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  const std::string text = fuzz::text(data, size);
  for (const bool sdf : {true, false}) {
    Layout layout;
    if (!fuzz::readsOrRefuses([&] {
          layout = sdf ? parseSdfLayout(text, "fuzz.world") : parseCsvLayout(text, "fuzz.csv");
        }))
      continue;
    Layout back;
    fuzz::require(fuzz::readsOrRefuses([&] { back = parseCsvLayout(layoutCsv(layout), "back"); }),
                  "a layout's CSV reads back");
    fuzz::require(
        back.cubes.size() == layout.cubes.size() && back.rocks.size() == layout.rocks.size(),
        "the CSV keeps every cube and rock");
    (void)fuzz::readsOrRefuses([&] {
      const Scenario arena;
      const Field field = withLayoutRocks(arena.buildField(), layout, LayoutParams{});
      (void)layoutCubes(layout, field, LayoutParams{}, arena.world.cubes.size);
    });
  }
  return 0;
}
