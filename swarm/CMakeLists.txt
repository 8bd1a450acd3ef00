add_library(swarmplan_swarm
  src/BehaviourParams.cpp
  src/BaseCodeParams.cpp
  src/BaseCodeController.cpp
  src/BehaviourController.cpp
  src/HomeEstimator.cpp
  src/PoseEstimator.cpp
  src/FrameCalibrator.cpp
  src/WaypointDriver.cpp
  src/PathFollower.cpp
  src/PathNavigator.cpp
  src/MapWriter.cpp
)
add_library(swarmplan::swarm ALIAS swarmplan_swarm)
target_include_directories(swarmplan_swarm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmplan_swarm PUBLIC swarmplan::planners swarmplan::maps)
swarmplan_target_options(swarmplan_swarm)
