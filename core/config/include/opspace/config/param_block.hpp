// A plugin's params: block as written, read once when the scenario is loaded (no YAML in it):
// each entry's key, its value as text and where it was written. ParamBlockSource resolves it
// against the plugin's schema when the plugin host creates the plugin.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "opspace/plugin/parameters.hpp"

namespace opspace {

/// One value as written: a scalar's text, a sequence of values, or something else (a map,
/// nothing), kept for the messages that refuse it.
struct ParamText {
  enum class Kind { kScalar, kSequence, kNull, kOther };
  Kind kind = Kind::kNull;
  std::string text;              ///< kScalar: its text (without quotes).
  bool quoted = false;           ///< kScalar written as a string ('0.1', "0.1", !!str).
  std::vector<ParamText> items;  ///< kSequence: its elements (a nested sequence: kOther).
  std::string got;               ///< What it holds, for messages: "'abc'", "a map", "nothing".
  std::string location;          ///< "file:line: key 'strategy.params.kp'".
};

struct ParamEntry {
  std::string key;           ///< "?" for a key that is not a scalar.
  std::string key_location;  ///< The key's own line, for an unknown key.
  ParamText value;
};

/// A params: block: a map (or nothing: all defaults), its entries in file order.
struct ParamBlock {
  enum class Form { kMap, kNull, kOther };
  Form form = Form::kNull;
  std::string got;       ///< What it holds when not a map ("a sequence of 2").
  std::string location;  ///< "file:line: key 'strategy.params'".
  std::vector<ParamEntry> entries;

  const ParamEntry* find(const std::string& key) const;
};

/// Validates `block` (nullptr: all defaults) against `schema`: unknown keys, wrong types and
/// out-of-range values throw ConfigError naming the file, line, key and plugin.
Params resolveParamBlock(const ParamSchema& schema, const ParamBlock* block,
                         const std::string& plugin);

/// The block as one line of flow YAML ("{blend: false}"), the params part of canonicalText.
std::string paramBlockText(const ParamBlock& block);

/// A params block (or nullptr: all defaults) as the plugin host reads it; holds the pointer only.
class ParamBlockSource final : public ParamSource {
 public:
  explicit ParamBlockSource(const ParamBlock* block) : block_(block) {}
  Params resolve(const ParamSchema& schema, const std::string& plugin) const override;
  std::optional<std::string> location() const override;

 private:
  const ParamBlock* block_;
};

}  // namespace opspace
