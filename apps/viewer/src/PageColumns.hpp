#pragma once
// PageColumns: the binary container of a replay page and of replay.bin (docs/VIEWER.md):
// "SPV1", a little-endian u32 length, a JSON header (its "columns" list names each column,
// its length and whether it is delta-encoded), zero padding to 4 bytes, then the columns as
// little-endian int32. bytes() compresses it with zlib when that is smaller; parse() takes
// either form. Delta columns hold differences to the previous value, which compress well for
// sorted times and slowly changing positions.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swarmplan::viewer {

class PageColumns {
 public:
  void add(const std::string& name, std::vector<std::int32_t> values, bool delta);
  /// Header fields besides "columns".
  [[nodiscard]] nlohmann::json& header() { return header_; }
  [[nodiscard]] const nlohmann::json& header() const { return header_; }
  [[nodiscard]] bool has(const std::string& name) const { return columns_.count(name) > 0; }
  /// The values (deltas undone); InputError naming `source` when missing.
  [[nodiscard]] const std::vector<std::int32_t>& column(const std::string& name) const;

  [[nodiscard]] std::string bytes() const;
  /// InputError naming `source` for anything that is not a whole container.
  [[nodiscard]] static PageColumns parse(const std::string& bytes, const std::string& source);

 private:
  struct Column {
    std::vector<std::int32_t> values;
    bool delta = false;
  };
  nlohmann::json header_ = nlohmann::json::object();
  std::vector<std::string> order_;
  std::map<std::string, Column> columns_;
  std::string source_;
};

/// Base64 (RFC 4648, no line breaks).
[[nodiscard]] std::string base64(const std::string& bytes);

}  // namespace swarmplan::viewer
