# Input/output of plans: plan.json and plan.geojson, the six export formats (one source file
# each) with their readers, and the local tangent plane between field metres and WGS84.
# ENU <-> WGS84: GeographicLib, used only in src/LocalTangentPlane.cpp.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

add_library(swarmplan_formats
  src/LocalTangentPlane.cpp
  src/Datum.cpp
  src/FormatDetail.cpp
  src/FormatJson.cpp
  src/Export.cpp
  src/GeoJson.cpp
  src/QgcPlan.cpp
  src/QgcWpl.cpp
  src/Kml.cpp
  src/Csv.cpp
  src/RosPath.cpp
  src/PlanJson.cpp
)
add_library(swarmplan::formats ALIAS swarmplan_formats)
target_include_directories(swarmplan_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmplan_formats PUBLIC swarmplan::planners
                      PRIVATE nlohmann_json::nlohmann_json yaml-cpp ${GeographicLib_LIBRARIES})
target_include_directories(swarmplan_formats SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
swarmplan_target_options(swarmplan_formats)
