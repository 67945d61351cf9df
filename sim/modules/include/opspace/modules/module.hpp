// The program's modules: parts of `opspace` that only some commands use, each with the shared
// libraries it needs (an engine: Simbody and LAPACK, or MuJoCo and its own; the viewer), built
// as opspace_<name>.so and loaded on demand, so that a run loads only what it uses
// (docs/performance.md, "Start-up"). They are in <program folder>/../lib/opspace/modules, in the
// build tree (build/bin/opspace) as in an installed prefix (P/bin/opspace).
#pragma once

#include <string>

namespace opspace {

/// <folder of the running program>/../lib/opspace/modules (from /proc/self/exe).
std::string moduleDir();

/// The address of `entry` in module `name` (moduleDir()/opspace_<name>.so), loaded at its first
/// use (RTLD_NOW | RTLD_LOCAL) and kept for the life of the process. Throws std::runtime_error,
/// one line naming the module file, the folder searched and why.
void* moduleEntry(const std::string& name, const char* entry);

}  // namespace opspace
