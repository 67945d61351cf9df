// A plugin's params: block of a scenario or bench file, read from YAML into a ParamBlock
// (opspace/config/param_block.hpp), the form a Scenario holds.
#pragma once

#include <string>

#include "opspace/config/param_block.hpp"
#include "opspace/config/yaml_node.hpp"

namespace opspace {

/// The params node as a ParamBlock (a map or null; anything else kept, to be refused at resolve).
ParamBlock readParamBlock(const YamlNode& node);

/// resolveParams of `node` (nullptr or a null node: all defaults), read as a ParamBlock.
Params resolveParams(const ParamSchema& schema, const YamlNode* node, const std::string& plugin);

/// A params node (or nullptr: all defaults) as the plugin host reads it (tests build params from
/// YAML text with it): the node read into a ParamBlock of its own.
class YamlParams final : public ParamSource {
 public:
  explicit YamlParams(const YamlNode* node);
  Params resolve(const ParamSchema& schema, const std::string& plugin) const override;
  std::optional<std::string> location() const override;

 private:
  std::optional<ParamBlock> block_;
};

}  // namespace opspace
