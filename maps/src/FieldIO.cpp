#include "swarmplan/maps/FieldIO.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "swarmplan/maps/Arena.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldGeometry.hpp"
#include "swarmplan/maps/WorkLimits.hpp"

namespace swarmplan {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

std::string where(const std::string& source) {
  return source.empty() ? "field" : source;
}

/// The default field name: the file's stem, or "field" for text without a file.
std::string stemOf(const std::string& source) {
  const std::string stem = fs::path(source).stem().string();
  return stem.empty() ? "field" : stem;
}

// ---------------------------------------------------------------- GeoJSON

Vec2 jsonPosition(const Json& j, const std::string& what, const std::string& source) {
  if (!j.is_array() || j.size() < 2)
    throw InputError(where(source) + ": " + what + " is not a position [x, y]");
  for (std::size_t k = 0; k < 2; ++k)
    if (!j[k].is_number())
      throw InputError(where(source) + ": " + what + " has a non-numeric coordinate");
  const Vec2 p(j[0].get<double>(), j[1].get<double>());
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
    throw InputError(where(source) + ": " + what + " has a non-finite coordinate");
  return p;
}

Ring jsonRing(const Json& j, std::size_t index, const std::string& source) {
  const std::string what = "ring " + std::to_string(index + 1);
  if (!j.is_array()) throw InputError(where(source) + ": " + what + " is not an array");
  if (j.size() < 4)
    throw InputError(where(source) + ": " + what + " has " + std::to_string(j.size()) +
                     " positions, a closed ring needs at least 4");
  Ring ring;
  ring.reserve(j.size());
  for (std::size_t k = 0; k < j.size(); ++k)
    ring.push_back(jsonPosition(j[k], what + " position " + std::to_string(k + 1), source));
  if (ring.front() != ring.back())
    throw InputError(where(source) + ": " + what + " is not closed (first != last position)");
  ring.pop_back();
  return ring;
}

PolygonWithHoles jsonPolygon(const Json& geometry, const std::string& source) {
  if (!geometry.is_object() || !geometry.contains("type") || !geometry["type"].is_string())
    throw InputError(where(source) + ": geometry has no string \"type\"");
  const std::string type = geometry["type"].get<std::string>();
  if (type != "Polygon")
    throw InputError(where(source) + ": geometry type is '" + type + "', expected Polygon");
  if (!geometry.contains("coordinates") || !geometry["coordinates"].is_array())
    throw InputError(where(source) + ": Polygon has no \"coordinates\" array");
  const Json& rings = geometry["coordinates"];
  if (rings.empty()) throw InputError(where(source) + ": Polygon has no rings");
  PolygonWithHoles polygon;
  polygon.outer = jsonRing(rings[0], 0, source);
  for (std::size_t i = 1; i < rings.size(); ++i)
    polygon.holes.push_back(jsonRing(rings[i], i, source));
  return polygon;
}

CollectionZone jsonZone(const Json& z, const std::string& source) {
  if (!z.is_object()) throw InputError(where(source) + ": property zone is not an object");
  CollectionZone zone;
  for (const auto& [key, value] : z.items()) {
    if (key == "centre" || key == "center") {
      zone.centre = jsonPosition(value, "zone.centre", source);
    } else if (key == "side") {
      if (!value.is_number()) throw InputError(where(source) + ": zone.side is not a number");
      zone.side = value.get<double>();
    } else {
      throw InputError(where(source) + ": unknown key 'zone." + key + "'");
    }
  }
  return zone;
}

// ---------------------------------------------------------------- YAML

double yamlNumber(const YAML::Node& n, const std::string& what, const std::string& source) {
  if (!n.IsScalar()) throw InputError(where(source) + ": " + what + " is not a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw InputError(where(source) + ": " + what + " is not finite");
    return v;
  } catch (const YAML::Exception&) {
    throw InputError(where(source) + ": " + what + " '" + n.Scalar() + "' is not a number");
  }
}

Vec2 yamlPoint(const YAML::Node& n, const std::string& what, const std::string& source) {
  if (!n.IsSequence() || n.size() != 2)
    throw InputError(where(source) + ": " + what + " is not a point [x, y]");
  return {yamlNumber(n[0], what + " x", source), yamlNumber(n[1], what + " y", source)};
}

Ring yamlRing(const YAML::Node& n, const std::string& what, const std::string& source) {
  if (!n.IsSequence()) throw InputError(where(source) + ": " + what + " is not a list of points");
  Ring ring;
  for (std::size_t k = 0; k < n.size(); ++k)
    ring.push_back(yamlPoint(n[k], what + " point " + std::to_string(k + 1), source));
  if (ring.size() < 3) throw InputError(where(source) + ": " + what + " has fewer than 3 points");
  return ring;  // a repeated closing point is allowed; Field::create drops it
}

/// Flattens a nested mapping into dotted names with scalar values.
void flatten(const YAML::Node& n, const std::string& prefix,
             std::vector<std::pair<std::string, std::string>>& out, const std::string& source) {
  for (const auto& kv : n) {
    const std::string name = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      flatten(kv.second, name + ".", out, source);
    } else if (kv.second.IsScalar()) {
      out.emplace_back(name, kv.second.Scalar());
    } else {
      throw InputError(where(source) + ": key '" + name + "' must be a number or a mapping");
    }
  }
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

const ArenaPreset* findPreset(const std::string& name) {
  for (const ArenaPreset& p : arenaPresets())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

FieldGeometry parseGeoJsonGeometry(const std::string& text, const std::string& source,
                                   const std::string& feature, FieldCrs unmarked) {
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError(where(source) + ": malformed JSON: " + e.what());
  }
  if (!doc.is_object() || !doc.contains("type") || !doc["type"].is_string())
    throw InputError(where(source) + ": not a GeoJSON object (no string \"type\")");

  const std::string type = doc["type"].get<std::string>();
  const Json* geometry = nullptr;
  const Json* properties = nullptr;
  auto isPolygonal = [](const Json& g) {
    return g.is_object() &&
           (g.value("type", Json()) == "Polygon" || g.value("type", Json()) == "MultiPolygon");
  };
  auto isPolygonFeature = [&](const Json& f) {
    return f.is_object() && f.value("type", Json()) == "Feature" && f.contains("geometry") &&
           isPolygonal(f["geometry"]);
  };
  auto featureName = [](const Json& f) -> std::string {
    if (!f.contains("properties") || !f["properties"].is_object()) return "";
    const Json& p = f["properties"];
    return p.contains("name") && p["name"].is_string() ? p["name"].get<std::string>() : "";
  };
  if (!feature.empty() && type != "FeatureCollection")
    throw InputError(where(source) + ": feature '" + feature +
                     "' chosen, but the document is a single " + type);
  if (type == "Polygon" || type == "MultiPolygon") {
    geometry = &doc;
  } else if (type == "Feature") {
    if (!doc.contains("geometry") || !doc["geometry"].is_object())
      throw InputError(where(source) + ": Feature has no geometry");
    geometry = &doc["geometry"];
    if (doc.contains("properties")) properties = &doc["properties"];
  } else if (type == "FeatureCollection") {
    if (!doc.contains("features") || !doc["features"].is_array())
      throw InputError(where(source) + ": FeatureCollection has no \"features\" array");
    const Json& features = doc["features"];
    const Json* chosen = nullptr;
    if (feature.empty()) {
      for (const Json& f : features)
        if (isPolygonFeature(f)) {
          chosen = &f;
          break;
        }
      if (chosen == nullptr)
        throw InputError(where(source) + ": FeatureCollection has no Polygon feature");
    } else if (std::all_of(feature.begin(), feature.end(),
                           [](unsigned char c) { return std::isdigit(c) != 0; })) {
      const std::size_t index = std::stoul(feature);
      if (index >= features.size())
        throw InputError(where(source) + ": feature " + feature + " does not exist (" +
                         std::to_string(features.size()) + " features)");
      chosen = &features[index];
      if (!isPolygonFeature(*chosen))
        throw InputError(where(source) + ": feature " + feature + " is not a Polygon");
    } else {
      std::string names;
      for (const Json& f : features) {
        if (!isPolygonFeature(f)) continue;
        if (featureName(f) == feature) {
          chosen = &f;
          break;
        }
        if (!names.empty()) names += ", ";
        names.append("'").append(featureName(f)).append("'");
      }
      if (chosen == nullptr)
        throw InputError(where(source) + ": no Polygon feature named '" + feature +
                         "' (polygon features: " + (names.empty() ? "none" : names) + ")");
    }
    geometry = &(*chosen)["geometry"];
    if (chosen->contains("properties")) properties = &(*chosen)["properties"];
  } else {
    throw InputError(where(source) + ": GeoJSON type '" + type +
                     "' is not Polygon, Feature or FeatureCollection");
  }
  if (properties != nullptr && !properties->is_null() && !properties->is_object())
    throw InputError(where(source) + ": Feature properties is not an object");
  if (properties != nullptr && properties->is_null()) properties = nullptr;

  // The frame: "frame" at the top level or in the feature's properties, or a legacy "crs".
  std::optional<FieldCrs> crs;
  auto frameFrom = [&](const Json& holder, const std::string& what) {
    if (!holder.contains("frame")) return;
    const Json& f = holder["frame"];
    const std::string value = f.is_string() ? f.get<std::string>() : f.dump();
    FieldCrs c = FieldCrs::Wgs84;
    if (value == "local-metres")
      c = FieldCrs::LocalMetres;
    else if (value == "wgs84")
      c = FieldCrs::Wgs84;
    else
      throw InputError(where(source) + ": " + what + " '" + value +
                       "' is not 'local-metres' or 'wgs84'");
    if (crs && *crs != c)
      throw InputError(where(source) + ": the document and its feature disagree on the frame");
    crs = c;
  };
  frameFrom(doc, "frame");
  if (properties != nullptr) frameFrom(*properties, "properties.frame");
  if (doc.contains("crs") && !doc["crs"].is_null()) {
    const Json& c = doc["crs"];
    std::string name;
    if (c.is_object() && c.contains("properties") && c["properties"].is_object() &&
        c["properties"].contains("name") && c["properties"]["name"].is_string())
      name = c["properties"]["name"].get<std::string>();
    static const std::set<std::string> wgs84 = {"urn:ogc:def:crs:OGC:1.3:CRS84",
                                                "urn:ogc:def:crs:OGC::CRS84",
                                                "urn:ogc:def:crs:EPSG::4326",
                                                "EPSG:4326",
                                                "CRS84",
                                                "OGC:CRS84"};
    if (!wgs84.count(name))
      throw InputError(where(source) + ": unknown CRS '" + (name.empty() ? c.dump() : name) +
                       "' (this reader takes WGS84 longitude, latitude as RFC 7946 says, or "
                       "local metres marked \"frame\": \"local-metres\"; reproject with "
                       "ogr2ogr -t_srs EPSG:4326)");
    if (crs && *crs != FieldCrs::Wgs84)
      throw InputError(where(source) + ": crs says WGS84, frame says local metres");
    crs = FieldCrs::Wgs84;
  }

  FieldGeometry out;
  out.crs = crs.value_or(unmarked);
  if (geometry->value("type", Json()) == "MultiPolygon") {
    if (!geometry->contains("coordinates") || !(*geometry)["coordinates"].is_array())
      throw InputError(where(source) + ": MultiPolygon has no \"coordinates\" array");
    const Json& polygons = (*geometry)["coordinates"];
    if (polygons.size() != 1)
      throw InputError(where(source) + ": MultiPolygon of " + std::to_string(polygons.size()) +
                       " polygons; a field is one polygon (choose or split it in a GIS tool)");
    out.region = jsonPolygon({{"type", "Polygon"}, {"coordinates", polygons[0]}}, source);
  } else {
    out.region = jsonPolygon(*geometry, source);
  }
  out.name = stemOf(source);
  if (properties != nullptr) {
    if (properties->contains("zone")) out.zone = jsonZone((*properties)["zone"], source);
    if (properties->contains("name")) {
      if (!(*properties)["name"].is_string())
        throw InputError(where(source) + ": property name is not a string");
      out.name = (*properties)["name"].get<std::string>();
    }
  }
  return out;
}

Field localField(const FieldGeometry& geometry, const std::string& source) {
  if (geometry.crs != FieldCrs::LocalMetres)
    throw InputError(where(source) +
                     ": the field is in WGS84 longitude, latitude; this command needs local "
                     "metres (mark the file \"frame\": \"local-metres\", or plan it with "
                     "swarmplan partition, which projects it about a datum)");
  return Field::createWithOptionalZone(geometry.name, geometry.region, geometry.zone, source);
}

Field parseGeoJsonField(const std::string& text, const std::string& source) {
  return localField(parseGeoJsonGeometry(text, source, "", FieldCrs::LocalMetres), source);
}

namespace {
Field parseYamlFieldNode(const std::string& text, const std::string& source,
                         const std::string& baseDir, std::uint64_t seed);
}  // namespace

Field parseYamlField(const std::string& text, const std::string& source, const std::string& baseDir,
                     std::uint64_t seed) {
  try {
    return parseYamlFieldNode(text, source, baseDir, seed);
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp throws past the explicit checks (a mapping used as a key, ...).
    throw InputError(where(source) + ": " + e.what());
  }
}

namespace {
Field parseYamlFieldNode(const std::string& text, const std::string& source,
                         const std::string& baseDir, std::uint64_t seed) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(where(source) + ": malformed YAML: " + e.what());
  }
  if (!root.IsMap()) throw InputError(where(source) + ": a field must be a YAML mapping");

  static const std::set<std::string> known = {"preset", "arena", "geojson", "outer",
                                              "holes",  "zone",  "name"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) throw InputError(where(source) + ": unknown key '" + key + "'");
  }
  const int kinds = static_cast<int>(root["preset"].IsDefined()) +
                    static_cast<int>(root["geojson"].IsDefined()) +
                    static_cast<int>(root["outer"].IsDefined());
  if (kinds != 1)
    throw InputError(where(source) + ": give exactly one of 'preset', 'geojson' or 'outer'");
  auto onlyWith = [&](const char* key, const char* with) {
    if (root[key].IsDefined() && !root[with].IsDefined())
      throw InputError(where(source) + ": key '" + key + "' needs '" + with + "'");
  };
  onlyWith("arena", "preset");
  onlyWith("holes", "outer");
  if (root["zone"].IsDefined() && root["preset"].IsDefined())
    throw InputError(where(source) +
                     ": key 'zone' does not apply to a preset (use arena.zone_side)");

  std::string name;
  if (root["name"].IsDefined()) {
    if (!root["name"].IsScalar()) throw InputError(where(source) + ": name is not a string");
    name = root["name"].Scalar();
  }

  if (root["preset"].IsDefined()) {
    const std::string presetName = root["preset"].Scalar();
    const ArenaPreset* preset = nullptr;
    try {
      preset = &arenaPreset(presetName);
    } catch (const UnknownNameError& e) {
      throw UnknownNameError(where(source) + ": preset: " + e.what());
    }
    ArenaParams arena = preset->arena;
    if (root["arena"].IsDefined()) {
      if (!root["arena"].IsMap())
        throw InputError(where(source) + ": arena must be a mapping of arena parameters");
      ParameterTable table;
      arena.describe(table, "");
      std::vector<std::pair<std::string, std::string>> values;
      flatten(root["arena"], "", values, source);
      for (const auto& [key, value] : values) {
        if (!table.has(key)) throw InputError(where(source) + ": unknown key 'arena." + key + "'");
        try {
          table.set(key, value);
        } catch (const InputError& e) {
          throw InputError(where(source) + ": arena." + key + ": " + e.what());
        }
      }
    }
    return buildArena(arena, seed, name.empty() ? preset->name : name);
  }

  if (name.empty()) name = stemOf(source);
  if (root["geojson"].IsDefined()) {
    if (!root["geojson"].IsScalar())
      throw InputError(where(source) + ": geojson must be a file name");
    fs::path path = root["geojson"].Scalar();
    if (path.is_relative() && !baseDir.empty()) path = fs::path(baseDir) / path;
    std::string text;
    try {
      text = readTextFile(path.string());
    } catch (const InputError& e) {
      throw InputError(where(source) + ": geojson: " + e.what());
    }
    const FieldGeometry geometry = parseGeoJsonGeometry(text, path.string(), "", FieldCrs::Wgs84);
    Field inner = localField(geometry, path.string());
    CollectionZone zone = inner.hasZone() ? inner.zone() : CollectionZone{};
    if (root["zone"].IsDefined()) {
      const YAML::Node z = root["zone"];
      if (!z.IsMap()) throw InputError(where(source) + ": zone must be a mapping");
      for (const auto& kv : z) {
        const std::string key = kv.first.as<std::string>();
        if (key != "centre" && key != "center" && key != "side")
          throw InputError(where(source) + ": unknown key 'zone." + key + "'");
      }
      if (z["centre"].IsDefined()) zone.centre = yamlPoint(z["centre"], "zone.centre", source);
      if (z["center"].IsDefined()) zone.centre = yamlPoint(z["center"], "zone.center", source);
      if (z["side"].IsDefined()) zone.side = yamlNumber(z["side"], "zone.side", source);
    }
    return Field::create(root["name"].IsDefined() ? name : inner.name(), inner.region(), zone,
                         source);
  }

  PolygonWithHoles region;
  region.outer = yamlRing(root["outer"], "outer", source);
  if (root["holes"].IsDefined()) {
    const YAML::Node holes = root["holes"];
    if (!holes.IsSequence()) throw InputError(where(source) + ": holes must be a list of rings");
    for (std::size_t i = 0; i < holes.size(); ++i)
      region.holes.push_back(yamlRing(holes[i], "hole " + std::to_string(i + 1), source));
  }
  // A YAML field without a zone key has the rules' 1 m zone at the origin.
  CollectionZone zone;
  if (root["zone"].IsDefined()) {
    const YAML::Node z = root["zone"];
    if (!z.IsMap()) throw InputError(where(source) + ": zone must be a mapping");
    for (const auto& kv : z) {
      const std::string key = kv.first.as<std::string>();
      if (key == "centre" || key == "center")
        zone.centre = yamlPoint(kv.second, "zone." + key, source);
      else if (key == "side")
        zone.side = yamlNumber(kv.second, "zone.side", source);
      else
        throw InputError(where(source) + ": unknown key 'zone." + key + "'");
    }
  }
  return Field::create(std::move(name), std::move(region), zone, source);
}
}  // namespace

Field readFieldFile(const std::string& path, std::uint64_t seed) {
  const std::string ext = lowerExtension(path);
  if (ext == ".geojson" || ext == ".json")
    return localField(parseGeoJsonGeometry(readTextFile(path), path, "", FieldCrs::Wgs84), path);
  if (ext == ".yaml" || ext == ".yml") {
    const std::string dir = fs::path(path).parent_path().string();
    return parseYamlField(readTextFile(path), path, dir, seed);
  }
  throw InputError(path + ": unknown field file extension '" + ext +
                   "' (expected .geojson, .json, .yaml or .yml)");
}

Field loadField(const std::string& presetOrPath, std::uint64_t seed) {
  if (const ArenaPreset* preset = findPreset(presetOrPath))
    return buildArena(preset->arena, seed, preset->name);
  if (!fs::exists(presetOrPath)) {
    std::string names;
    for (const ArenaPreset& p : arenaPresets()) names += (names.empty() ? "" : ", ") + p.name;
    throw UnknownNameError("'" + presetOrPath + "' is neither a field preset (" + names +
                           ") nor a readable file");
  }
  return readFieldFile(presetOrPath, seed);
}

std::string fieldToGeoJson(const Field& field) {
  auto ring = [](const Ring& r) {
    Json out = Json::array();
    for (const Vec2& p : r) out.push_back({p.x(), p.y()});
    if (!r.empty()) out.push_back({r.front().x(), r.front().y()});
    return out;
  };
  Json coordinates = Json::array();
  coordinates.push_back(ring(field.outer()));
  for (const Ring& h : field.holes()) coordinates.push_back(ring(h));
  Json properties = {{"name", field.name()}, {"frame", "local-metres"}};
  if (field.hasZone())
    properties["zone"] = {{"centre", {field.zone().centre.x(), field.zone().centre.y()}},
                          {"side", field.zone().side}};
  Json feature = {
      {"type", "Feature"},
      {"properties", properties},
      {"geometry", {{"type", "Polygon"}, {"coordinates", coordinates}}},
  };
  return feature.dump(1) + "\n";
}

std::string readTextFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading: " + std::strerror(errno));
  const auto tooLarge = [&] {
    return InputError(path + ": larger than " + std::to_string(limits::kMaxInputFileBytes >> 20) +
                      " MiB, the most an input file may hold");
  };
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && fs::is_regular_file(path, ec) && size > limits::kMaxInputFileBytes) throw tooLarge();
  // Read in blocks so that a pipe or a growing file is held to the same limit.
  std::string text;
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    text.append(block, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limits::kMaxInputFileBytes) throw tooLarge();
  }
  if (in.bad()) throw InputError(path + ": read failed");
  return text;
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  // The temporary sits in the target's folder so that rename() never crosses file systems.
  std::string tmpl = path + ".tmp.XXXXXX";
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw InputError(path + ": cannot create a temporary file: " + std::strerror(errno));
  auto fail = [&](const std::string& what) {
    const int err = errno;
    ::unlink(tmpl.c_str());
    throw InputError(path + ": " + what + ": " + std::strerror(err));
  };
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write failed");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // mkstemp creates the file 0600; outputs are meant to be shared, so make them 0644.
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
    ::close(fd);
    fail("flush failed");
  }
  if (::close(fd) != 0) fail("close failed");
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) fail("rename failed");
}

}  // namespace swarmplan
