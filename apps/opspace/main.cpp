// `opspace`: operational-space control of robot arms through singularities.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "opspace/error.hpp"
#include "option_checks.hpp"

int main(int argc, char** argv) {
  CLI::App app{"opspace: operational-space control of robot arms through kinematic singularities"};
  app.require_subcommand(1);
  opspace::cli::registerModelCommand(app);
  opspace::cli::registerPluginsCommand(app);
  opspace::cli::registerRunCommand(app);
  opspace::cli::registerBenchCommand(app);
  opspace::cli::registerNewPluginCommand(app);
  opspace::cli::registerValidateCommand(app);
  opspace::cli::registerSnapshotCommand(app);
  opspace::cli::registerSweepCommand(app);
  opspace::cli::checkNumericOptions(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // One line, as for a bad config, and the same exit code.
    std::fprintf(stderr, "opspace: error: %s\n", opspace::cli::parseErrorMessage(app, e).c_str());
    return 2;
  } catch (const opspace::ConfigError& e) {
    std::fprintf(stderr, "opspace: error: %s\n", e.what());
    return 2;
  } catch (const opspace::PluginError& e) {
    std::fprintf(stderr, "opspace: plugin error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "opspace: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
