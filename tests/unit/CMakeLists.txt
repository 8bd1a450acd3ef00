# One gtest executable per module; every *.cpp in tests/unit/<module>/ belongs to it.
foreach(module maps planners gis swarm scenario sim render mavlink experiment)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(sources)
    if(module STREQUAL "render")
      set(SWARMPLAN_TEST_LIBS swarmplan::render)
    elseif(module STREQUAL "gis")
      set(SWARMPLAN_TEST_LIBS swarmplan::gis swarmplan::planners)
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
# The exporters' golden files (regenerated only on purpose: tests/unit/planners/ExportTest.cpp).
target_compile_definitions(test_planners PRIVATE
                           SWARMPLAN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/planners/golden")
