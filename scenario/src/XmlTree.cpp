// The tinyxml2 adapter behind XmlTree.hpp: the only file that includes tinyxml2.
#include "XmlTree.hpp"

#include <tinyxml2.h>

#include <string_view>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan {

namespace {

XmlElement convert(const tinyxml2::XMLElement& e) {
  XmlElement out;
  out.name = e.Name();
  out.line = e.GetLineNum();
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next())
    out.attributes.emplace_back(a->Name(), a->Value());
  std::string text;
  for (const tinyxml2::XMLNode* n = e.FirstChild(); n != nullptr; n = n->NextSibling()) {
    if (const tinyxml2::XMLElement* c = n->ToElement()) {
      out.children.push_back(convert(*c));
    } else if (const tinyxml2::XMLText* t = n->ToText()) {
      text += t->Value();
    }
  }
  out.text = trimmed(text);
  return out;
}

}  // namespace

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

const std::string* XmlElement::attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

const XmlElement* XmlElement::child(const std::string& childName) const {
  for (const XmlElement& c : children)
    if (c.name == childName) return &c;
  return nullptr;
}

XmlElement parseXml(const std::string& text, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    // ErrorStr() repeats the name, id and line before the detail ("Line number=3: detail").
    const std::string full = doc.ErrorStr() != nullptr ? doc.ErrorStr() : "";
    const std::size_t mark = full.find("Line number=");
    const std::size_t colon = mark == std::string::npos ? mark : full.find(": ", mark);
    const std::string detail = colon == std::string::npos ? std::string() : full.substr(colon + 2);
    throw InputError(source + ": malformed XML at line " + std::to_string(doc.ErrorLineNum()) +
                     ": " + doc.ErrorName() + (detail.empty() ? "" : " (" + detail + ")"));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) throw InputError(source + ": malformed XML: no element");
  return convert(*root);
}

}  // namespace swarmplan
