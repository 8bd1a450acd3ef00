// Layout files (Layout.hpp): Gazebo world files (SDF) over the XmlTree adapter, and CSV rows.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

#include "XmlTree.hpp"
#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"
#include "swarmplan/maps/WorkLimits.hpp"
#include "swarmplan/scenario/Layout.hpp"

namespace swarmplan {

void LayoutParams::describe(ParameterTable& t, const std::string& p) {
  t.add(p + "rock_width", &rockWidth, "m",
        "a layout rock's footprint across the model's x axis (rock_barrier mesh)", 1e-3, 1e3);
  t.add(p + "rock_length", &rockLength, "m",
        "a layout rock's footprint along the model's y axis, its long side", 1e-3, 1e3);
  t.add(p + "same_spot", &sameSpot, "m", "two layout cubes closer than this are on one spot", 0.0,
        10.0);
}

namespace {

std::optional<double> parseNumber(const std::string& text) {
  double v = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool digitsOnly(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

enum class ModelKind { Cube, Rock, Ignored, Unknown };

/// The kind of a model by its name: at<N> cubes, rock_barrier[_<N>] rocks, the ground plane
/// and the sun (Gazebo's light model) ignored.
ModelKind kindOfName(const std::string& name, bool fromUri) {
  if (name.size() > 2 && name.compare(0, 2, "at") == 0 && digitsOnly(name.substr(2)))
    return ModelKind::Cube;
  if (fromUri && name == "at") return ModelKind::Cube;
  const std::string rock = "rock_barrier";
  if (name == rock) return ModelKind::Rock;
  if (name.size() > rock.size() + 1 && name.compare(0, rock.size() + 1, rock + "_") == 0 &&
      digitsOnly(name.substr(rock.size() + 1)))
    return ModelKind::Rock;
  if (name == "ground_plane" || name == "sun") return ModelKind::Ignored;
  return ModelKind::Unknown;
}

struct Model {
  std::string name;
  ModelKind kind = ModelKind::Unknown;
  Pose2 pose;
};

class SdfReader {
 public:
  explicit SdfReader(std::string source) : source_(std::move(source)) {}

  Layout read(const std::string& text) {
    const XmlElement root = parseXml(text, source_);
    if (root.name != "sdf") fail(root, "the root element is <" + root.name + ">, not <sdf>");
    const XmlElement* world = nullptr;
    for (const XmlElement& c : root.children) {
      if (c.name != "world") continue;
      if (world != nullptr) fail(c, "more than one <world>; a layout is one world");
      world = &c;
    }
    if (world == nullptr) fail(root, "no <world> element");

    std::vector<Model> models;
    std::map<std::string, std::size_t> byName;
    auto add = [&](const XmlElement& e, Model m) {
      if (byName.count(m.name)) fail(e, "two models named '" + m.name + "'");
      byName[m.name] = models.size();
      models.push_back(std::move(m));
    };
    const XmlElement* state = nullptr;
    for (const XmlElement& c : world->children) {
      if (c.name == "model") {
        add(c, inlineModel(c));
      } else if (c.name == "include") {
        add(c, includedModel(c));
      } else if (c.name == "state") {
        state = &c;  // the last one wins, as Gazebo applies them in order
      }
    }
    // Gazebo applies the state on load: its insertions and deletions, then its poses.
    std::vector<bool> deleted(models.size(), false);
    if (state != nullptr) {
      for (const XmlElement& c : state->children) {
        if (c.name == "insertions") {
          for (const XmlElement& m : c.children)
            if (m.name == "model") {
              add(m, inlineModel(m));
              deleted.push_back(false);
            }
        } else if (c.name == "deletions") {
          for (const XmlElement& n : c.children)
            if (n.name == "name") {
              const auto it = byName.find(n.text);
              if (it != byName.end()) deleted[it->second] = true;
            }
        }
      }
      for (const XmlElement& c : state->children) {
        if (c.name != "model") continue;
        const std::string* name = c.attribute("name");
        if (name == nullptr) continue;
        const auto it = byName.find(*name);
        // A state pose of a model the world does not declare places nothing (as in Gazebo).
        if (it == byName.end()) continue;
        if (const XmlElement* pose = c.child("pose")) models[it->second].pose = parsePose(*pose);
      }
    }

    Layout layout;
    layout.source = source_;
    for (std::size_t i = 0; i < models.size(); ++i) {
      if (deleted[i]) continue;
      const Model& m = models[i];
      LayoutObject o;
      o.name = m.name;
      o.position = m.pose.position;
      o.yaw = m.pose.yaw;
      switch (m.kind) {
        case ModelKind::Cube:
          o.kind = LayoutKind::Cube;
          layout.cubes.push_back(o);
          break;
        case ModelKind::Rock:
          o.kind = LayoutKind::Rock;
          layout.rocks.push_back(o);
          break;
        case ModelKind::Ignored:
          break;
        case ModelKind::Unknown:
          layout.unrecognised.push_back(m.name);
          break;
      }
    }
    return layout;
  }

 private:
  [[noreturn]] void fail(const XmlElement& at, const std::string& what) const {
    throw InputError(source_ + ": line " + std::to_string(at.line) + ": " + what);
  }

  Model inlineModel(const XmlElement& e) const {
    const std::string* name = e.attribute("name");
    if (name == nullptr || name->empty()) fail(e, "a <model> without a name");
    Model m;
    m.name = *name;
    m.kind = kindOfName(m.name, false);
    if (const XmlElement* pose = e.child("pose")) m.pose = parsePose(*pose);
    return m;
  }

  /// <include><uri>model://KIND</uri>[<name>NAME</name>][<pose>...</pose>]</include>: a model
  /// of the uri's kind, named by <name> or else by the uri.
  Model includedModel(const XmlElement& e) const {
    const XmlElement* uri = e.child("uri");
    if (uri == nullptr || uri->text.empty()) fail(e, "an <include> without a <uri>");
    std::string model = uri->text;
    const std::string scheme = "model://";
    if (model.compare(0, scheme.size(), scheme) == 0) model = model.substr(scheme.size());
    while (!model.empty() && model.back() == '/') model.pop_back();
    const std::size_t slash = model.find_last_of('/');
    if (slash != std::string::npos) model = model.substr(slash + 1);
    Model m;
    const XmlElement* name = e.child("name");
    m.name = name != nullptr && !name->text.empty() ? name->text : model;
    m.kind = kindOfName(model, true);
    if (const XmlElement* pose = e.child("pose")) m.pose = parsePose(*pose);
    return m;
  }

  /// "x y z roll pitch yaw" (m, rad); the heading in the plane is the yaw.
  Pose2 parsePose(const XmlElement& e) const {
    for (const char* key : {"frame", "relative_to"}) {
      const std::string* frame = e.attribute(key);
      if (frame != nullptr && !frame->empty())
        fail(e, "a pose relative to frame '" + *frame +
                    "': only world-frame poses are read (frame='' or none)");
    }
    std::istringstream in(e.text);
    std::vector<double> v;
    std::string word;
    while (in >> word) {
      const std::optional<double> x = parseNumber(word);
      if (!x) fail(e, "pose '" + e.text + "': '" + word + "' is not a number");
      v.push_back(*x);
    }
    if (v.size() != 6) fail(e, "pose '" + e.text + "': needs 6 numbers (x y z roll pitch yaw)");
    return Pose2{Vec2(v[0], v[1]), v[5]};
  }

  std::string source_;
};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trimmed(std::string_view(line).substr(
        start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// A layout holds no more cubes and rocks than a generated round may (WorkLimits.hpp): the
/// checks that follow pair every cube with every rock.
Layout withinLimits(Layout layout) {
  if (layout.cubes.size() > static_cast<std::size_t>(limits::kMaxCubes))
    throw InputError(layout.source + ": " + std::to_string(layout.cubes.size()) +
                     " cubes, more than a round may have (" + std::to_string(limits::kMaxCubes) +
                     ", docs/RELIABILITY.md)");
  if (layout.rocks.size() > static_cast<std::size_t>(limits::kMaxRocks))
    throw InputError(layout.source + ": " + std::to_string(layout.rocks.size()) +
                     " rocks, more than a round may have (" + std::to_string(limits::kMaxRocks) +
                     ", docs/RELIABILITY.md)");
  return layout;
}

}  // namespace

Layout parseSdfLayout(const std::string& text, const std::string& source) {
  return withinLimits(SdfReader(source).read(text));
}

Layout parseCsvLayout(const std::string& text, const std::string& source) {
  Layout layout;
  layout.source = source;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = trimmed(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> f = splitCsv(t);
    const bool header = first && f[0] == "kind";
    first = false;
    if (header) continue;
    const std::string where = source + ": line " + std::to_string(lineNo) + ": ";
    if (f.size() < 3 || f.size() > 5)
      throw InputError(where + "expected kind,x,y[,yaw,size], got " + std::to_string(f.size()) +
                       " fields");
    LayoutObject o;
    if (f[0] == "cube") {
      o.kind = LayoutKind::Cube;
    } else if (f[0] == "rock") {
      o.kind = LayoutKind::Rock;
    } else {
      throw InputError(where + "kind '" + f[0] + "' is not cube or rock");
    }
    const char* names[] = {"x", "y", "yaw", "size"};
    double values[4] = {0.0, 0.0, 0.0, 0.0};
    for (std::size_t k = 1; k < f.size(); ++k) {
      if (k >= 3 && f[k].empty()) continue;  // an empty yaw or size: not given
      const std::optional<double> v = parseNumber(f[k]);
      if (!v) throw InputError(where + names[k - 1] + " '" + f[k] + "' is not a number");
      values[k - 1] = *v;
    }
    if (f.size() == 5 && !f[4].empty() && !(values[3] > 0.0))
      throw InputError(where + "size '" + f[4] + "' must be more than 0 m");
    o.name = "line " + std::to_string(lineNo);
    o.position = Vec2(values[0], values[1]);
    o.yaw = values[2];
    o.size = values[3];
    (o.kind == LayoutKind::Cube ? layout.cubes : layout.rocks).push_back(o);
  }
  return withinLimits(std::move(layout));
}

Layout readLayout(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".world" && ext != ".sdf" && ext != ".csv")
    throw InputError(path + ": a layout is a Gazebo world (.world, .sdf) or a CSV file (.csv)");
  const std::string text = readTextFile(path);
  return ext == ".csv" ? parseCsvLayout(text, path) : parseSdfLayout(text, path);
}

std::string layoutCsv(const Layout& layout) {
  // A size column only when some object has one (a CSV that gave sizes reads back the same).
  const auto sized = [](const LayoutObject& o) { return o.size > 0.0; };
  const bool withSize = std::any_of(layout.cubes.begin(), layout.cubes.end(), sized) ||
                        std::any_of(layout.rocks.begin(), layout.rocks.end(), sized);
  std::string out = withSize ? "kind,x,y,yaw,size\n" : "kind,x,y,yaw\n";
  auto row = [&](const char* kind, const LayoutObject& o) {
    // Appended piece by piece: "," + std::string makes GCC 12 warn falsely (-Wrestrict).
    out += kind;
    for (double v : {o.position.x(), o.position.y(), o.yaw}) {
      out += ',';
      out += number(v);
    }
    if (withSize) {
      out += ',';
      if (o.size > 0.0) out += number(o.size);
    }
    out += '\n';
  };
  for (const LayoutObject& o : layout.cubes) row("cube", o);
  for (const LayoutObject& o : layout.rocks) row("rock", o);
  return out;
}

std::string unrecognisedWarning(const Layout& layout) {
  if (layout.unrecognised.empty()) return {};
  std::string names;
  for (const std::string& n : layout.unrecognised) names += (names.empty() ? "" : ", ") + n;
  const std::size_t n = layout.unrecognised.size();
  return layout.source + ": " + std::to_string(n) + (n == 1 ? " model" : " models") +
         " not recognised, left out: " + names;
}

}  // namespace swarmplan
