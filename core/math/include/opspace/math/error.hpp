// Errors on user input. Internal invariants are asserts, never these.
#pragma once

#include <stdexcept>
#include <string>

namespace opspace {

namespace detail {

/// The message with its control characters as escapes ("\n", "\x01"): a quoted YAML key or value
/// (or a path) may hold a line break, and a message must stay the one line the CLI prints.
inline std::string oneLine(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  for (const char ch : message) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xf];
    }
  }
  return out;
}

}  // namespace detail

/// A bad file, key or value supplied by the user. The message is one line that names the file
/// (and line, when known), the key, what was expected and what was found.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(detail::oneLine(message)) {}
};

/// A plugin that cannot be found, loaded or configured; the message (one line) names the plugin
/// and file.
class PluginError : public std::runtime_error {
 public:
  explicit PluginError(const std::string& message) : std::runtime_error(detail::oneLine(message)) {}
};

}  // namespace opspace
