#include "StagedFiles.hpp"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <unistd.h>  // close

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/FieldIO.hpp"

namespace swarmplan::cli {

namespace fs = std::filesystem;

StagedFiles::~StagedFiles() {
  for (const auto& [tmp, target] : staged_) {
    if (tmp.empty()) continue;  // committed
    std::error_code ec;
    fs::remove(tmp, ec);
  }
}

std::string StagedFiles::reserve(const std::string& target, const std::string& suffix) {
  std::string name = target + ".tmp-XXXXXX" + suffix;
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0)
    throw InputError(target + ": cannot create a temporary file: " +
                     std::error_code(errno, std::generic_category()).message());
  ::close(fd);
  staged_.emplace_back(name, target);
  return name;
}

void StagedFiles::write(const std::string& target, const std::string& content) {
  writeFileAtomic(reserve(target), content);  // flushed, mode 0644; renamed in commit()
}

std::vector<std::string> StagedFiles::commit() {
  for (const auto& [tmp, target] : staged_) {
    std::error_code ec;
    if (fs::is_directory(target, ec)) throw InputError(target + ": is a directory, not a file");
  }
  std::vector<std::string> created, targets;
  for (auto& [tmp, target] : staged_) {
    std::error_code ec;
    const bool existed = fs::exists(target, ec);
    fs::rename(tmp, target, ec);
    if (ec) {
      const std::string why = ec.message();
      for (const std::string& c : created) fs::remove(c, ec);
      throw InputError(target + ": cannot move the output into place: " + why);
    }
    if (!existed) created.push_back(target);
    tmp.clear();  // nothing left to remove
    targets.push_back(target);
  }
  return targets;
}

}  // namespace swarmplan::cli
