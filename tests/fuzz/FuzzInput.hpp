#pragma once
// What every harness of tests/fuzz/ checks: a reader given any bytes either succeeds or throws
// InputError (the CLI's one line and exit 2). Any other exception escapes the harness and
// libFuzzer reports it as a crash, like a sanitizer report or a signal.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::fuzz {

/// The fuzzer's bytes as text (any bytes, NUL included).
[[nodiscard]] inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `read`; true when it returned, false when it refused the input with an InputError.
template <class Read>
bool readsOrRefuses(Read&& read) {
  try {
    read();
    return true;
  } catch (const InputError&) {
    return false;
  }
}

/// A property a harness checks on what a reader accepted; a failure aborts (a crash input).
inline void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz property failed: %s\n", what);
    std::abort();
  }
}

}  // namespace swarmplan::fuzz
