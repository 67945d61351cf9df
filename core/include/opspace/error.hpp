// Errors on user input. Internal invariants are asserts, never these.
#pragma once

#include <stdexcept>
#include <string>

namespace opspace {

/// A bad file, key or value supplied by the user. The message is one line that names the file
/// (and line, when known), the key, what was expected and what was found.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A plugin that cannot be found, loaded or configured; the message names the plugin and file.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace opspace
