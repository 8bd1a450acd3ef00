# Google Benchmark executables: every bench/*.cpp becomes one, e.g. bench_world.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE benchmark::benchmark swarmplan::sim swarmplan::planners swarmplan::formats)
  swarmplan_target_options(${name})
endforeach()
# `swarmplan sim` end to end runs the CLI's own command in-process.
target_link_libraries(bench_pipeline PRIVATE swarmplan_cli)
