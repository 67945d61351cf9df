// Plugin parameter schemas and resolved values (the config layer reads them from YAML).
#include "opspace/plugin/parameters.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "opspace/math/error.hpp"

namespace opspace {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::string rangeText(const ParamSpec& s) {
  std::string r = "[" + number(s.min) + ", " + number(s.max) + "]";
  if (!s.unit.empty()) r += " (" + s.unit + ")";
  return r;
}

bool inRange(const ParamSpec& s, double v) {
  return v >= s.min && v <= s.max;
}

// Schema declarations are plugin code: a bad one is a bug there, reported at load.
void checkDefault(const ParamSpec& s) {
  auto bad = [&](const std::string& why) {
    throw std::logic_error("parameter '" + s.name + "': default " +
                           paramValueText(s.default_value) + " " + why);
  };
  if (s.min > s.max) bad("has an empty range " + rangeText(s));
  if (const double* d = std::get_if<double>(&s.default_value); d && !inRange(s, *d))
    bad("outside " + rangeText(s));
  if (const long* i = std::get_if<long>(&s.default_value);
      i && !inRange(s, static_cast<double>(*i)))
    bad("outside " + rangeText(s));
  if (const auto* v = std::get_if<std::vector<double>>(&s.default_value)) {
    if (s.size > 0 && v->size() != s.size) bad("is not of size " + std::to_string(s.size));
    for (double x : *v)
      if (!inRange(s, x)) bad("outside " + rangeText(s));
  }
  if (const auto* str = std::get_if<std::string>(&s.default_value); str && !s.choices.empty()) {
    bool ok = false;
    for (const auto& c : s.choices) ok = ok || c == *str;
    if (!ok) bad("is not one of " + joined(s.choices));
  }
}

}  // namespace

// --- ParamSchema -------------------------------------------------------------------------

ParamSchema& ParamSchema::add(ParamSpec spec) {
  if (spec.name.empty()) throw std::logic_error("parameter with an empty name");
  if (find(spec.name)) throw std::logic_error("parameter '" + spec.name + "' declared twice");
  checkDefault(spec);
  specs_.push_back(std::move(spec));
  return *this;
}

ParamSchema& ParamSchema::addDouble(std::string name, double def, std::string unit, double min,
                                    double max, std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kDouble;
  s.default_value = def;
  s.unit = std::move(unit);
  s.min = min;
  s.max = max;
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::addInt(std::string name, long def, long min, long max,
                                 std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kInt;
  s.default_value = def;
  s.min = static_cast<double>(min);
  s.max = static_cast<double>(max);
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::addBool(std::string name, bool def, std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kBool;
  s.default_value = def;
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::addChoice(std::string name, std::string def,
                                    std::vector<std::string> choices, std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kString;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  s.description = std::move(description);
  return add(std::move(s));
}

ParamSchema& ParamSchema::addVector(std::string name, std::vector<double> def, std::size_t size,
                                    std::string unit, double min, double max,
                                    std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kVector;
  s.default_value = std::move(def);
  s.size = size;
  s.unit = std::move(unit);
  s.min = min;
  s.max = max;
  s.description = std::move(description);
  return add(std::move(s));
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

// --- Params ------------------------------------------------------------------------------

const ParamValue& Params::get(const std::string& name) const {
  for (const auto& [n, v] : values_)
    if (n == name) return v;
  throw std::logic_error("plugin parameter '" + name + "' is not in its schema");
}

template <class T>
static const T& typed(const ParamValue& v, const std::string& name, const char* type) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::logic_error("plugin parameter '" + name + "' is not a " + type);
}

double Params::getDouble(const std::string& name) const {
  return typed<double>(get(name), name, "double");
}
long Params::getInt(const std::string& name) const {
  return typed<long>(get(name), name, "int");
}
bool Params::getBool(const std::string& name) const {
  return typed<bool>(get(name), name, "bool");
}
const std::string& Params::getString(const std::string& name) const {
  return typed<std::string>(get(name), name, "string");
}
const std::vector<double>& Params::getVector(const std::string& name) const {
  return typed<std::vector<double>>(get(name), name, "vector");
}

Vec6 Params::getVec6(const std::string& name) const {
  const auto& v = getVector(name);
  if (v.size() != 6) throw std::logic_error("plugin parameter '" + name + "' is not of size 6");
  Vec6 out;
  for (int i = 0; i < 6; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

void Params::set(const std::string& name, ParamValue value) {
  for (auto& [n, v] : values_)
    if (n == name) {
      v = std::move(value);
      return;
    }
  values_.emplace_back(name, std::move(value));
}

bool paramInRange(const ParamSpec& spec, double value) {
  return inRange(spec, value);
}

std::string paramRangeText(const ParamSpec& spec) {
  return rangeText(spec);
}

Params defaultParams(const ParamSchema& schema) {
  Params out;
  for (const auto& s : schema.specs()) out.set(s.name, s.default_value);
  return out;
}

const char* paramTypeName(ParamType type) {
  switch (type) {
    case ParamType::kDouble:
      return "double";
    case ParamType::kInt:
      return "int";
    case ParamType::kBool:
      return "bool";
    case ParamType::kString:
      return "string";
    case ParamType::kVector:
      return "vector";
  }
  return "?";
}

std::string paramValueText(const ParamValue& value) {
  struct Text {
    std::string operator()(double v) const { return number(v); }
    std::string operator()(long v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return v; }
    std::string operator()(const std::vector<double>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
      return s + "]";
    }
  };
  return std::visit(Text{}, value);
}

}  // namespace opspace
