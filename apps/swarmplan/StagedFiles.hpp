#pragma once
// StagedFiles: output files written all or nothing. Each output is first written to a
// temporary beside its target (TARGET.tmp-XXXXXX, plus the target's extension where a writer
// picks its format from the name); commit() renames them all into place, and the destructor
// removes every temporary not committed, so a failed command leaves no partial output and
// files that existed before keep their contents. Not thread-safe.

#include <string>
#include <utility>
#include <vector>

namespace swarmplan::cli {

class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  /// Creates an empty temporary for `target` (its name ends in `suffix`) and returns its path,
  /// for a writer that creates the file itself. InputError when it cannot be created.
  [[nodiscard]] std::string reserve(const std::string& target, const std::string& suffix = "");
  /// Writes `content` to a temporary for `target`.
  void write(const std::string& target, const std::string& content);
  /// Renames every temporary over its target, in the order added, and returns the targets.
  /// A target that is a folder is refused before anything moves; if a rename still fails, the
  /// targets this commit created are removed again (a file that existed before keeps the new
  /// content: POSIX has no atomic multi-file rename).
  std::vector<std::string> commit();

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // temporary, target
};

}  // namespace swarmplan::cli
