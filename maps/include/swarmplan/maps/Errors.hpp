#pragma once
// Typed exceptions for misuse and bad input at the edges (files, CLI, parameters). The message
// names the file, field or value; apps/ turns it into one line on stderr and exit code 2.
// Expected outcomes (no path, time ran out) are values, never these.

#include <cstdio>
#include <stdexcept>
#include <string>

namespace swarmplan {

/// Bad input: a malformed file, an invalid polygon, an impossible parameter.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A name that is not in a registry (strategy, preset, distribution, method).
class UnknownNameError : public InputError {
 public:
  using InputError::InputError;
};

/// `message` with its line breaks turned into spaces: the executables report every error on
/// exactly one line, whatever the thrower put into it.
[[nodiscard]] inline std::string oneLine(std::string message) {
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  return message;
}

/// `v` as error messages write numbers: six significant digits, as a stream's default ("%g").
[[nodiscard]] inline std::string formatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace swarmplan
