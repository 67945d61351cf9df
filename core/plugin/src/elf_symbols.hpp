// The names a shared library defines in its dynamic symbol table (.dynsym), read from the file
// alone: the host checks a library's entry points before dlopen runs any of its code.
#pragma once

#include <string>
#include <vector>

namespace opspace {

/// The defined (not undefined) symbols of `file`'s .dynsym section. Every offset and size is
/// checked against the file before it is read, and the tables are bounded, so that a truncated
/// or hostile file gives an error, never a crash or a huge allocation. Throws PluginError
/// "<file>: not a loadable shared library: <why>" for anything that is not an ELF shared object
/// of this host's class, byte order and machine.
std::vector<std::string> definedDynamicSymbols(const std::string& file);

}  // namespace opspace
