# The scenario and the assembly of a run (docs/ARCHITECTURE.md): what a run is a function of,
# the levels of its parameters, and the one way a swarm's controllers are built. Below both the
# simulator and the rover driver, so that the robot never links the simulator.
add_library(swarmplan_scenario
  src/CubeDistribution.cpp
  src/LayoutClusters.cpp
  src/LayoutPlacement.cpp
  src/LayoutReader.cpp
  src/RoverAssembly.cpp
  src/Scenario.cpp
  src/ScenarioResolver.cpp
  src/WorldParams.cpp
  src/WorldProfiles.cpp
  # tinyxml2 stays inside XmlTree.cpp (the Gazebo world files of Layout.hpp).
  src/XmlTree.cpp
)
add_library(swarmplan::scenario ALIAS swarmplan_scenario)
target_include_directories(swarmplan_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmplan_scenario PUBLIC swarmplan::swarm swarmplan::planners swarmplan::maps
                      PRIVATE yaml-cpp tinyxml2::tinyxml2)
swarmplan_target_options(swarmplan_scenario)
