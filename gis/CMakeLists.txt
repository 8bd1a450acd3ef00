# GDAL (Debian's libgdal-dev) stays in its own target and in one file: GdalFieldReader.cpp.
find_package(GDAL REQUIRED)
add_library(swarmplan_gdal src/GdalFieldReader.cpp)
add_library(swarmplan::gdal ALIAS swarmplan_gdal)
target_include_directories(swarmplan_gdal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmplan_gdal PUBLIC swarmplan::maps PRIVATE GDAL::GDAL)
swarmplan_target_options(swarmplan_gdal)

# Fields for planning: dispatch by format, WGS84 checks, projection about a datum.
add_library(swarmplan_gis src/GeographicField.cpp)
add_library(swarmplan::gis ALIAS swarmplan_gis)
target_include_directories(swarmplan_gis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmplan_gis PUBLIC swarmplan::maps PRIVATE swarmplan::formats
                      swarmplan::gdal)
swarmplan_target_options(swarmplan_gis)
