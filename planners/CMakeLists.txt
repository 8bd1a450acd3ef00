find_package(CGAL REQUIRED)
# ENU <-> WGS84 for the exporters; used only in src/plan/LocalTangentPlane.cpp.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
# OMPL 1.5 has no imported target: its include directory and libraries, used only by
# src/path/PathPlanner.cpp (OMPL types never reach a public header).
find_package(ompl REQUIRED)

# CGAL lives only in the .cpp files listed in SWARMPLAN_CGAL_SOURCES (kept few: they are slow
# to compile).
set(SWARMPLAN_CGAL_SOURCES
  src/partition/Partition.cpp
  src/coverage/InsetSkeleton.cpp
)

add_library(swarmplan_planners
  src/RandomWalkStrategy.cpp
  src/SmssStrategy.cpp
  src/DdsaStrategy.cpp
  src/AnthillStrategy.cpp
  src/CpfaStrategy.cpp
  src/OracleStrategy.cpp
  src/ZoneDetour.cpp
  src/PartitionedStrategy.cpp
  src/PartitionedSweep.cpp
  src/RelayStrategy.cpp
  src/StrategyRegistry.cpp
  src/BuiltinStrategies.cpp
  src/partition/Hungarian.cpp
  src/partition/PartitionCuts.cpp
  src/plan/Plan.cpp
  src/plan/PlanJson.cpp
  src/plan/PlanNames.cpp
  src/plan/Export.cpp
  src/plan/ExportJson.cpp
  src/plan/ExportText.cpp
  src/plan/LocalTangentPlane.cpp
  ${SWARMPLAN_CGAL_SOURCES}
  src/coverage/Coverage.cpp
  src/coverage/CoverageRegion.cpp
  src/coverage/VisibilityRouter.cpp
  src/coverage/Boustrophedon.cpp
  src/coverage/Spiral.cpp
  src/coverage/CoverageCertificate.cpp
  src/path/FreeSpace.cpp
  src/path/PathPlanner.cpp
)
add_library(swarmplan::planners ALIAS swarmplan_planners)
target_include_directories(swarmplan_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmplan_planners PUBLIC swarmplan::maps
                      PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json yaml-cpp
                              ${GeographicLib_LIBRARIES})
target_include_directories(swarmplan_planners SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_include_directories(swarmplan_planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(swarmplan_planners PRIVATE ${OMPL_LIBRARIES})
swarmplan_target_options(swarmplan_planners)

