// Command-line option checks with the messages of the config checks, written once for every
// subcommand: "--jobs: expected an integer in [0, 256], got 'two'" (CLI11's own said "not in
// range", and printed the bound of PositiveNumber with 309 digits).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace opspace::cli {

/// A finite number > lo.
CLI::Validator numberAbove(double lo);
/// An integer in [lo, hi].
CLI::Validator integerIn(long lo, long hi);

/// Gives every option of `app` and its subcommands whose type is a number or an integer the
/// check of its type, so that a value that is none says "expected a number, got 'x'" whatever
/// checks the option has.
void checkNumericOptions(CLI::App& app);

/// One line for a command-line error: "<CLI11's message> (see 'opspace <sub> --help')".
std::string parseErrorMessage(const CLI::App& app, const CLI::ParseError& e);

}  // namespace opspace::cli
