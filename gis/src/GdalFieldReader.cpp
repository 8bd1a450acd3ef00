// The only file that includes GDAL: the GDAL plugin (target swarmplan_gdal, a module that
// gis/src/GdalLoader.cpp loads with dlopen when a GDAL-format field is read). Its one entry
// point, swarmplan_gdal_read_field, lets no exception out.
#include "GdalPlugin.hpp"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

namespace {

bool allDigits(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

/// Silences GDAL's stderr for the lifetime of the guard (GDAL's handler stack is per thread);
/// errors are read with CPLGetLastErrorMsg instead.
class QuietGdal {
 public:
  QuietGdal() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
};

std::string lastGdalError() {
  const char* m = CPLGetLastErrorMsg();
  return m != nullptr && *m != '\0' ? std::string(m) : std::string("GDAL cannot read it");
}

bool isPolygonal(const OGRGeometry* g) {
  if (g == nullptr) return false;
  const OGRwkbGeometryType t = wkbFlatten(g->getGeometryType());
  return t == wkbPolygon || t == wkbMultiPolygon;
}

std::string featureName(OGRFeature& f) {
  for (const char* key : {"name", "Name", "NAME"}) {
    const int i = f.GetFieldIndex(key);
    if (i >= 0 && f.IsFieldSetAndNotNull(i)) return f.GetFieldAsString(i);
  }
  return "";
}

Ring ringOf(const OGRLinearRing& r) {
  Ring ring;
  ring.reserve(static_cast<std::size_t>(r.getNumPoints()));
  for (int i = 0; i < r.getNumPoints(); ++i) ring.emplace_back(r.getX(i), r.getY(i));
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

/// How a layer's CRS maps to ours: to WGS84 (with a transformation), or local metres.
struct CrsPlan {
  FieldCrs crs = FieldCrs::Wgs84;
  std::unique_ptr<OGRCoordinateTransformation> toWgs84;
};

/// Why a layer has no CRS: a Shapefile's .prj that GDAL/PROJ could not read says more.
[[noreturn]] void noCrs(const std::string& path, const std::string& where) {
  std::filesystem::path prj(path);
  prj.replace_extension(".prj");
  std::error_code ec;
  if (std::filesystem::exists(prj, ec)) {
    std::ifstream in(prj);
    const std::string wkt((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    OGRSpatialReference srs;
    CPLErrorReset();
    if (srs.importFromWkt(wkt.c_str()) != OGRERR_NONE) {
      const std::string why = lastGdalError();
      if (wkt.find("PROJCS") != std::string::npos && why.find("UNIT") != std::string::npos)
        throw InputError(where + ": projected CRS without linear units in " + prj.string() + " (" +
                         why + "); give the CRS in full (ogr2ogr -a_srs EPSG:...)");
      throw InputError(where + ": unknown CRS in " + prj.string() + " (" + why + ")");
    }
  }
  throw InputError(where +
                   ": unknown CRS (the layer has none; a Shapefile needs its .prj, "
                   "or assign one with ogr2ogr -a_srs)");
}

CrsPlan planCrs(const OGRSpatialReference* layerSrs, const std::string& path,
                const std::string& where) {
  if (layerSrs == nullptr) noCrs(path, where);
  OGRSpatialReference src(*layerSrs);
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  const char* name = src.GetName();
  const std::string crsName = name != nullptr ? name : "unnamed";
  CrsPlan plan;
  if (src.IsLocal()) {
    const char* unit = nullptr;
    const double toMetre = src.GetLinearUnits(&unit);
    if (std::abs(toMetre - 1.0) > 1e-12)
      throw InputError(where + ": local CRS '" + crsName + "' is not in metres");
    plan.crs = FieldCrs::LocalMetres;
    return plan;
  }
  if (src.IsProjected()) {
    // A projected CRS must say its linear unit; GDAL reports metres when WKT names none.
    const OGR_SRSNode* unitNode = src.GetAttrNode("PROJCS|UNIT");
    const char* unit = nullptr;
    const double toMetre = src.GetLinearUnits(&unit);
    if (unitNode == nullptr || unit == nullptr || *unit == '\0' || std::string(unit) == "unknown" ||
        !(toMetre > 0.0))
      throw InputError(where + ": projected CRS '" + crsName +
                       "' without linear units; give the CRS in full (ogr2ogr -a_srs EPSG:...)");
  } else if (!src.IsGeographic()) {
    throw InputError(where + ": unknown CRS '" + crsName +
                     "' (neither geographic nor projected nor local)");
  }
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  plan.toWgs84.reset(OGRCreateCoordinateTransformation(&src, &wgs84));
  if (!plan.toWgs84)
    throw InputError(where + ": cannot transform CRS '" + crsName +
                     "' to WGS84: " + lastGdalError());
  return plan;
}

FieldGeometry readWithGdal(const std::string& path, const std::string& layer,
                           const std::string& feature) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  const QuietGdal quiet;

  std::string openPath = path;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  GDALDatasetUniquePtr ds(GDALDataset::Open(openPath.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
  if (!ds) throw InputError(path + ": not a vector file GDAL can read: " + lastGdalError());
  const int layers = ds->GetLayerCount();
  if (layers == 0) throw InputError(path + ": has no layers");

  OGRLayer* chosenLayer = nullptr;
  if (layer.empty()) {
    for (int i = 0; i < layers && chosenLayer == nullptr; ++i) {
      OGRLayer* l = ds->GetLayer(i);
      l->ResetReading();
      for (auto& f : *l)
        if (isPolygonal(f->GetGeometryRef())) {
          chosenLayer = l;
          break;
        }
    }
    if (chosenLayer == nullptr) throw InputError(path + ": no layer holds a polygon");
  } else if (allDigits(layer)) {
    const long index = std::stol(layer);
    if (index >= layers)
      throw InputError(path + ": layer " + layer + " does not exist (" + std::to_string(layers) +
                       " layers)");
    chosenLayer = ds->GetLayer(static_cast<int>(index));
  } else {
    chosenLayer = ds->GetLayerByName(layer.c_str());
    if (chosenLayer == nullptr) {
      std::string names;
      for (int i = 0; i < layers; ++i)
        names += (i == 0 ? "'" : ", '") + std::string(ds->GetLayer(i)->GetName()) + "'";
      throw InputError(path + ": no layer named '" + layer + "' (layers: " + names + ")");
    }
  }
  const std::string where = path + " layer '" + chosenLayer->GetName() + "'";

  // The feature: by position in the layer, by its name attribute, or the first polygon.
  OGRFeatureUniquePtr chosen;
  long position = 0;
  std::string names;
  chosenLayer->ResetReading();
  for (OGRFeatureUniquePtr f(chosenLayer->GetNextFeature()); f;
       f.reset(chosenLayer->GetNextFeature()), ++position) {
    const bool polygonal = isPolygonal(f->GetGeometryRef());
    bool match = false;
    if (feature.empty())
      match = polygonal;
    else if (allDigits(feature))
      match = std::to_string(position) == feature;
    else
      match = featureName(*f) == feature;
    if (polygonal && !match) names += (names.empty() ? "'" : ", '") + featureName(*f) + "'";
    if (!match) continue;
    if (!polygonal) throw InputError(where + ": feature " + feature + " is not a polygon");
    chosen = std::move(f);
    break;
  }
  if (!chosen) {
    if (feature.empty()) throw InputError(where + ": no polygon feature");
    throw InputError(where + ": no feature " + (allDigits(feature) ? "" : "named ") + "'" +
                     feature + "' (" + std::to_string(position) +
                     " features; polygons: " + (names.empty() ? "none" : names) + ")");
  }

  CrsPlan crs = planCrs(chosenLayer->GetSpatialRef(), path, where);
  std::unique_ptr<OGRGeometry> geometry(chosen->GetGeometryRef()->clone());
  if (crs.toWgs84 && geometry->transform(crs.toWgs84.get()) != OGRERR_NONE)
    throw InputError(where + ": transforming the polygon to WGS84 failed: " + lastGdalError());
  const OGRPolygon* polygon = nullptr;
  if (wkbFlatten(geometry->getGeometryType()) == wkbMultiPolygon) {
    const auto* multi = geometry->toMultiPolygon();
    if (multi->getNumGeometries() != 1)
      throw InputError(where + ": a MultiPolygon of " + std::to_string(multi->getNumGeometries()) +
                       " polygons; a field is one polygon (choose or split it in a GIS tool)");
    polygon = multi->getGeometryRef(0);
  } else {
    polygon = geometry->toPolygon();
  }
  if (polygon->getExteriorRing() == nullptr) throw InputError(where + ": empty polygon");

  FieldGeometry out;
  out.crs = crs.crs;
  out.name = featureName(*chosen);
  if (out.name.empty()) out.name = std::filesystem::path(path).stem().string();
  out.region.outer = ringOf(*polygon->getExteriorRing());
  for (int i = 0; i < polygon->getNumInteriorRings(); ++i)
    out.region.holes.push_back(ringOf(*polygon->getInteriorRing(i)));
  return out;
}

}  // namespace
}  // namespace swarmplan

extern "C" __attribute__((visibility("default"))) int swarmplan_gdal_read_field(
    const char* path, const char* layer, const char* feature, swarmplan::FieldGeometry* out,
    std::string* error) noexcept {
  try {
    *out = swarmplan::readWithGdal(path, layer, feature);
    return swarmplan::kGdalReadOk;
  } catch (const swarmplan::InputError& e) {
    *error = e.what();
    return swarmplan::kGdalReadInputError;
  } catch (const std::exception& e) {
    *error = e.what();
  } catch (...) {
    *error = "unknown error";
  }
  return swarmplan::kGdalReadFailed;
}
