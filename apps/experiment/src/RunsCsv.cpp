#include "swarmplan/experiment/RunsCsv.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <set>
#include <sstream>
#include <type_traits>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"

namespace swarmplan::experiment {

namespace {

const std::vector<std::string> kColumns = {
    "scenario",        "profile",         "behaviour",
    "strategy",        "distribution",    "rovers",
    "minutes",         "params",          "seed",
    "sim_seconds",     "cubes_total",     "collected",
    "coverage",        "pickups",         "failed_grabs",
    "dropoffs",        "distance_m",      "contacts_wall",
    "contacts_rover",  "contacts_rock",   "collected_10min",
    "collected_20min", "collected_30min", "collected_by_minute",
    "wall_seconds"};

std::string number(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

// RFC 4180 quoting where a field needs it.
std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::vector<std::string> splitFields(const std::string& line, const std::string& where) {
  std::vector<std::string> fields;
  std::string field;
  bool inQuotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (inQuotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        inQuotes = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      inQuotes = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else {
      field += c;
    }
  }
  if (inQuotes) throw InputError(where + ": a quoted field is not closed");
  fields.push_back(std::move(field));
  return fields;
}

template <class T>
T parseNumber(const std::string& text, const std::string& where, const std::string& column) {
  T value{};
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || ec != std::errc() || ptr != last)
    throw InputError(where + ": column " + column + " = '" + text + "' is not a number");
  return value;
}

}  // namespace

int RunRecord::collectedAtMinute(int minute) const {
  if (minute < 1 || minute > static_cast<int>(collectedByMinute.size())) return -1;
  return collectedByMinute[static_cast<std::size_t>(minute - 1)];
}

const std::string& runsCsvHeader() {
  static const std::string header = [] {
    std::string h;
    for (const std::string& c : kColumns) {
      if (!h.empty()) h += ',';
      h += c;
    }
    return h;
  }();
  return header;
}

std::string formatRow(const RunRecord& r) {
  auto at = [&](int minute) {
    const int v = r.collectedAtMinute(minute);
    return v < 0 ? std::string() : std::to_string(v);
  };
  std::string byMinute;
  for (int c : r.collectedByMinute) {
    if (!byMinute.empty()) byMinute += ' ';
    byMinute += std::to_string(c);
  }
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.3f", r.wallSeconds);
  const std::vector<std::string> fields = {quoted(r.key.scenario),
                                           quoted(r.key.profile),
                                           quoted(r.key.behaviour),
                                           quoted(r.key.strategy),
                                           quoted(r.key.distribution),
                                           std::to_string(r.key.rovers),
                                           number(r.key.minutes),
                                           quoted(r.key.params),
                                           std::to_string(r.key.seed),
                                           number(r.simSeconds),
                                           std::to_string(r.cubesTotal),
                                           std::to_string(r.collected),
                                           number(r.coverage),
                                           std::to_string(r.pickups),
                                           std::to_string(r.failedGrabs),
                                           std::to_string(r.dropoffs),
                                           number(r.distance),
                                           std::to_string(r.contactsWall),
                                           std::to_string(r.contactsRover),
                                           std::to_string(r.contactsRock),
                                           at(10),
                                           at(20),
                                           at(30),
                                           byMinute,
                                           wall};
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += fields[i];
  }
  return line;
}

RunRecord parseRow(const std::string& line, const std::string& where) {
  const std::vector<std::string> f = splitFields(line, where);
  if (f.size() != kColumns.size())
    throw InputError(where + ": " + std::to_string(f.size()) + " fields, expected " +
                     std::to_string(kColumns.size()));
  // Fields in column order: the next text, or the next number into its member's type.
  RunRecord r;
  std::size_t i = 0;
  auto text = [&] { return f[i++]; };
  auto read = [&](auto& out) {
    const std::size_t c = i++;
    out = parseNumber<std::decay_t<decltype(out)>>(f[c], where, kColumns[c]);
  };
  r.key.scenario = text();
  r.key.profile = text();
  r.key.behaviour = text();
  r.key.strategy = text();
  r.key.distribution = text();
  read(r.key.rovers);
  read(r.key.minutes);
  r.key.params = text();
  read(r.key.seed);
  read(r.simSeconds);
  read(r.cubesTotal);
  read(r.collected);
  read(r.coverage);
  read(r.pickups);
  read(r.failedGrabs);
  read(r.dropoffs);
  read(r.distance);
  read(r.contactsWall);
  read(r.contactsRover);
  read(r.contactsRock);
  // collected_10min, _20min and _30min repeat collected_by_minute for readers of the CSV; they
  // are derived, not stored (the read-back check below compares them).
  i += 3;
  std::istringstream byMinute(f[i]);
  std::string item;
  while (byMinute >> item)
    r.collectedByMinute.push_back(parseNumber<int>(item, where, kColumns[i]));
  ++i;
  read(r.wallSeconds);
  if (formatRow(r) != line)
    throw InputError(where + ": the row does not read back as written (a hand-edited file?)");
  return r;
}

RunsCsvContents readRunsCsv(const std::filesystem::path& path) {
  RunsCsvContents contents;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return contents;
  return parseRunsCsv(readTextFile(path.string()), path.string());
}

RunsCsvContents parseRunsCsv(const std::string& text, const std::string& source) {
  RunsCsvContents contents;
  if (text.empty()) return contents;
  std::size_t start = 0;
  int lineNo = 0;
  std::set<RunKey> seen;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    ++lineNo;
    if (end == std::string::npos) {
      contents.tornLine = true;  // a row cut off by an interruption: run it again
      break;
    }
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (lineNo == 1) {
      if (line != runsCsvHeader())
        throw InputError(
            source + ": the header is not that of this swarmplan's runs.csv; use another --out");
      continue;
    }
    RunRecord r = parseRow(line, source + " line " + std::to_string(lineNo));
    if (!seen.insert(r.key).second) {
      ++contents.duplicates;
      continue;
    }
    contents.records.push_back(std::move(r));
  }
  return contents;
}

void writeRunsCsv(const std::filesystem::path& path, std::vector<RunRecord> records) {
  std::sort(records.begin(), records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.key < b.key; });
  std::string text = runsCsvHeader() + "\n";
  for (const RunRecord& r : records) text += formatRow(r) + "\n";
  writeFileAtomic(path.string(), text);
}

RunsCsvAppender::RunsCsvAppender(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  const bool fresh =
      !std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0;
  out_.open(path, std::ios::out | std::ios::app | std::ios::binary);
  if (!out_) throw InputError(path.string() + ": cannot open for appending");
  if (fresh) {
    out_ << runsCsvHeader() << '\n';
    out_.flush();
  }
}

void RunsCsvAppender::append(const RunRecord& record) {
  // One write per row, flushed: a kill leaves at most one torn last line.
  out_ << formatRow(record) + "\n";
  out_.flush();
  if (!out_) throw InputError(path_.string() + ": cannot append a row (disk full?)");
}

}  // namespace swarmplan::experiment
