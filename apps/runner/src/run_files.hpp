// The files of one run: trace.csv, summary.json (deterministic) and timing.json
// (machine-dependent).
#pragma once

#include <string>

#include "opspace/runner/closed_loop.hpp"

namespace opspace {

/// Writes each file to a temporary name in `dir` and renames them when all are written, so an
/// interrupted run never leaves half-written files over good ones. trace may be null.
void writeRunFiles(const Scenario& s, const RunResult& r, const std::string* trace,
                   const std::string& dir);

/// summary.json text.
std::string summaryJson(const Scenario& s, const RunResult& r);
/// timing.json text.
std::string timingJson(const RunResult& r);

/// Writes `text` to `path` through a temporary file and a rename.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace opspace
