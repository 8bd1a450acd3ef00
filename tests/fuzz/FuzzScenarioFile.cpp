// Fuzz harness: scenario files (scenario/Scenario.hpp parseScenarioSource), resolved and
// validated as `swarmplan sim --scenario F.yaml` does before a run (without the strategy
// registry, which would link every strategy and CGAL: strategy.* names are not checked here).
#include "FuzzInput.hpp"
#include "swarmplan/scenario/Scenario.hpp"
#include "swarmplan/scenario/ScenarioResolver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  const std::string text = fuzz::text(data, size);
  ScenarioSource source;
  if (!fuzz::readsOrRefuses(
          [&] { source = parseScenarioSource(text, "/nonexistent-fuzz-folder/fuzz.yaml"); }))
    return 0;
  (void)fuzz::readsOrRefuses([&] { (void)resolveScenario(source, ScenarioOverrides{}, nullptr); });
  return 0;
}
