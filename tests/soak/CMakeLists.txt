# The soak (docs/RELIABILITY.md, "Soak"): soak_rounds runs random rounds under the invariant
# checker; scripts/soak runs thousands of them, ctest one cycle of every strategy x behaviour x
# profile (64 consecutive seeds).
add_executable(soak_rounds soak_rounds.cpp)
target_link_libraries(soak_rounds PRIVATE swarmplan::sim)
swarmplan_target_options(soak_rounds)
add_test(NAME integration.soak
         COMMAND soak_rounds --first-seed 1 --rounds 64 --max-rovers 20 --rover-seconds 600)
set_tests_properties(integration.soak PROPERTIES LABELS integration TIMEOUT 120)
