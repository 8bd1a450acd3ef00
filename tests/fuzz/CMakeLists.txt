# libFuzzer harnesses, one per reader of outside data (docs/RELIABILITY.md). Built alone, with
# clang, by `cmake -S . -B build-fuzz -DSWARMPLAN_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++`
# (scripts/fuzz does it): the top CMakeLists.txt then builds nothing but this folder.
# Each harness links only the sources its reader needs, compiled here with the sanitizers:
# no CGAL, no OMPL, no GDAL, no simulator.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SWARMPLAN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(tinyxml2 REQUIRED)

set(root ${PROJECT_SOURCE_DIR})
set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_compile_options(-g -O1 -Wall -Wextra ${fuzz_sanitizers} -fsanitize=fuzzer-no-link)

# fuzz_library(NAME SOURCES... [LINK libs...]): the sources compiled for the harnesses.
function(fuzz_library name)
  cmake_parse_arguments(arg "" "" "SOURCES;LINK" ${ARGN})
  add_library(${name} STATIC ${arg_SOURCES})
  target_link_libraries(${name} PUBLIC ${arg_LINK})
endfunction()

fuzz_library(fuzzing_maps
  SOURCES ${root}/maps/src/Geometry.cpp ${root}/maps/src/Field.cpp ${root}/maps/src/Arena.cpp
          ${root}/maps/src/Parameters.cpp ${root}/maps/src/FieldIO.cpp
          ${root}/maps/src/KmlFieldReader.cpp ${root}/maps/src/SharedMap.cpp
          ${root}/maps/src/CoverageGrid.cpp
  LINK Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp octomap octomath)
target_include_directories(fuzzing_maps PUBLIC ${root}/maps/include)

# plan.json and the datum: the plan's types and text, without the planners.
fuzz_library(fuzzing_plan
  SOURCES ${root}/formats/src/PlanJson.cpp ${root}/planners/src/plan/PlanNames.cpp
          ${root}/formats/src/Export.cpp ${root}/formats/src/Datum.cpp
          ${root}/formats/src/FormatDetail.cpp ${root}/formats/src/FormatJson.cpp
          ${root}/formats/src/GeoJson.cpp ${root}/formats/src/QgcPlan.cpp
          ${root}/formats/src/QgcWpl.cpp ${root}/formats/src/Kml.cpp ${root}/formats/src/Csv.cpp
          ${root}/formats/src/RosPath.cpp ${root}/formats/src/LocalTangentPlane.cpp
  LINK fuzzing_maps ${GeographicLib_LIBRARIES})
target_include_directories(fuzzing_plan PUBLIC ${root}/planners/include ${root}/formats/include)
target_include_directories(fuzzing_plan SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})

# Scenario files and parameter tables, resolved without the strategies (tests/fuzz/README.md).
fuzz_library(fuzzing_scenario
  SOURCES ${root}/scenario/src/Scenario.cpp ${root}/scenario/src/ScenarioResolver.cpp
          ${root}/scenario/src/WorldParams.cpp ${root}/scenario/src/WorldProfiles.cpp
          ${root}/scenario/src/CubeDistribution.cpp ${root}/swarm/src/BehaviourParams.cpp
          ${root}/swarm/src/BaseCodeParams.cpp ${root}/swarm/src/MapWriter.cpp
          ${root}/scenario/src/LayoutReader.cpp ${root}/scenario/src/LayoutPlacement.cpp
          ${root}/scenario/src/LayoutClusters.cpp ${root}/scenario/src/XmlTree.cpp
          ${root}/planners/src/strategies/StrategyRegistry.cpp
  LINK fuzzing_plan tinyxml2::tinyxml2)
target_include_directories(fuzzing_scenario PUBLIC ${root}/scenario/include ${root}/swarm/include)

fuzz_library(fuzzing_experiment SOURCES ${root}/apps/experiment/src/RunsCsv.cpp LINK fuzzing_scenario)
target_include_directories(fuzzing_experiment PUBLIC ${root}/apps/experiment/include
                           ${root}/sim/include ${root}/apps/render/include)

fuzz_library(fuzzing_mavlink
  SOURCES ${root}/apps/rover/mavlink/src/MavlinkFrame.cpp
          ${root}/apps/rover/mavlink/src/MavlinkMessages.cpp
          ${root}/apps/rover/mavlink/src/MissionUploader.cpp
  LINK fuzzing_maps)
target_include_directories(fuzzing_mavlink PUBLIC ${root}/apps/rover/mavlink/include
                           ${root}/planners/include ${root}/formats/include)

fuzz_library(fuzzing_bus SOURCES ${root}/apps/rover/ros/BusCodec.cpp LINK fuzzing_maps)
target_include_directories(fuzzing_bus PUBLIC ${root}/apps/rover/ros ${root}/swarm/include)

# swarmplan_fuzzer(fuzz_NAME SOURCE LIBRARY): one harness, run by scripts/fuzz over
# tests/fuzz/corpus/NAME (and tests/fuzz/NAME.dict when there is one).
function(swarmplan_fuzzer name source library)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library})
  target_link_options(${name} PRIVATE ${fuzz_sanitizers} -fsanitize=fuzzer)
endfunction()

swarmplan_fuzzer(fuzz_geojson_field FuzzGeoJsonField.cpp fuzzing_maps)
swarmplan_fuzzer(fuzz_yaml_field FuzzYamlField.cpp fuzzing_maps)
swarmplan_fuzzer(fuzz_kml_field FuzzKmlField.cpp fuzzing_maps)
swarmplan_fuzzer(fuzz_octomap FuzzOctoMap.cpp fuzzing_maps)
swarmplan_fuzzer(fuzz_plan_json FuzzPlanJson.cpp fuzzing_plan)
swarmplan_fuzzer(fuzz_scenario_file FuzzScenarioFile.cpp fuzzing_scenario)
swarmplan_fuzzer(fuzz_layout FuzzLayout.cpp fuzzing_scenario)
swarmplan_fuzzer(fuzz_cli_strings FuzzCliStrings.cpp fuzzing_scenario)
swarmplan_fuzzer(fuzz_runs_csv FuzzRunsCsv.cpp fuzzing_experiment)
swarmplan_fuzzer(fuzz_mavlink FuzzMavlink.cpp fuzzing_mavlink)
swarmplan_fuzzer(fuzz_bus_codec FuzzBusCodec.cpp fuzzing_bus)
