// A config's params: block of a plugin, validated against the plugin's schema.
#include "opspace/config/plugin_params.hpp"

#include <cmath>
#include <stdexcept>

namespace opspace {

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::string forParam(const ParamSpec& s, const std::string& plugin) {
  return " for parameter '" + s.name + "' of plugin '" + plugin + "'";
}

// A number, integer or boolean is written plain: "0.1" (quoted) is a string, as in the scenario.
void refuseQuoted(const YamlNode& n, const std::string& expected) {
  if (n.isQuoted())
    n.fail(expected, "a quoted string " + n.describe() + " (write it without quotes)");
}

double readNumber(const YamlNode& n, const ParamSpec& s, const std::string& plugin) {
  refuseQuoted(n, "a number" + forParam(s, plugin));
  double v = 0.0;
  bool ok = n.isScalar();
  if (ok) {
    try {
      v = n.raw().as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) n.fail("a number" + forParam(s, plugin), n.describe());
  if (!std::isfinite(v)) n.fail("a finite number" + forParam(s, plugin), n.describe());
  if (!paramInRange(s, v)) n.fail("a number in " + paramRangeText(s), n.describe());
  return v;
}

ParamValue readValue(const YamlNode& n, const ParamSpec& s, const std::string& plugin) {
  switch (s.type) {
    case ParamType::kDouble:
      return readNumber(n, s, plugin);
    case ParamType::kInt: {
      refuseQuoted(n, "an integer" + forParam(s, plugin));
      long v = 0;
      bool ok = n.isScalar();
      if (ok) {
        try {
          v = n.raw().as<long>();  // rejects "1.5" and "1e3": integers only
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok) n.fail("an integer" + forParam(s, plugin), n.describe());
      if (!paramInRange(s, static_cast<double>(v)))
        n.fail("an integer in " + paramRangeText(s), n.describe());
      return v;
    }
    case ParamType::kBool: {
      refuseQuoted(n, "true or false" + forParam(s, plugin));
      if (n.isScalar()) {
        try {
          return n.raw().as<bool>();
        } catch (const YAML::Exception&) {
        }
      }
      n.fail("true or false" + forParam(s, plugin), n.describe());
    }
    case ParamType::kString: {
      if (!n.isScalar()) n.fail("a string" + forParam(s, plugin), n.describe());
      std::string v = n.raw().Scalar();
      if (s.choices.empty()) return v;
      for (const auto& c : s.choices)
        if (c == v) return v;
      n.fail("one of " + joined(s.choices) + forParam(s, plugin), n.describe());
    }
    case ParamType::kVector: {
      const std::string what = s.size > 0 ? "a sequence of " + std::to_string(s.size) + " numbers"
                                          : "a sequence of numbers";
      if (!n.isSequence() || (s.size > 0 && n.size() != s.size))
        n.fail(what + forParam(s, plugin), n.describe());
      std::vector<double> v;
      for (std::size_t i = 0; i < n.size(); ++i) v.push_back(readNumber(n.at(i), s, plugin));
      return v;
    }
  }
  throw std::logic_error("unknown parameter type");
}

}  // namespace

Params resolveParams(const ParamSchema& schema, const YamlNode* node, const std::string& plugin) {
  if (!node || !node->raw() || node->raw().IsNull()) return defaultParams(schema);
  if (!node->isMap())
    node->fail("a map of parameters of plugin '" + plugin + "'", node->describe());

  std::vector<std::string> names;
  for (const auto& s : schema.specs()) names.push_back(s.name);
  for (const auto& kv : node->raw()) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (schema.find(key)) continue;
    const std::string path = node->path().empty() ? key : node->path() + "." + key;
    YamlNode(kv.first, node->file(), path)
        .failMessage(
            "unknown parameter of plugin '" + plugin + "', " +
            (names.empty() ? "it takes no parameters" : "expected one of: " + joined(names)));
  }

  Params out;
  for (const auto& s : schema.specs())
    out.set(s.name, node->has(s.name) ? readValue(node->at(s.name), s, plugin) : s.default_value);
  return out;
}

Params YamlParams::resolve(const ParamSchema& schema, const std::string& plugin) const {
  return resolveParams(schema, node_, plugin);
}

std::optional<std::string> YamlParams::location() const {
  if (!node_) return std::nullopt;
  return node_->location();
}

}  // namespace opspace
