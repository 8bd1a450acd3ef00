#pragma once
// runs.csv: one row per finished run, its RunKey and its outcome (docs/EXPERIMENTS.md lists the
// columns). Rows are appended and flushed one at a time, so that an interrupted sweep loses
// nothing it finished; readRunsCsv drops a torn last line (one without its newline) and a rerun
// skips every key already in the file. At the end of a sweep the file is rewritten whole in
// canonical RunKey order. Every outcome column is a pure function of the key, so the rows of
// two sweeps of the same grid are identical whatever the jobs or ranks, except wall_seconds.
// Numbers are written locale-independently, doubles in their shortest round-trip form, so
// formatRow(parseRow(line)) == line.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "swarmplan/experiment/SweepGrid.hpp"

namespace swarmplan::experiment {

struct RunRecord {
  RunKey key;
  double simSeconds = 0.0;
  int cubesTotal = 0;
  int collected = 0;
  double coverage = 0.0;  ///< share of the free field seen (RunResult::coverage)
  int pickups = 0;        ///< summed over the rovers, as the next three
  int failedGrabs = 0;
  int dropoffs = 0;
  double distance = 0.0;  ///< m
  int contactsWall = 0;
  int contactsRover = 0;
  int contactsRock = 0;
  /// Cubes in the zone at the end of each whole minute 1, 2, ... of the round.
  std::vector<int> collectedByMinute;
  double wallSeconds = 0.0;  ///< the only column that depends on the machine

  /// Cubes at the end of minute `minute` (1-based), or -1 when the round is shorter.
  [[nodiscard]] int collectedAtMinute(int minute) const;
};

/// The header line (without newline).
[[nodiscard]] const std::string& runsCsvHeader();
/// One row (without newline).
[[nodiscard]] std::string formatRow(const RunRecord& record);
/// Parses one row; throws InputError naming `where` (e.g. "runs.csv line 7").
[[nodiscard]] RunRecord parseRow(const std::string& line, const std::string& where);

struct RunsCsvContents {
  std::vector<RunRecord> records;  ///< in file order, first occurrence of each key
  bool tornLine = false;           ///< the file ended in a partial row, which was dropped
  int duplicates = 0;              ///< later rows with a key seen before, dropped
};

/// Reads `path`; a missing file is empty. Throws InputError naming the file and line when the
/// header is not this version's or a complete row is malformed.
[[nodiscard]] RunsCsvContents readRunsCsv(const std::filesystem::path& path);
/// As readRunsCsv, from the text of a runs.csv; `source` names it in errors.
[[nodiscard]] RunsCsvContents parseRunsCsv(const std::string& text, const std::string& source);
/// Writes `records` sorted by key, whole or not at all.
void writeRunsCsv(const std::filesystem::path& path, std::vector<RunRecord> records);

/// Appends rows to runs.csv, flushing each one. Creates the file with its header when it is
/// missing or empty. Not thread-safe: one writer per file.
class RunsCsvAppender {
 public:
  explicit RunsCsvAppender(const std::filesystem::path& path);
  void append(const RunRecord& record);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace swarmplan::experiment
