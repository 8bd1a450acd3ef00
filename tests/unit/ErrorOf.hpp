#pragma once
// errorOf(f): the message of the InputError that f() throws, or "" when it throws none. For
// tests that check what a bad input is told.
#include <string>

#include "swarmplan/maps/Errors.hpp"

namespace swarmplan::testing {

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace swarmplan::testing
