add_library(swarmplan_maps
  src/Geometry.cpp
  src/Field.cpp
  src/Arena.cpp
  src/Parameters.cpp
  src/FieldIO.cpp
  src/KmlFieldReader.cpp
  src/SharedMap.cpp
  src/CoverageGrid.cpp
  src/Random.cpp
)
add_library(swarmplan::maps ALIAS swarmplan_maps)
target_include_directories(swarmplan_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmplan_maps PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json yaml-cpp
                      # OctoMap stays inside SharedMap.cpp.
                      octomap octomath)
swarmplan_target_options(swarmplan_maps)
