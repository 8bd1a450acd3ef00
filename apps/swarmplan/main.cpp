// swarmplan: plan, simulate and drive swarms of foraging rovers.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "Commands.hpp"
#include "swarmplan/maps/Errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarmplan: plan, simulate and drive swarms of foraging rovers.\n"
      "Run `swarmplan COMMAND --help` for the options of a command."};
  app.name("swarmplan");
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", "swarmplan 0.1.0");
  swarmplan::cli::addSimCommand(app);
  swarmplan::cli::addStrategiesCommand(app);
  swarmplan::cli::addScenariosCommand(app);
  swarmplan::cli::addPartitionCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarmplan: error: " << e.what() << "\n";
    return 2;
  } catch (const swarmplan::InputError& e) {
    std::cerr << "swarmplan: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swarmplan: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
