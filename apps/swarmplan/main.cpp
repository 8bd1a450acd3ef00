// swarmplan: plan, simulate and drive swarms of foraging rovers.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "Commands.hpp"
#include "swarmplan/maps/Errors.hpp"

#ifndef SWARMPLAN_VERSION
#define SWARMPLAN_VERSION "unknown"
#endif

using swarmplan::oneLine;

int main(int argc, char** argv) {
  CLI::App app{
      "swarmplan: plan, simulate and drive swarms of foraging rovers.\n"
      "Run `swarmplan COMMAND --help` for the options of a command."};
  app.name("swarmplan");
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", "swarmplan " SWARMPLAN_VERSION);
  swarmplan::cli::addSimCommand(app);
  swarmplan::cli::addStrategiesCommand(app);
  swarmplan::cli::addScenariosCommand(app);
  swarmplan::cli::addPartitionCommand(app);
  swarmplan::cli::addExportCommand(app);
  swarmplan::cli::addSweepCommand(app);
  swarmplan::cli::addMapCommand(app);
  swarmplan::cli::addPathCommand(app);
  swarmplan::cli::addViewCommand(app);
  swarmplan::cli::addLayoutCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const swarmplan::cli::CommandOutcome& outcome) {
    return outcome.code;
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarmplan: error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const swarmplan::InputError& e) {
    std::cerr << "swarmplan: error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swarmplan: internal error: " << oneLine(e.what()) << "\n";
    return 1;
  }
  return 0;
}
