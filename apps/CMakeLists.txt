# Drawing (cairo stays inside render/src).
add_library(swarmplan_render
  render/src/Canvas.cpp
  render/src/RunPicture.cpp
  render/src/PlanPicture.cpp
  render/src/SweepPlots.cpp
  render/src/CoveragePicture.cpp
  render/src/LayoutPicture.cpp
)
add_library(swarmplan::render ALIAS swarmplan_render)
target_include_directories(swarmplan_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render/include)
target_link_libraries(swarmplan_render PUBLIC swarmplan::sim PRIVATE PkgConfig::CAIRO)
swarmplan_target_options(swarmplan_render)

# The replay viewer (docs/VIEWER.md): pages that embed the web files of viewer/web/, which
# cmake/EmbedViewer.cmake turns into a source at build time.
find_package(ZLIB REQUIRED)
set(viewer_web_files
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/web/page.html
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/web/viewer.css
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/web/data.js
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/web/draw.js
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/web/run.js
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/web/plan.js
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/web/sweep.js
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/web/main.js
)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer/ViewerAssets.cpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/viewer
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer/ViewerAssets.cpp
          "-DFILES=${viewer_web_files}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedViewer.cmake
  DEPENDS ${viewer_web_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedViewer.cmake
  COMMENT "Embedding the replay viewer's web files"
  VERBATIM)
add_library(swarmplan_viewer
  viewer/src/PageColumns.cpp
  viewer/src/TraceTable.cpp
  viewer/src/ReplayFile.cpp
  viewer/src/ViewerPages.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer/ViewerAssets.cpp
)
add_library(swarmplan::viewer ALIAS swarmplan_viewer)
target_include_directories(swarmplan_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/viewer/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/viewer/src)
target_link_libraries(swarmplan_viewer PUBLIC swarmplan::sim swarmplan::planners swarmplan::formats
                      PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
swarmplan_target_options(swarmplan_viewer)

# The experiment runner (`swarmplan sweep`): grid, runs.csv, worker threads, MPI ranks,
# statistics. MPI is optional at build time; its types stay in experiment/src/Cluster.cpp.
find_package(MPI COMPONENTS CXX QUIET)
add_library(swarmplan_experiment
  experiment/src/Statistics.cpp
  experiment/src/SweepGrid.cpp
  experiment/src/RunsCsv.cpp
  experiment/src/RunPool.cpp
  experiment/src/Cluster.cpp
  experiment/src/Sweep.cpp
  experiment/src/SweepSummary.cpp
  experiment/src/TerminalProgress.cpp
)
add_library(swarmplan::experiment ALIAS swarmplan_experiment)
target_include_directories(swarmplan_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/experiment/include)
find_package(Threads REQUIRED)
target_link_libraries(swarmplan_experiment PUBLIC swarmplan::sim swarmplan::render Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json)
if(MPI_CXX_FOUND)
  target_link_libraries(swarmplan_experiment PRIVATE MPI::MPI_CXX)
  set_source_files_properties(experiment/src/Cluster.cpp PROPERTIES COMPILE_DEFINITIONS SWARMPLAN_HAVE_MPI)
  message(STATUS "swarmplan sweep: MPI found (${MPI_CXX_LIBRARIES})")
else()
  message(STATUS "swarmplan sweep: MPI not found; sweeps run on threads only")
endif()
swarmplan_target_options(swarmplan_experiment)

# The CLI: thin commands that parse, wire, run and write.
add_library(swarmplan_cli STATIC
  swarmplan/SimCommand.cpp
  swarmplan/StrategiesCommand.cpp
  swarmplan/ScenariosCommand.cpp
  swarmplan/PartitionCommand.cpp
  swarmplan/ExportCommand.cpp
  swarmplan/SweepCommand.cpp
  swarmplan/MapCommand.cpp
  swarmplan/PathCommand.cpp
  swarmplan/ViewCommand.cpp
  swarmplan/LayoutCommand.cpp
  swarmplan/OutputDir.cpp
  swarmplan/StagedFiles.cpp
  swarmplan/FieldOptions.cpp
)
target_include_directories(swarmplan_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/swarmplan)
target_link_libraries(swarmplan_cli PUBLIC swarmplan::experiment swarmplan::render swarmplan::viewer swarmplan::sim swarmplan::planners
                      swarmplan::formats swarmplan::gis
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
# summary.json and --version report the project's version.
target_compile_definitions(swarmplan_cli PUBLIC SWARMPLAN_VERSION="${PROJECT_VERSION}")
swarmplan_target_options(swarmplan_cli)

add_executable(swarmplan swarmplan/main.cpp)
target_link_libraries(swarmplan PRIVATE swarmplan_cli)
swarmplan_target_options(swarmplan)

# The rover driver. MAVLink (our own encoder, no package) is a library so that tests link it.
add_library(swarmplan_mavlink
  rover/mavlink/src/MavlinkFrame.cpp
  rover/mavlink/src/MavlinkMessages.cpp
  rover/mavlink/src/MissionItems.cpp
  rover/mavlink/src/MissionUploader.cpp
  rover/mavlink/src/UdpLink.cpp
)
add_library(swarmplan::mavlink ALIAS swarmplan_mavlink)
target_include_directories(swarmplan_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/rover/mavlink/include)
target_link_libraries(swarmplan_mavlink PUBLIC swarmplan::formats)
swarmplan_target_options(swarmplan_mavlink)

# ROS 1 (optional; ./scripts/test builds it): the rover driver's ROS modes and the simulator on
# ROS. Plain pkg-config, never find_package(catkin) (docs/ROVER_DRIVER.md).
pkg_check_modules(ROS1 QUIET IMPORTED_TARGET roscpp nav_msgs geometry_msgs std_msgs sensor_msgs)
find_file(SWARMPLAN_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
find_path(SWARMPLAN_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
find_program(SWARMPLAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(swarmplan_ros_default OFF)
if(ROS1_FOUND AND SWARMPLAN_GENCPP AND SWARMPLAN_GENCPP_TEMPLATES AND SWARMPLAN_PYTHON)
  set(swarmplan_ros_default ON)
endif()
option(SWARMPLAN_WITH_ROS "Build the ROS 1 rover driver modes and swarmplan-sim-ros"
       ${swarmplan_ros_default})
if(SWARMPLAN_WITH_ROS)
  if(NOT swarmplan_ros_default)
    message(FATAL_ERROR "SWARMPLAN_WITH_ROS needs roscpp and the message packages (pkg-config) "
                        "and gencpp: run scripts/install-deps")
  endif()
  add_subdirectory(rover/ros)
  add_subdirectory(simros)
endif()

# swarmplan-rover: one dispatcher over its modes.
add_executable(swarmplan-rover rover/main.cpp rover/MavlinkMode.cpp)
target_link_libraries(swarmplan-rover PRIVATE swarmplan::mavlink swarmplan::maps CLI11::CLI11)
if(SWARMPLAN_WITH_ROS)
  target_link_libraries(swarmplan-rover PRIVATE swarmplan_ros)
  target_compile_definitions(swarmplan-rover PRIVATE SWARMPLAN_WITH_ROS)
endif()
target_include_directories(swarmplan-rover PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/rover)
swarmplan_target_options(swarmplan-rover)
