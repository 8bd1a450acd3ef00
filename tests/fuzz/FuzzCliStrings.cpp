// Fuzz harness: the strings the CLI parses itself. The first byte picks which: `--param
// NAME=VALUE` on a scenario's parameter table (ParameterTable::set), `--datum LAT,LON[,ALT]`
// (parseDatum) or `--fail ROVER@SECONDS` (parseRoverFailure). What is accepted must hold.
#include <cmath>

#include "FuzzInput.hpp"
#include "swarmplan/formats/LocalTangentPlane.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/scenario/RoverFailure.hpp"
#include "swarmplan/scenario/Scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  using fuzz::require;
  if (size == 0) return 0;
  const std::string text = fuzz::text(data + 1, size - 1);
  switch (data[0] % 3) {
    case 0: {
      Scenario scenario;
      ParameterTable table;
      scenario.describe(table);
      (void)fuzz::readsOrRefuses([&] {
        const auto [name, value] = splitAssignment(text);
        table.set(name, value);
        // What was set reads back as text that sets the same value.
        const std::string once = table.get(name);
        table.set(name, once);
        require(table.get(name) == once, "a parameter's text sets the same value again");
      });
      break;
    }
    case 1:
      (void)fuzz::readsOrRefuses([&] {
        const Datum d = parseDatum(text);
        require(std::abs(d.latitude) <= 90.0 && std::abs(d.longitude) <= 180.0 &&
                    std::isfinite(d.altitude),
                "a datum is a place on the WGS84 ellipsoid");
      });
      break;
    default:
      (void)fuzz::readsOrRefuses([&] {
        const RoverFailure f = parseRoverFailure(text);
        require(f.rover >= 0 && std::isfinite(f.at) && f.at >= 0.0,
                "a failure names a rover and a time >= 0");
      });
  }
  return 0;
}
