include(GoogleTest)

# swarmplan_test(<name> <sources...>): one gtest executable per module, discovered by ctest.
function(swarmplan_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${SWARMPLAN_TEST_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Tests that read the repository's own files (examples/, docs/) find it here, not from
  # __FILE__ (which ccache's base_dir may make relative).
  target_compile_definitions(${name} PRIVATE SWARMPLAN_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
  swarmplan_target_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(soak)
add_subdirectory(browser)

# The ROS 1 adapters: unit tests that need no master, and end-to-end tests that start their own
# rosmaster on a free loopback port and run swarmplan-sim-ros and swarmplan-rover against it.
if(SWARMPLAN_WITH_ROS)
  file(GLOB rover_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/rover/*.cpp)
  list(FILTER rover_unit_sources EXCLUDE REGEX "RosMessagesTest\\.cpp$")
  set(SWARMPLAN_TEST_LIBS swarmplan_ros)
  swarmplan_test(test_rover ${rover_unit_sources})
  # The ROS layer's own test is C++17, as that layer is (apps/rover/ros/RosWire.hpp).
  set(SWARMPLAN_TEST_LIBS swarmplan_ros_link)
  swarmplan_test(test_rover_messages ${CMAKE_CURRENT_SOURCE_DIR}/unit/rover/RosMessagesTest.cpp)
  set_target_properties(test_rover_messages PROPERTIES CXX_STANDARD 17)
  file(GLOB ros_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/ros/test_*.sh)
  foreach(script ${ros_scripts})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME ros.${name}
             COMMAND bash ${script} $<TARGET_FILE:swarmplan-sim-ros> $<TARGET_FILE:swarmplan-rover>
                     $<TARGET_FILE:swarmplan> ${CMAKE_CURRENT_BINARY_DIR}/ros/${name})
    set_tests_properties(ros.${name} PROPERTIES LABELS "integration;ros" TIMEOUT 180)
  endforeach()
endif()
