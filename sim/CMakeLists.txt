add_library(swarmplan_sim
  src/PinholeCamera.cpp
  src/CubeLayout.cpp
  src/World.cpp
  src/world/CameraModel.cpp
  src/world/ContactSolver.cpp
  src/world/CubePusher.cpp
  src/world/CubeStore.cpp
  src/world/GripperModel.cpp
  src/world/SonarModel.cpp
  src/world/RaySonarModel.cpp
  src/world/StaticObstacles.cpp
  src/StaticEdgeGrid.cpp
  src/SensorModels.cpp
  src/SimBus.cpp
  src/SimRoverIO.cpp
  src/TraceRecorder.cpp
  src/ReplayRecorder.cpp
  src/InvariantObserver.cpp
  src/Simulation.cpp
  src/WorldCubeOracle.cpp
  src/TickPool.cpp
)
add_library(swarmplan::sim ALIAS swarmplan_sim)
target_include_directories(swarmplan_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(swarmplan_sim PUBLIC Threads::Threads swarmplan::scenario swarmplan::swarm swarmplan::planners swarmplan::maps
)
swarmplan_target_options(swarmplan_sim)
