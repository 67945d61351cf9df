// Names that become path components (scenario names, controller labels, bench names): one safe
// character set, checked where the name is read, so that no name can leave its output folder.
#pragma once

#include <string>

#include "opspace/config/yaml_node.hpp"

namespace opspace {

/// The longest name accepted (a path component; file systems allow 255 bytes).
constexpr std::size_t kMaxNameLength = 64;

/// What a name must be, as the "expected ..." of an error message.
const char* nameRule();

/// True for 1 to kMaxNameLength characters of [A-Za-z0-9._-], the first not '.'.
bool isSafeName(const std::string& name);

/// The string value of `n` if it is a safe name; else a ConfigError naming the file, line and key
/// ("expected a name of ..., got '...'").
std::string checkedName(const YamlNode& n);

}  // namespace opspace
