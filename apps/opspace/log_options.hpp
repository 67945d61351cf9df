// The C++ side's diagnostics go through spdlog's default logger, to stderr, each message as its
// text (stdout is for results). -v,--verbose shows debug messages too, -q,--quiet errors only;
// every (sub)command takes them. A bench run's log is its run folder's log.txt (docs/cli.md).
#pragma once

#include <CLI/CLI.hpp>

namespace opspace::cli {

/// The default logger to stderr with pattern "%v" at level info, and the "progress" logger
/// (progress lines rewritten in place: "\r" before, no line end) beside it.
void setUpLogging();

/// Adds -v,--verbose and -q,--quiet to `app` and every subcommand under it that does not have
/// them; they set the level as they are parsed. A subcommand's own -q (run, snapshot: "print
/// nothing on success") sets it too, through quietFlag.
void addLogLevelFlags(CLI::App& app);

/// A -q,--quiet flag that sets `quiet` and the level to errors only.
CLI::Option* quietFlag(CLI::App& cmd, bool& quiet, const std::string& help);

}  // namespace opspace::cli
