// The subcommands of the `opspace` command line. Each file cmd_<name>.cpp registers one.
#pragma once

#include <CLI/CLI.hpp>

namespace opspace::cli {

/// Registers a subcommand; its callback throws on error and sets `exit_code` on success paths
/// that must not return 0.
void registerModelCommand(CLI::App& app);
void registerPluginsCommand(CLI::App& app);
void registerRunCommand(CLI::App& app);
void registerRunBatchCommand(CLI::App& app);
void registerBenchCommand(CLI::App& app);
void registerNewPluginCommand(CLI::App& app);
void registerValidateCommand(CLI::App& app);
void registerSnapshotCommand(CLI::App& app);
void registerSweepCommand(CLI::App& app);

/// "q1 q2 ..." or "q1,q2,..." to a vector of exactly n numbers; throws ConfigError naming opt.
std::vector<double> parseNumbers(const std::string& text, std::size_t n, const std::string& opt);

}  // namespace opspace::cli
