// A params: node read into a ParamBlock: every value's text and location, once.
#include "opspace/config/plugin_params.hpp"

namespace opspace {

namespace {

// `nested`: an element of a sequence, whose own sequences no parameter type takes.
ParamText readText(const YamlNode& n, bool nested) {
  ParamText t;
  t.got = n.describe();
  t.location = n.location();
  if (n.isScalar()) {
    t.kind = ParamText::Kind::kScalar;
    t.text = n.raw().Scalar();
    t.quoted = n.isQuoted();
  } else if (n.isSequence() && !nested) {
    t.kind = ParamText::Kind::kSequence;
    for (std::size_t i = 0; i < n.size(); ++i) t.items.push_back(readText(n.at(i), true));
  } else {
    t.kind = !n.raw() || n.raw().IsNull() ? ParamText::Kind::kNull : ParamText::Kind::kOther;
  }
  return t;
}

}  // namespace

ParamBlock readParamBlock(const YamlNode& node) {
  ParamBlock b;
  b.location = node.location();
  b.got = node.describe();
  if (!node.raw() || node.raw().IsNull()) return b;
  if (!node.isMap()) {
    b.form = ParamBlock::Form::kOther;
    return b;
  }
  b.form = ParamBlock::Form::kMap;
  for (const auto& kv : node.raw()) {
    ParamEntry e;
    e.key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    const std::string path = node.path().empty() ? e.key : node.path() + "." + e.key;
    e.key_location = YamlNode(kv.first, node.file(), path).location();
    e.value = readText(YamlNode(kv.second, node.file(), path), false);
    b.entries.push_back(std::move(e));
  }
  return b;
}

Params resolveParams(const ParamSchema& schema, const YamlNode* node, const std::string& plugin) {
  if (!node) return defaultParams(schema);
  const ParamBlock block = readParamBlock(*node);
  return resolveParamBlock(schema, &block, plugin);
}

YamlParams::YamlParams(const YamlNode* node) {
  if (node) block_ = readParamBlock(*node);
}

Params YamlParams::resolve(const ParamSchema& schema, const std::string& plugin) const {
  return ParamBlockSource(block_ ? &*block_ : nullptr).resolve(schema, plugin);
}

std::optional<std::string> YamlParams::location() const {
  return ParamBlockSource(block_ ? &*block_ : nullptr).location();
}

}  // namespace opspace
