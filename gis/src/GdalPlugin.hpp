#pragma once
// The interface between swarmplan_gis and the GDAL plugin (libswarmplan_gdal.so, a module:
// gis/CMakeLists.txt). The loader (GdalLoader.cpp) opens it with dlopen the first time a
// GDAL-format field is read, so that GDAL and the hundred shared libraries it pulls in are not
// loaded by every command. Both sides are built from this tree by the same compiler, so the
// entry point may pass C++ objects; it lets no exception out and says what went wrong in
// `error` instead.

#include <string>

#include "swarmplan/maps/FieldGeometry.hpp"

namespace swarmplan {

/// The entry point's symbol name and its results.
inline constexpr const char* kGdalReadSymbol = "swarmplan_gdal_read_field";
inline constexpr int kGdalReadOk = 0;
inline constexpr int kGdalReadInputError = 1;  ///< bad input: `error` is the InputError's text
inline constexpr int kGdalReadFailed = 2;      ///< anything else: `error` says what

/// Reads `path` (layer and feature as in GdalFieldReader.hpp) into `out`.
using GdalReadField = int (*)(const char* path, const char* layer, const char* feature,
                              FieldGeometry* out, std::string* error) noexcept;

}  // namespace swarmplan
