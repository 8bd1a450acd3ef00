#include "OutputDir.hpp"

#include <stdlib.h>  // mkdtemp (POSIX)

#include <fstream>
#include <system_error>

#include "swarmplan/maps/Errors.hpp"

namespace fs = std::filesystem;

namespace swarmplan::cli {

namespace {

// mkdtemp with a "PREFIX-XXXXXX" template: a fresh, uniquely named directory.
fs::path makeUniqueDir(const fs::path& prefix) {
  std::string pattern = prefix.string() + "-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) {
    throw InputError("output directory: cannot create '" + pattern +
                     "': " + std::error_code(errno, std::generic_category()).message());
  }
  return pattern;
}

}  // namespace

OutputDir::OutputDir(fs::path target) : target_(std::move(target)) {
  target_ = target_.lexically_normal();
  if (target_.has_filename() == false) target_ = target_.parent_path();  // "out/" -> "out"
  if (target_.empty()) throw InputError("output directory: the path is empty");
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw InputError("output directory '" + target_.string() + "' exists and is not a directory");

  // Parents are created if needed, and remembered so that a failure removes them again.
  fs::path parent = target_.parent_path();
  std::vector<fs::path> missing;
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec)
      throw InputError("output directory: cannot create '" + it->string() + "': " + ec.message());
    createdParents_.push_back(*it);
  }
  staging_ = makeUniqueDir(fs::path(target_.string() + ".tmp"));
  // mkdtemp makes it private (0700); results are ordinary files for everyone to read.
  fs::permissions(staging_,
                  fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                      fs::perms::others_read | fs::perms::others_exec,
                  ec);
}

OutputDir::~OutputDir() {
  std::error_code ec;
  if (!committed_) {
    fs::remove_all(staging_, ec);
    for (auto it = createdParents_.rbegin(); it != createdParents_.rend(); ++it)
      fs::remove(*it, ec);  // only removes them while empty
  }
}

fs::path OutputDir::file(const std::string& name) const {
  return staging_ / name;
}

void OutputDir::write(const std::string& name, const std::string& content) const {
  const fs::path path = file(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw InputError("output file '" + (target_ / name).string() + "': cannot write");
}

void OutputDir::commit() {
  if (committed_) return;
  std::error_code ec;
  fs::path previous;
  if (fs::exists(target_, ec)) {
    // Move the old directory aside first so that the rename below never merges contents.
    previous = makeUniqueDir(fs::path(target_.string() + ".old"));
    fs::rename(target_, previous, ec);
    if (ec) {
      fs::remove(previous);
      throw InputError("output directory '" + target_.string() +
                       "': cannot replace it: " + ec.message());
    }
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code ignored;
    if (!previous.empty()) fs::rename(previous, target_, ignored);
    throw InputError("output directory '" + target_.string() +
                     "': cannot move the results into place: " + ec.message());
  }
  committed_ = true;
  if (!previous.empty()) fs::remove_all(previous, ec);
}

}  // namespace swarmplan::cli
