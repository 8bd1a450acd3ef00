#include "swarmplan/viewer/ViewerPages.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "PageColumns.hpp"
#include "ReplayColumns.hpp"
#include "TraceTable.hpp"
#include "ViewerAssets.hpp"
#include "swarmplan/formats/PlanFile.hpp"
#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::viewer {

namespace {

using Json = nlohmann::json;

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// JSON that may sit inside a <script> element: "</" never appears in it.
std::string scriptJson(const Json& j) {
  std::string text = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

Json ringJson(const Ring& ring) {
  Json out = Json::array();
  for (const Vec2& p : ring) out.push_back({p.x(), p.y()});
  return out;
}

Json fieldJson(const Field& field) {
  Json holes = Json::array();
  for (const Ring& h : field.holes()) holes.push_back(ringJson(h));
  return {{"outer", ringJson(field.outer())},
          {"holes", holes},
          {"zone",
           {{"centre", {field.zone().centre.x(), field.zone().centre.y()}},
            {"side", field.zone().side}}}};
}

/// The page: the template with its placeholders filled in one pass (inserted text is never
/// searched again).
std::string assemble(const std::string& title, const Json& meta, const std::string& blob) {
  std::string script;
  for (const char* name : {"data.js", "draw.js", "run.js", "plan.js", "sweep.js", "main.js"}) {
    script += viewerAsset(name);
    script += '\n';
  }
  if (script.find("</script") != std::string::npos)
    throw std::logic_error("viewer script contains </script");
  const std::string_view page = viewerAsset("page.html");
  const std::vector<std::pair<std::string_view, std::string>> fills = {
      {"@TITLE@", escapeHtml(title)},
      {"@STYLE@", std::string(viewerAsset("viewer.css"))},
      {"@META@", scriptJson(meta)},
      {"@BLOB@", blob.empty() ? std::string()
                              : "<script type=\"application/octet-stream\" id=\"blob\">" +
                                    base64(blob) + "</script>"},
      {"@SCRIPT@", script}};
  std::string out;
  std::size_t at = 0;
  for (const auto& [key, value] : fills) {
    const std::size_t k = page.find(key, at);
    if (k == std::string_view::npos) throw std::logic_error("page.html has no " + std::string(key));
    out.append(page.substr(at, k - at));
    out += value;
    at = k + key.size();
  }
  out.append(page.substr(at));
  return out;
}

/// Frame index of an event at time t: the first frame at or after it (the last frame for
/// events after the last one).
std::int32_t frameOf(const std::vector<double>& times, double t) {
  const auto it = std::lower_bound(times.begin(), times.end(), t - 5e-4);
  return static_cast<std::int32_t>(
      std::min<std::ptrdiff_t>(it - times.begin(), static_cast<std::ptrdiff_t>(times.size()) - 1));
}

}  // namespace

std::string runPage(const RunPageInput& input) {
  if (input.field == nullptr) throw std::logic_error("runPage needs the field");
  Json summary;
  try {
    summary = Json::parse(input.summaryJson);
  } catch (const Json::exception& e) {
    throw InputError("summary.json: " + std::string(e.what()));
  }
  if (!summary.is_object()) throw InputError("summary.json: not a JSON object");
  const TraceTable trace = parseTrace(input.traceCsv, input.traceSource);
  const WorldParams& w = input.world;

  PageColumns p;
  std::vector<std::int32_t> times;
  for (double t : trace.times) times.push_back(static_cast<std::int32_t>(std::llround(t * 1000.0)));
  p.add("t", std::move(times), true);
  p.add("x", trace.x, true);
  p.add("y", trace.y, true);
  p.add("yaw", trace.yaw, true);
  p.add("state", trace.state, true);
  p.add("carry", trace.carrying, true);
  p.add("collected", trace.collected, true);

  Json meta = {{"kind", "run"},
               {"title", input.title},
               {"summary", summary},
               {"field", fieldJson(*input.field)},
               {"rovers", trace.rovers},
               {"frames", trace.frames()},
               {"states", trace.states},
               {"replay", input.replay != nullptr},
               {"geometry",
                {{"length", w.body.length},
                 {"width", w.body.width},
                 {"gripperReach", w.body.gripperReach},
                 {"cubeSize", w.cubes.size},
                 {"camera",
                  {{"near", w.camera.nearRange},
                   {"far", w.camera.farRange},
                   {"fov", w.camera.horizontalFov}}},
                 {"sonar",
                  {{"side", w.sonar.sideAngle},
                   {"half", w.sonar.halfCone},
                   {"max", w.sonar.maxRange},
                   {"mount", w.sonar.mountOffset}}}}}};
  if (const ReplayLog* r = input.replay) {
    meta["cubes"] = r->initialCubes.size();
    meta["map"] = {{"resolution", r->mapResolution}};
    meta["coverage"] = {{"origin", {r->coverageOrigin.x(), r->coverageOrigin.y()}},
                        {"resolution", r->coverageResolution},
                        {"cols", r->coverageCols},
                        {"rows", r->coverageRows}};
    addEventColumns(p, *r, [&](double t) { return frameOf(trace.times, t); });
  } else {
    meta["cubes"] = 0;
    meta["coverage"] = nullptr;
    p.add("cube0x", {}, false);
    p.add("cube0y", {}, false);
  }
  return assemble(input.title, meta, p.bytes());
}

std::string planPage(const Plan& plan, const std::string& title) {
  Json meta = {{"kind", "plan"}, {"title", title}, {"plan", Json::parse(planToJson(plan))}};
  return assemble(title, meta, "");
}

std::string sweepPage(const std::string& summaryJson, const std::string& title,
                      const std::string& source) {
  Json summary;
  try {
    summary = Json::parse(summaryJson);
  } catch (const Json::exception& e) {
    throw InputError(source + ": " + e.what());
  }
  if (!summary.is_object() || !summary.contains("cells") || !summary["cells"].is_array())
    throw InputError(source + ": not a sweep summary (no 'cells' list)");
  for (const auto& cell : summary["cells"])
    if (!cell.is_object() || !cell.contains("strategy") || !cell["strategy"].is_string())
      throw InputError(source + ": a cell without a strategy");
  Json meta = {{"kind", "sweep"}, {"title", title}, {"summary", summary}};
  return assemble(title, meta, "");
}

}  // namespace swarmplan::viewer
