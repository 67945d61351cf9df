// A plugin's params: block of a scenario or bench file, read against the plugin's schema.
#pragma once

#include <string>

#include "opspace/config/yaml_node.hpp"
#include "opspace/plugin/parameters.hpp"

namespace opspace {

/// Validates `node` (a map, or a null node for all defaults) against `schema`: unknown keys,
/// wrong types and out-of-range values throw ConfigError naming the file, line, key and plugin.
Params resolveParams(const ParamSchema& schema, const YamlNode* node, const std::string& plugin);

/// A params block (or nullptr: all defaults) as the plugin host reads it; holds the pointer only.
class YamlParams final : public ParamSource {
 public:
  explicit YamlParams(const YamlNode* node) : node_(node) {}
  Params resolve(const ParamSchema& schema, const std::string& plugin) const override;
  std::optional<std::string> location() const override;

 private:
  const YamlNode* node_;
};

}  // namespace opspace
