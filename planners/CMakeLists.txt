find_package(CGAL REQUIRED)
# OMPL 1.5 has no imported target: its include directory and libraries, used only by
# src/path/PathPlanner.cpp (OMPL types never reach a public header).
find_package(ompl REQUIRED)

# CGAL lives only in the .cpp files listed in SWARMPLAN_CGAL_SOURCES (kept few: they are slow
# to compile).
set(SWARMPLAN_CGAL_SOURCES
  src/partition/PartitionArrangement.cpp
  src/partition/PartitionCertificate.cpp
  src/coverage/InsetSkeleton.cpp
)

add_library(swarmplan_planners
  src/strategies/RandomWalkStrategy.cpp
  src/strategies/SmssStrategy.cpp
  src/strategies/DdsaStrategy.cpp
  src/strategies/AnthillStrategy.cpp
  src/strategies/CpfaStrategy.cpp
  src/strategies/OracleStrategy.cpp
  src/strategies/ZoneDetour.cpp
  src/strategies/PartitionedStrategy.cpp
  src/strategies/PartitionedSweep.cpp
  src/strategies/RelayStrategy.cpp
  src/strategies/StrategyRegistry.cpp
  src/strategies/BuiltinStrategies.cpp
  src/partition/Hungarian.cpp
  src/partition/PartitionCuts.cpp
  src/partition/Partition.cpp
  src/partition/Repartition.cpp
  src/partition/PartitionMemo.cpp
  src/partition/RelayLayout.cpp
  src/plan/Plan.cpp
  src/plan/PlanNames.cpp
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
                      PRIVATE CGAL::CGAL)
target_include_directories(swarmplan_planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(swarmplan_planners PRIVATE ${OMPL_LIBRARIES})
swarmplan_target_options(swarmplan_planners)

