// Typed plugin parameters: a schema declared by each plugin (name, type, default, unit, range,
// description) and the values resolved from a config against it, validated at load.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "opspace/math/types.hpp"

namespace opspace {

enum class ParamType { kDouble, kInt, kBool, kString, kVector };

/// A value of any ParamType; kVector holds a list of numbers.
using ParamValue = std::variant<double, long, bool, std::string, std::vector<double>>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  ParamValue default_value = 0.0;
  std::string unit;  ///< "" for unitless; SI otherwise ("m", "rad", "1/s^2", "N m").
  double min = -std::numeric_limits<double>::infinity();  ///< For numbers and vector elements.
  double max = std::numeric_limits<double>::infinity();
  std::size_t size = 0;              ///< Required length of a kVector (0: any).
  std::vector<std::string> choices;  ///< Allowed values of a kString (empty: any).
  std::string description;
};

/// The parameters a plugin accepts. Built once by the plugin's static schema().
class ParamSchema {
 public:
  ParamSchema& addDouble(std::string name, double def, std::string unit, double min, double max,
                         std::string description);
  ParamSchema& addInt(std::string name, long def, long min, long max, std::string description);
  ParamSchema& addBool(std::string name, bool def, std::string description);
  ParamSchema& addChoice(std::string name, std::string def, std::vector<std::string> choices,
                         std::string description);
  ParamSchema& addVector(std::string name, std::vector<double> def, std::size_t size,
                         std::string unit, double min, double max, std::string description);
  /// A spec as it is (e.g. another schema's), checked like the others.
  ParamSchema& add(ParamSpec spec);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;

 private:
  std::vector<ParamSpec> specs_;
};

/// Resolved parameter values: every parameter of the schema, from the config or its default.
class Params {
 public:
  Params() = default;
  double getDouble(const std::string& name) const;
  long getInt(const std::string& name) const;
  bool getBool(const std::string& name) const;
  const std::string& getString(const std::string& name) const;
  const std::vector<double>& getVector(const std::string& name) const;
  Vec6 getVec6(const std::string& name) const;

  void set(const std::string& name, ParamValue value);
  const std::vector<std::pair<std::string, ParamValue>>& values() const { return values_; }

 private:
  const ParamValue& get(const std::string& name) const;
  std::vector<std::pair<std::string, ParamValue>> values_;
};

/// Defaults only.
Params defaultParams(const ParamSchema& schema);

/// Where a plugin's parameter values come from: a config's params block (the config layer holds
/// it as a ParamBlock, opspace/config/param_block.hpp), resolved against the plugin's schema at
/// load.
class ParamSource {
 public:
  virtual ~ParamSource() = default;
  /// Every parameter of `schema`, validated; throws ConfigError naming the key and `plugin`.
  virtual Params resolve(const ParamSchema& schema, const std::string& plugin) const = 0;
  /// Where the values were written ("file:line: key 'params'"); nothing without a block.
  virtual std::optional<std::string> location() const = 0;
};

/// A value inside the spec's [min, max], and that range as text ("[0, 1] (m)").
bool paramInRange(const ParamSpec& spec, double value);
std::string paramRangeText(const ParamSpec& spec);

/// "double", "int", ... and a value as text, for `opspace plugins --describe`.
const char* paramTypeName(ParamType type);
std::string paramValueText(const ParamValue& value);

}  // namespace opspace
