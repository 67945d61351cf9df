// The viewer's X11 side without SimTK: finding a program (Xvfb) in PATH.
#pragma once

#include <string>

namespace opspace::sim {

/// The full path of `name` found in PATH, or "".
std::string findProgram(const std::string& name);

}  // namespace opspace::sim
