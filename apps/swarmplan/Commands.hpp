#pragma once
// The `swarmplan` subcommands. Each add*Command registers a CLI11 subcommand whose callback
// parses, wires the libraries together, runs and writes. Bad input is thrown as InputError;
// main() turns it into one line on stderr and exit code 2. An outcome that is no error but no
// success either (no path) is thrown as CommandOutcome with its exit code.

namespace CLI {
class App;
}

namespace swarmplan::cli {

void addSimCommand(CLI::App& app);
void addStrategiesCommand(CLI::App& app);
void addScenariosCommand(CLI::App& app);
void addPartitionCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addMapCommand(CLI::App& app);
void addPathCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addLayoutCommand(CLI::App& app);

/// Exit code of `swarmplan path` when no path was found (docs/PATHS.md).
inline constexpr int kExitNoPath = 3;

/// Thrown by a command that ran but did not succeed (e.g. no path to the goal) after it
/// printed its outcome; main() returns `code` without printing an error.
struct CommandOutcome {
  int code;
};

}  // namespace swarmplan::cli
