// readGdalFieldGeometry: loads the GDAL plugin (GdalPlugin.hpp) on the first call and reads
// through it. dlopen happens once per process; later calls reuse the handle (or the error).
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>

#include "GdalPlugin.hpp"
#include "swarmplan/gis/GdalFieldReader.hpp"
#include "swarmplan/maps/Errors.hpp"

#ifndef SWARMPLAN_GDAL_PLUGIN_PATH
#error "SWARMPLAN_GDAL_PLUGIN_PATH: gis/CMakeLists.txt defines it as the plugin's build path"
#endif

namespace swarmplan {

namespace {

struct Plugin {
  GdalReadField read = nullptr;
  std::string error;  ///< why it could not be loaded, when read is null
};

const Plugin& plugin() {
  static const Plugin loaded = [] {
    Plugin p;
    const char* fromEnvironment = std::getenv("SWARMPLAN_GDAL_PLUGIN");
    const std::string path = fromEnvironment != nullptr && *fromEnvironment != '\0'
                                 ? fromEnvironment
                                 : SWARMPLAN_GDAL_PLUGIN_PATH;
    // RTLD_LOCAL: GDAL's symbols stay out of the process's global namespace. Never closed.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      p.error = "cannot load GDAL's adapter " + path + " (" + (why ? why : "dlopen failed") +
                "; set SWARMPLAN_GDAL_PLUGIN to libswarmplan_gdal.so)";
      return p;
    }
    void* symbol = dlsym(handle, kGdalReadSymbol);
    if (symbol == nullptr) {
      p.error = path + " is not swarmplan's GDAL adapter (no " + kGdalReadSymbol + ")";
      return p;
    }
    p.read = reinterpret_cast<GdalReadField>(symbol);
    return p;
  }();
  return loaded;
}

}  // namespace

FieldGeometry readGdalFieldGeometry(const std::string& path, const std::string& layer,
                                    const std::string& feature) {
  const Plugin& p = plugin();
  if (p.read == nullptr) throw InputError(path + ": " + p.error);
  FieldGeometry out;
  std::string error;
  const int result = p.read(path.c_str(), layer.c_str(), feature.c_str(), &out, &error);
  if (result == kGdalReadOk) return out;
  if (result == kGdalReadInputError) throw InputError(error);
  throw std::runtime_error(path + ": GDAL: " + error);
}

}  // namespace swarmplan
