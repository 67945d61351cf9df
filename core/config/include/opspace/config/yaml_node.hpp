// A YAML node that knows its file and key path, so that every error on user input is one line:
//   "<file>:<line>: key '<path>': expected <what>, got <what was found>".
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "opspace/math/types.hpp"

namespace opspace {

class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string path);

  /// Parses a whole file ("-": standard input), read through readInputFile (at most 16 MiB,
  /// opspace/config/input_file.hpp). Throws ConfigError for a missing or unreadable file, a syntax
  /// error (with its line), an empty document, a key given twice in one map, or a structure
  /// beyond the limits of core/config/src/yaml_guard.hpp (nesting, entries, nodes, key length).
  static YamlNode loadFile(const std::string& path);
  /// Parses text (for tests and embedded defaults); `file` names it in messages.
  static YamlNode loadString(const std::string& text, const std::string& file);

  bool has(const std::string& key) const;
  /// A required key of a map; throws "missing key".
  YamlNode at(const std::string& key) const;
  /// The i-th element of a sequence.
  YamlNode at(std::size_t i) const;
  std::size_t size() const;
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  /// A scalar written as a string: quoted ('0.1', "0.1"), a block scalar or tagged !!str. Never a
  /// number, an integer or a boolean (asDouble, asInt and asBool refuse it).
  bool isQuoted() const;
  /// The keys of a map, in file order.
  std::vector<std::string> keys() const;

  /// Throws for the first key of this map not in `allowed` ("unknown key ..., expected one of").
  void requireOnlyKeys(std::initializer_list<const char*> allowed) const;
  void requireOnlyKeys(const std::vector<std::string>& allowed) const;

  double asDouble() const;                        ///< A finite number (unquoted).
  double asDoubleIn(double lo, double hi) const;  ///< A finite number in [lo, hi].
  long asInt() const;                             ///< An integer (unquoted) that fits a long.
  long asIntIn(long lo, long hi) const;           ///< An integer in [lo, hi].
  bool asBool() const;                            ///< true or false (unquoted).
  std::string asString() const;
  std::vector<double> asDoubles() const;               ///< A sequence of finite numbers.
  std::vector<double> asDoubles(std::size_t n) const;  ///< ... of exactly n.
  Vec3 asVec3() const;
  Vec6 asVec6() const;
  Vec3 asVec3In(double lo, double hi) const;  ///< Each element a finite number in [lo, hi].
  Vec6 asVec6In(double lo, double hi) const;

  /// Throws ConfigError "<file>:<line>: key '<path>': expected <expected>, got <got>".
  [[noreturn]] void fail(const std::string& expected, const std::string& got) const;
  /// Throws ConfigError "<file>:<line>: key '<path>': <message>".
  [[noreturn]] void failMessage(const std::string& message) const;
  /// "<file>:<line>: key '<path>'" (the line and key when known), the prefix of the messages.
  std::string location() const;
  /// What this node holds, for messages: "'abc'", "a map", "a sequence of 3", "nothing".
  std::string describe() const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;
  const YAML::Node& raw() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace opspace
