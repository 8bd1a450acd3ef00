# swarmplan-sim-ros: the kinematic simulator publishing its rovers on ROS 1 topics (through the
# ROS layer's SimLink and ClockLink; no ROS header here).
add_executable(swarmplan-sim-ros main.cpp SimRosBridge.cpp)
target_include_directories(swarmplan-sim-ros PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmplan-sim-ros PRIVATE swarmplan_ros swarmplan::sim CLI11::CLI11
                      nlohmann_json::nlohmann_json)
swarmplan_target_options(swarmplan-sim-ros)
