// Finding a program to start: spawnChild runs a path, never searches PATH itself.
#pragma once

#include <string>

namespace opspace {

/// The full path of `name` found in PATH (default /usr/local/bin:/usr/bin:/bin; an empty entry is
/// the working folder), or "". A name with a '/' is itself, if it is an executable file.
std::string findProgram(const std::string& name);

}  // namespace opspace
