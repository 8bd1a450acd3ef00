#pragma once
// RoverFailure: a rover that stops for good at a scheduled time (the World applies it).

#include <string>

namespace swarmplan {

/// A rover that stops for good at time `at` (s): from the first tick at or after it, its
/// controller is no longer stepped, its wheels stop, its gripper stays as it is (a held cube
/// stays held), it stays where it is as an obstacle that others cannot push, and it sends
/// nothing. `rover` is the 0-based rover index (as in trace.csv).
struct RoverFailure {
  int rover = 0;
  double at = 0.0;
};

/// Parses "ROVER@SECONDS" (the CLI's --fail); throws InputError naming `text`.
[[nodiscard]] RoverFailure parseRoverFailure(const std::string& text);

}  // namespace swarmplan
