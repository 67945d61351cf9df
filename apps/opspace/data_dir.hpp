// Where the `opspace` program finds its data (robots/, configs/, scripts/report.py).
#pragma once

#include <string>

namespace opspace::cli {

/// share/opspace beside an installed program (<bin>/../share/opspace) when it exists; else the
/// source tree the program was built from (the build tree's program); else the configured
/// install prefix's share/opspace.
const std::string& dataDir();

/// The running program's path (/proc/self/exe), to start it again as a child (bench runs,
/// sweep workers); throws ConfigError when it cannot be read.
std::string selfExe();

/// dataDir() + "/" + relative.
std::string dataPath(const std::string& relative);

}  // namespace opspace::cli
