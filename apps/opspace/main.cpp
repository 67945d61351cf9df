// `opspace`: operational-space control of robot arms through singularities.
#include <exception>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "error_exit.hpp"
#include "log_options.hpp"
#include "option_checks.hpp"

int main(int argc, char** argv) {
  opspace::cli::setUpLogging();
  CLI::App app{"opspace: operational-space control of robot arms through kinematic singularities"};
  app.require_subcommand(1);
  opspace::cli::registerModelCommand(app);
  opspace::cli::registerPluginsCommand(app);
  opspace::cli::registerRunCommand(app);
  opspace::cli::registerRunBatchCommand(app);
  opspace::cli::registerBenchCommand(app);
  opspace::cli::registerNewPluginCommand(app);
  opspace::cli::registerValidateCommand(app);
  opspace::cli::registerSnapshotCommand(app);
  opspace::cli::registerSweepCommand(app);
  opspace::cli::checkNumericOptions(app);
  opspace::cli::addLogLevelFlags(app);
  // Errors are logged at level error: --quiet keeps them. One line each; the exit code says
  // which kind (2: bad input, 1: anything else).
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // One line, as for a bad config, and the same exit code.
    spdlog::error("opspace: error: {}", opspace::cli::parseErrorMessage(app, e));
    return 2;
  } catch (const opspace::cli::ExitCode& e) {
    return e.code;
  } catch (const std::exception&) {
    return opspace::cli::logCurrentError();
  }
  return 0;
}
