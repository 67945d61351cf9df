// Small helpers around the X11 tools the viewer uses (Xvfb, ImageMagick, xdotool): finding a
// program, running one with a time limit. No SimTK here.
#pragma once

#include <string>
#include <vector>

namespace opspace::sim {

/// The full path of `name` found in PATH, or "".
std::string findProgram(const std::string& name);

struct ProgramResult {
  int exit_code = -1;   ///< -1: did not start, was killed or timed out.
  std::string output;   ///< Standard output and standard error, together.
};

/// Runs argv[0] (looked up in PATH) with the environment of this process, at most timeout_s.
ProgramResult runProgram(const std::vector<std::string>& argv, double timeout_s);

}  // namespace opspace::sim
