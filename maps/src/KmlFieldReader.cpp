// KML 2.2 field reader (FieldGeometry.hpp): the Polygon of a Placemark. A small scanner over
// the elements KML fields use (Placemark, name, Polygon, outerBoundaryIs, innerBoundaryIs,
// coordinates), not a general XML parser: namespace prefixes are ignored, CDATA and comments
// are skipped, the five predefined entities are decoded in names.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldGeometry.hpp"

namespace swarmplan {

namespace {

struct Element {
  std::string name;       // local name, without a namespace prefix
  std::size_t begin = 0;  // just after the start tag
  std::size_t end = 0;    // at the start of the end tag
};

std::string localName(std::string_view tag) {
  const std::size_t colon = tag.find(':');
  return std::string(colon == std::string_view::npos ? tag : tag.substr(colon + 1));
}

/// Every element named `name` (local name) inside [from, to), outermost first, not nested
/// in one another. Self-closing elements are skipped (they hold nothing).
std::vector<Element> elements(const std::string& xml, std::size_t from, std::size_t to,
                              const std::string& name, const std::string& source) {
  std::vector<Element> out;
  std::size_t pos = from;
  while (pos < to) {
    const std::size_t lt = xml.find('<', pos);
    if (lt == std::string::npos || lt >= to) break;
    if (xml.compare(lt, 4, "<!--") == 0) {
      const std::size_t e = xml.find("-->", lt);
      pos = e == std::string::npos ? to : e + 3;
      continue;
    }
    if (xml.compare(lt, 9, "<![CDATA[") == 0) {
      const std::size_t e = xml.find("]]>", lt);
      pos = e == std::string::npos ? to : e + 3;
      continue;
    }
    const std::size_t gt = xml.find('>', lt);
    if (gt == std::string::npos || gt >= to) throw InputError(source + ": unterminated tag");
    if (xml[lt + 1] == '/' || xml[lt + 1] == '?' || xml[lt + 1] == '!') {
      pos = gt + 1;
      continue;
    }
    std::size_t nameEnd = lt + 1;
    while (nameEnd < gt && !std::isspace(static_cast<unsigned char>(xml[nameEnd])) &&
           xml[nameEnd] != '/')
      ++nameEnd;
    const std::string tag = xml.substr(lt + 1, nameEnd - lt - 1);
    const bool selfClosing = xml[gt - 1] == '/';
    if (localName(tag) != name || selfClosing) {
      pos = gt + 1;
      continue;
    }
    // Find the matching end tag, counting nested elements of the same name.
    int depth = 1;
    std::size_t scan = gt + 1;
    std::size_t closeAt = std::string::npos;
    while (depth > 0) {
      const std::size_t next = xml.find('<', scan);
      if (next == std::string::npos || next >= to)
        throw InputError(source + ": element <" + tag + "> is not closed");
      const std::size_t nextGt = xml.find('>', next);
      if (nextGt == std::string::npos) throw InputError(source + ": unterminated tag");
      const bool closing = xml[next + 1] == '/';
      std::size_t n0 = next + (closing ? 2 : 1), n1 = n0;
      while (n1 < nextGt && !std::isspace(static_cast<unsigned char>(xml[n1])) && xml[n1] != '/')
        ++n1;
      if (localName(std::string_view(xml).substr(n0, n1 - n0)) == name && xml[nextGt - 1] != '/') {
        depth += closing ? -1 : 1;
        if (depth == 0) closeAt = next;
      }
      scan = nextGt + 1;
    }
    out.push_back({name, gt + 1, closeAt});
    pos = scan;
  }
  return out;
}

std::string decodeText(std::string text) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities)
    for (std::size_t p = text.find(from); p != std::string::npos; p = text.find(from, p + 1))
      text.replace(p, std::char_traits<char>::length(from), to);
  if (text.rfind("<![CDATA[", 0) == 0 && text.size() >= 12) text = text.substr(9, text.size() - 12);
  const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
  text.erase(text.begin(), std::find_if(text.begin(), text.end(), notSpace));
  text.erase(std::find_if(text.rbegin(), text.rend(), notSpace).base(), text.end());
  return text;
}

/// The text of the first child element `name` directly or deeper inside [from, to).
std::string childText(const std::string& xml, std::size_t from, std::size_t to,
                      const std::string& name, const std::string& source) {
  const std::vector<Element> found = elements(xml, from, to, name, source);
  if (found.empty()) return "";
  return decodeText(xml.substr(found.front().begin, found.front().end - found.front().begin));
}

Ring coordinatesRing(const std::string& text, const std::string& what, const std::string& source) {
  Ring ring;
  std::size_t pos = 0;
  std::size_t index = 0;
  while (pos < text.size()) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    if (pos >= text.size()) break;
    std::size_t end = pos;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    const std::string tuple = text.substr(pos, end - pos);
    ++index;
    double values[3] = {0.0, 0.0, 0.0};
    int count = 0;
    std::size_t p = 0;
    while (p <= tuple.size() && count < 3) {
      std::size_t comma = tuple.find(',', p);
      if (comma == std::string::npos) comma = tuple.size();
      const char* b = tuple.data() + p;
      const char* e = tuple.data() + comma;
      if (b < e && *b == '+') ++b;
      const auto [ptr, ec] = std::from_chars(b, e, values[count]);
      if (b == e || ec != std::errc() || ptr != e || !std::isfinite(values[count]))
        throw InputError(source + ": " + what + " position " + std::to_string(index) + " '" +
                         tuple + "' is not lon,lat[,alt]");
      ++count;
      p = comma + 1;
      if (comma == tuple.size()) break;
    }
    if (count < 2)
      throw InputError(source + ": " + what + " position " + std::to_string(index) + " '" + tuple +
                       "' is not lon,lat[,alt]");
    ring.emplace_back(values[0], values[1]);
    pos = end;
  }
  if (ring.size() < 4)
    throw InputError(source + ": " + what + " has " + std::to_string(ring.size()) +
                     " positions, a closed ring needs at least 4");
  if (ring.front() != ring.back())
    throw InputError(source + ": " + what + " is not closed (first != last position)");
  ring.pop_back();
  return ring;
}

Ring boundaryRing(const std::string& xml, const Element& boundary, const std::string& what,
                  const std::string& source) {
  const std::vector<Element> coords =
      elements(xml, boundary.begin, boundary.end, "coordinates", source);
  if (coords.size() != 1)
    throw InputError(source + ": " + what + " needs one <coordinates> element");
  return coordinatesRing(xml.substr(coords[0].begin, coords[0].end - coords[0].begin), what,
                         source);
}

}  // namespace

FieldGeometry parseKmlGeometry(const std::string& text, const std::string& source,
                               const std::string& feature) {
  if (text.find("<kml") == std::string::npos && text.find(":kml") == std::string::npos)
    throw InputError(source + ": not a KML document (no <kml> element)");
  const std::vector<Element> placemarks = elements(text, 0, text.size(), "Placemark", source);
  struct Candidate {
    std::size_t index;
    std::string name;
    Element polygon;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < placemarks.size(); ++i) {
    const Element& pm = placemarks[i];
    const std::vector<Element> polygons = elements(text, pm.begin, pm.end, "Polygon", source);
    // The placemark's own name, not one of a nested element (names come before geometry).
    const std::size_t nameScope = polygons.empty() ? pm.end : polygons.front().begin;
    const std::string name = childText(text, pm.begin, nameScope, "name", source);
    if (polygons.size() > 1)
      throw InputError(source + ": placemark " + std::to_string(i) + " holds " +
                       std::to_string(polygons.size()) +
                       " polygons; a field is one polygon (split it in a GIS tool)");
    if (polygons.size() == 1)
      candidates.push_back({i, name, polygons.front()});
    else if (!feature.empty() && (feature == std::to_string(i) || feature == name))
      throw InputError(source + ": placemark " + feature + " is not a Polygon");
  }
  if (candidates.empty()) throw InputError(source + ": no Placemark with a Polygon");
  const Candidate* chosen = &candidates.front();
  if (!feature.empty()) {
    chosen = nullptr;
    const bool byIndex = std::all_of(feature.begin(), feature.end(),
                                     [](unsigned char c) { return std::isdigit(c) != 0; });
    std::string names;
    for (const Candidate& c : candidates) {
      if (byIndex ? std::to_string(c.index) == feature : c.name == feature) {
        chosen = &c;
        break;
      }
      names.append(names.empty() ? "'" : ", '").append(c.name).append("'");
    }
    if (chosen == nullptr)
      throw InputError(source + ": no polygon placemark " + (byIndex ? "" : "named ") + "'" +
                       feature + "' (" + std::to_string(placemarks.size()) +
                       " placemarks; with polygons: " + names + ")");
  }

  FieldGeometry out;
  out.crs = FieldCrs::Wgs84;
  out.name = chosen->name;
  if (out.name.empty()) {
    const std::size_t slash = source.find_last_of('/');
    std::string stem = source.substr(slash == std::string::npos ? 0 : slash + 1);
    const std::size_t dot = stem.find_last_of('.');
    if (dot != std::string::npos && dot > 0) stem.resize(dot);
    out.name = stem.empty() ? "field" : stem;
  }
  const Element& polygon = chosen->polygon;
  const std::vector<Element> outer =
      elements(text, polygon.begin, polygon.end, "outerBoundaryIs", source);
  if (outer.size() != 1)
    throw InputError(source + ": the Polygon needs one <outerBoundaryIs>, has " +
                     std::to_string(outer.size()));
  out.region.outer = boundaryRing(text, outer.front(), "outer ring", source);
  const std::vector<Element> inner =
      elements(text, polygon.begin, polygon.end, "innerBoundaryIs", source);
  for (std::size_t i = 0; i < inner.size(); ++i) {
    // One innerBoundaryIs per hole is KML 2.2; several LinearRings in one are accepted too.
    const std::vector<Element> rings =
        elements(text, inner[i].begin, inner[i].end, "LinearRing", source);
    if (rings.empty()) throw InputError(source + ": innerBoundaryIs without a LinearRing");
    for (const Element& r : rings)
      out.region.holes.push_back(
          boundaryRing(text, r, "hole " + std::to_string(out.region.holes.size() + 1), source));
  }
  return out;
}

}  // namespace swarmplan
