// A params block resolved against a plugin's schema. A scalar's text is converted as yaml-cpp
// converts a scalar node ("1e3", ".inf", "yes"), so a block reads as its YAML node did.
#include "opspace/config/param_block.hpp"

#include <cmath>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "opspace/math/error.hpp"

namespace opspace {

namespace {

using Kind = ParamText::Kind;

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::string forParam(const ParamSpec& s, const std::string& plugin) {
  return " for parameter '" + s.name + "' of plugin '" + plugin + "'";
}

[[noreturn]] void failAt(const std::string& location, const std::string& message) {
  throw ConfigError(location + ": " + message);
}

[[noreturn]] void fail(const ParamText& v, const std::string& expected) {
  failAt(v.location, "expected " + expected + ", got " + v.got);
}

// A number, integer or boolean is written plain: "0.1" (quoted) is a string, as in the scenario.
void refuseQuoted(const ParamText& v, const std::string& expected) {
  if (v.kind == Kind::kScalar && v.quoted)
    failAt(v.location, "expected " + expected + ", got a quoted string " + v.got +
                           " (write it without quotes)");
}

// The scalar's text as yaml-cpp converts it; nothing when it does not convert.
template <class T>
std::optional<T> converted(const ParamText& v) {
  if (v.kind != Kind::kScalar) return std::nullopt;
  try {
    return YAML::Node(v.text).as<T>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

double readNumber(const ParamText& v, const ParamSpec& s, const std::string& plugin) {
  refuseQuoted(v, "a number" + forParam(s, plugin));
  const std::optional<double> d = converted<double>(v);
  if (!d) fail(v, "a number" + forParam(s, plugin));
  if (!std::isfinite(*d)) fail(v, "a finite number" + forParam(s, plugin));
  if (!paramInRange(s, *d)) fail(v, "a number in " + paramRangeText(s));
  return *d;
}

long readInt(const ParamText& v, const ParamSpec& s, const std::string& plugin) {
  refuseQuoted(v, "an integer" + forParam(s, plugin));
  const std::optional<long> i = converted<long>(v);  // rejects "1.5" and "1e3": integers only
  if (!i) fail(v, "an integer" + forParam(s, plugin));
  if (!paramInRange(s, static_cast<double>(*i))) fail(v, "an integer in " + paramRangeText(s));
  return *i;
}

std::vector<double> readVector(const ParamText& v, const ParamSpec& s, const std::string& plugin) {
  const std::string what =
      s.size > 0 ? "a sequence of " + std::to_string(s.size) + " numbers" : "a sequence of numbers";
  if (v.kind != Kind::kSequence || (s.size > 0 && v.items.size() != s.size))
    fail(v, what + forParam(s, plugin));
  std::vector<double> out;
  for (const ParamText& item : v.items) out.push_back(readNumber(item, s, plugin));
  return out;
}

ParamValue readValue(const ParamText& v, const ParamSpec& s, const std::string& plugin) {
  switch (s.type) {
    case ParamType::kDouble:
      return readNumber(v, s, plugin);
    case ParamType::kInt:
      return readInt(v, s, plugin);
    case ParamType::kBool: {
      refuseQuoted(v, "true or false" + forParam(s, plugin));
      const std::optional<bool> b = converted<bool>(v);
      if (!b) fail(v, "true or false" + forParam(s, plugin));
      return *b;
    }
    case ParamType::kString: {
      if (v.kind != Kind::kScalar) fail(v, "a string" + forParam(s, plugin));
      if (s.choices.empty()) return v.text;
      for (const auto& c : s.choices)
        if (c == v.text) return v.text;
      fail(v, "one of " + joined(s.choices) + forParam(s, plugin));
    }
    case ParamType::kVector:
      return readVector(v, s, plugin);
  }
  throw std::logic_error("unknown parameter type");
}

// The value as yaml-cpp emits the node it was read from (flow style).
void emitValue(YAML::Emitter& e, const ParamText& v) {
  switch (v.kind) {
    case Kind::kScalar:
      e << v.text;
      return;
    case Kind::kSequence:
      e << YAML::BeginSeq;
      for (const ParamText& item : v.items) emitValue(e, item);
      e << YAML::EndSeq;
      return;
    case Kind::kNull:
      e << YAML::Null;
      return;
    case Kind::kOther:  // a map: refused by every parameter type, its content not kept
      e << YAML::BeginMap << YAML::EndMap;
      return;
  }
}

}  // namespace

const ParamEntry* ParamBlock::find(const std::string& key) const {
  for (const ParamEntry& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

Params resolveParamBlock(const ParamSchema& schema, const ParamBlock* block,
                         const std::string& plugin) {
  if (!block || block->form == ParamBlock::Form::kNull) return defaultParams(schema);
  if (block->form != ParamBlock::Form::kMap)
    failAt(block->location,
           "expected a map of parameters of plugin '" + plugin + "', got " + block->got);

  std::vector<std::string> names;
  for (const auto& s : schema.specs()) names.push_back(s.name);
  for (const ParamEntry& e : block->entries)
    if (!schema.find(e.key))
      failAt(e.key_location,
             "unknown parameter of plugin '" + plugin + "', " +
                 (names.empty() ? "it takes no parameters" : "expected one of: " + joined(names)));

  Params out;
  for (const auto& s : schema.specs()) {
    const ParamEntry* e = block->find(s.name);
    out.set(s.name, e ? readValue(e->value, s, plugin) : s.default_value);
  }
  return out;
}

std::string paramBlockText(const ParamBlock& block) {
  YAML::Emitter e;
  e << YAML::Flow;
  if (block.form == ParamBlock::Form::kNull) {
    e << YAML::Null;
  } else {
    e << YAML::BeginMap;
    for (const ParamEntry& entry : block.entries) {
      e << YAML::Key << entry.key << YAML::Value;
      emitValue(e, entry.value);
    }
    e << YAML::EndMap;
  }
  return e.c_str();
}

Params ParamBlockSource::resolve(const ParamSchema& schema, const std::string& plugin) const {
  return resolveParamBlock(schema, block_, plugin);
}

std::optional<std::string> ParamBlockSource::location() const {
  if (!block_) return std::nullopt;
  return block_->location;
}

}  // namespace opspace
