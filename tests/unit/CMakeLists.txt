# One gtest executable per module; every *.cpp in tests/unit/<module>/ belongs to it.
foreach(module maps planners formats gis swarm scenario sim render mavlink experiment)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(sources)
    if(module STREQUAL "render")
      set(SWARMPLAN_TEST_LIBS swarmplan::render)
    elseif(module STREQUAL "planners")
      # plan.json is the plan tests' equality oracle (determinism, round trip)
      set(SWARMPLAN_TEST_LIBS swarmplan::planners swarmplan::formats)
    elseif(module STREQUAL "gis")
      set(SWARMPLAN_TEST_LIBS swarmplan::gis swarmplan::formats)
    elseif(module STREQUAL "experiment")
      set(SWARMPLAN_TEST_LIBS swarmplan::experiment)
    else()
      set(SWARMPLAN_TEST_LIBS swarmplan::${module})
    endif()
    swarmplan_test(test_${module} ${sources})
  endif()
endforeach()
# The World's components (sim/src/world/) are internal to sim; their tests include them.
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
# The exporters' golden files (regenerated only on purpose: tests/unit/formats/ExportTest.cpp).
target_compile_definitions(test_formats PRIVATE
                           SWARMPLAN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/formats/golden")
