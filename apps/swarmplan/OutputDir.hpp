#pragma once
// OutputDir: an output directory written all or nothing. Files are written into a fresh
// DIR.tmp-XXXXXX beside DIR; commit() moves it into place (an existing DIR is replaced only
// then). Without a commit, the destructor removes the temporary and any parent directories it
// had to create, so a failed command leaves nothing behind. Not thread-safe.

#include <filesystem>
#include <string>
#include <vector>

namespace swarmplan::cli {

class OutputDir {
 public:
  /// Creates the temporary beside `target`. Throws InputError when `target` names something
  /// that is not a directory, or when the temporary cannot be created.
  explicit OutputDir(std::filesystem::path target);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Where a file named `name` is built (inside the temporary).
  [[nodiscard]] std::filesystem::path file(const std::string& name) const;
  /// Writes `content` to the file `name`; throws InputError on failure.
  void write(const std::string& name, const std::string& content) const;
  /// Moves the temporary into place as the target; an existing target is replaced.
  void commit();
  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::vector<std::filesystem::path> createdParents_;  ///< deepest last
  bool committed_ = false;
};

}  // namespace swarmplan::cli
