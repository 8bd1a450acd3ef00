# GDAL (Debian's libgdal-dev) stays in one file, GdalFieldReader.cpp, built as a plugin that
# swarmplan_gis loads with dlopen only when a Shapefile, GeoPackage or KMZ field is read:
# libgdal pulls in about a hundred shared libraries, whose loading and relocation were most of
# every command's start (docs/PERFORMANCE.md). The plugin links no swarmplan library (headers
# only: the field's plain types and InputError), so it needs no position-independent copy of
# them; --no-undefined makes a missing symbol a link error, not a dlopen one.
find_package(GDAL REQUIRED)
add_library(swarmplan_gdal MODULE src/GdalFieldReader.cpp)
target_include_directories(swarmplan_gdal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                           ${PROJECT_SOURCE_DIR}/maps/include)
target_link_libraries(swarmplan_gdal PRIVATE GDAL::GDAL Eigen3::Eigen)
target_link_options(swarmplan_gdal PRIVATE -Wl,--no-undefined)
set_target_properties(swarmplan_gdal PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                VISIBILITY_INLINES_HIDDEN ON)
swarmplan_target_options(swarmplan_gdal)

# Fields for planning: dispatch by format, WGS84 checks, projection about a datum; and the
# plugin's loader (the plugin is built with whatever links this library).
add_library(swarmplan_gis src/GeographicField.cpp src/GdalLoader.cpp)
add_library(swarmplan::gis ALIAS swarmplan_gis)
target_include_directories(swarmplan_gis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarmplan_gis PUBLIC swarmplan::maps PRIVATE swarmplan::formats
                      ${CMAKE_DL_LIBS})
target_compile_definitions(swarmplan_gis
                           PRIVATE SWARMPLAN_GDAL_PLUGIN_PATH="$<TARGET_FILE:swarmplan_gdal>")
add_dependencies(swarmplan_gis swarmplan_gdal)
swarmplan_target_options(swarmplan_gis)
