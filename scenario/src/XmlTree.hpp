#pragma once
// XmlElement: a parsed XML document as plain values (name, attributes, text, children), so that
// the readers that walk it never see the XML library's types (tinyxml2 stays in XmlTree.cpp).
// Internal to the scenario module. Namespace prefixes are kept as written; comments,
// declarations and processing instructions are left out.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarmplan {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;  ///< the element's own text, trimmed (empty when it holds only elements)
  std::vector<XmlElement> children;
  int line = 0;  ///< line of the start tag in the source

  /// The first attribute called `key`, or nullptr.
  [[nodiscard]] const std::string* attribute(const std::string& key) const;
  /// The first child called `childName`, or nullptr.
  [[nodiscard]] const XmlElement* child(const std::string& childName) const;
};

/// `s` without leading and trailing spaces, tabs and line ends.
[[nodiscard]] std::string trimmed(std::string_view s);

/// The root element of `text`. Throws InputError "SOURCE: malformed XML at line N: ..." when
/// the text is not well-formed XML (or holds no element).
[[nodiscard]] XmlElement parseXml(const std::string& text, const std::string& source);

}  // namespace swarmplan
