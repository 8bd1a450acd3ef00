# The ROS 1 adapters (the only place ROS appears): C++ headers generated from apps/rover/msg by
# gencpp at build time, and the library both swarmplan-rover and swarmplan-sim-ros link.
set(SWARMPLAN_MSG_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/msg_include)
set(generated_headers)
foreach(pkg swarmie_msgs swarmplan_msgs)
  file(GLOB msgs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../msg/${pkg}/*.msg)
  foreach(msg ${msgs})
    get_filename_component(name ${msg} NAME_WE)
    set(header ${SWARMPLAN_MSG_INCLUDE}/${pkg}/${name}.h)
    add_custom_command(
      OUTPUT ${header}
      COMMAND ${SWARMPLAN_PYTHON} ${SWARMPLAN_GENCPP} ${msg} -p ${pkg}
              -o ${SWARMPLAN_MSG_INCLUDE}/${pkg} -e ${SWARMPLAN_GENCPP_TEMPLATES}
      DEPENDS ${msg}
      COMMENT "gencpp ${pkg}/${name}.msg"
      VERBATIM)
    list(APPEND generated_headers ${header})
  endforeach()
endforeach()
add_custom_target(swarmplan_ros_messages DEPENDS ${generated_headers})
pkg_check_modules(ROSGRAPH_MSGS REQUIRED IMPORTED_TARGET rosgraph_msgs)

# ROS's headers are not ours to keep warning-free under -Wpedantic -Werror.
foreach(target PkgConfig::ROS1 PkgConfig::ROSGRAPH_MSGS)
  get_target_property(ros_includes ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set_target_properties(${target} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES
                                             "${ros_includes}")
endforeach()

# The ROS layer: every file that includes a ROS header. ROS 1's generated messages do not
# compile as C++20 (std::allocator<void>::rebind is gone), so this layer is C++17 and talks to
# swarmplan only through the plain structs of RosWire.hpp (its headers include no swarmplan
# library header; TopicProfile.hpp and maps' Errors.hpp are C++17-clean).
add_library(swarmplan_ros_link STATIC
  TopicProfile.cpp
  RosNode.cpp
  RosMessages.cpp
  RoverLink.cpp
  SimLink.cpp
  BusLink.cpp
  MasterWatch.cpp
)
set_target_properties(swarmplan_ros_link PROPERTIES CXX_STANDARD 17)
add_dependencies(swarmplan_ros_link swarmplan_ros_messages)
target_include_directories(swarmplan_ros_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/maps/include)
target_include_directories(swarmplan_ros_link SYSTEM PUBLIC ${SWARMPLAN_MSG_INCLUDE})
target_link_libraries(swarmplan_ros_link PUBLIC PkgConfig::ROS1 PkgConfig::ROSGRAPH_MSGS)
swarmplan_target_options(swarmplan_ros_link)

# The C++20 side: RoverIO and Bus over the links, the safety rules, the driver's modes.
add_library(swarmplan_ros STATIC
  DriverParams.cpp
  SkidMapping.cpp
  CommandGuard.cpp
  ClockWatchdog.cpp
  BusCodec.cpp
  RosRoverIO.cpp
  RosBus.cpp
  DriverSetup.cpp
  DriverLoop.cpp
  PlanMode.cpp
  StrategyMode.cpp
)
target_include_directories(swarmplan_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmplan_ros PUBLIC swarmplan_ros_link swarmplan::scenario swarmplan::planners swarmplan::formats)
swarmplan_target_options(swarmplan_ros)
