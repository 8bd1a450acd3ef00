# End-to-end tests of the `swarmplan` CLI: each *.sh is run with the binary's path and a scratch
# directory, and must exit 0.
file(GLOB scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sh)
foreach(script ${scripts})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME integration.${name}
           COMMAND bash ${script} $<TARGET_FILE:swarmplan> ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(integration.${name} PROPERTIES LABELS integration TIMEOUT 300)
endforeach()

# swarmplan-rover --mavlink against a fake vehicle written in Python from the MAVLink spec
# (an independent encoder: every frame the driver sends must re-encode byte for byte).
add_test(NAME integration.mavlink_upload
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_upload.py $<TARGET_FILE:swarmplan>
                 $<TARGET_FILE:swarmplan-rover> ${CMAKE_CURRENT_BINARY_DIR}/mavlink_upload)
set_tests_properties(integration.mavlink_upload PROPERTIES LABELS integration TIMEOUT 300)

# Every strategy x {1, 3, 6, 20} rovers x the three distributions: a short round with every cube
# accounted for. A gtest executable, but an integration test (Release only: it is long under
# the sanitizers).
add_executable(test_strategy_matrix StrategyMatrixTest.cpp)
target_link_libraries(test_strategy_matrix PRIVATE GTest::gtest_main swarmplan::sim)
target_include_directories(test_strategy_matrix PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
swarmplan_target_options(test_strategy_matrix)
gtest_discover_tests(test_strategy_matrix DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)

# The oracle's totals over the same seeds against every other strategy's (whole rounds).
add_executable(test_oracle_bound OracleBoundTest.cpp)
target_link_libraries(test_oracle_bound PRIVATE GTest::gtest_main swarmplan::sim)
swarmplan_target_options(test_oracle_bound)
gtest_discover_tests(test_oracle_bound DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)

# The shared map holds no rovers: a rock-free arena's map ends with obstacle cells at the walls
# only, and bigger swarms do not collect less (whole rounds).
add_executable(test_ghost_free_map GhostFreeMapTest.cpp)
target_link_libraries(test_ghost_free_map PRIVATE GTest::gtest_main swarmplan::sim)
swarmplan_target_options(test_ghost_free_map)
gtest_discover_tests(test_ghost_free_map DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)
