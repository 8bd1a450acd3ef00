// Fuzz harness: plan.json (planners/plan/Plan.hpp planFromJson), as `export`, `view` and the
// rover driver read it. A plan that is read must write and read again to the same text.
#include "FuzzInput.hpp"
#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/planners/plan/Plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmplan;
  Plan plan;
  if (!fuzz::readsOrRefuses([&] { plan = planFromJson(fuzz::text(data, size), "plan.json"); }))
    return 0;
  const std::string written = planToJson(plan);
  Plan again;
  fuzz::require(fuzz::readsOrRefuses([&] { again = planFromJson(written, "rewritten"); }),
                "a plan that was read reads again once written");
  fuzz::require(planToJson(again) == written, "a rewritten plan writes the same text");
  return 0;
}
