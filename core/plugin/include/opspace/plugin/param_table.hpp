// A plugin's parameters declared once: each entry is a schema line (name, type, default, unit,
// range, description) and where its value goes in the plugin's config struct C (a field, or a
// setter such as degToRad(&C::band) or a string mapped to an enum), plus cross-checks on the
// result (enter < exit). schema() and configure() both come from the table, so they cannot drift:
//   static const opspace::ParamTable<Config>& table() {
//     static const auto t = opspace::ParamTable<Config>()
//         .real("gain", 2.0, "N m", 0.0, 1e3, "Torque scale", &Config::gain)
//         .check([](const Config& c) { if (...) throw opspace::ConfigError("..."); });
//     return t;
//   }
//   static opspace::ParamSchema schema() { return table().schema(); }
//   void configure(const opspace::Params& p, const opspace::Model&) override { c_ =
//   table().read(p); }
#pragma once

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "opspace/math/types.hpp"
#include "opspace/plugin/parameters.hpp"

namespace opspace {

/// Degrees to radians, the factor the plugins use (pi / 180).
constexpr double kParamDegToRad = 3.14159265358979323846 / 180.0;

template <class C>
class ParamTable {
 public:
  using Check = std::function<void(const C&)>;

  /// A double in [min, max]; `to`: a `double C::*` field or a setter `void(C&, double)`.
  template <class To>
  ParamTable& real(std::string name, double def, std::string unit, double min, double max,
                   std::string doc, To to) {
    schema_.addDouble(name, def, std::move(unit), min, max, std::move(doc));
    return bind(std::move(name), std::move(to), &Params::getDouble);
  }
  /// An integer in [min, max]; `to`: a `long C::*` field or a setter `void(C&, long)`.
  template <class To>
  ParamTable& integer(std::string name, long def, long min, long max, std::string doc, To to) {
    schema_.addInt(name, def, min, max, std::move(doc));
    return bind(std::move(name), std::move(to), &Params::getInt);
  }
  /// true or false; `to`: a `bool C::*` field or a setter `void(C&, bool)`.
  template <class To>
  ParamTable& flag(std::string name, bool def, std::string doc, To to) {
    schema_.addBool(name, def, std::move(doc));
    return bind(std::move(name), std::move(to), &Params::getBool);
  }
  /// One of the names of `options` (in their order), stored as its value (an enum, a bool...).
  template <class E, class To>
  ParamTable& choice(std::string name, std::string def,
                     std::vector<std::pair<std::string, E>> options, std::string doc, To to) {
    std::vector<std::string> names;
    for (const auto& o : options) names.push_back(o.first);
    schema_.addChoice(name, std::move(def), std::move(names), std::move(doc));
    binders_.push_back([name, options = std::move(options), to](const Params& p, C& c) {
      const std::string& v = p.getString(name);
      for (const auto& o : options)
        if (o.first == v) return assign(to, c, o.second);
    });
    return *this;
  }
  /// Six numbers, each in [min, max]; `to`: a `Vec6 C::*` field or a setter `void(C&, Vec6)`.
  template <class To>
  ParamTable& vec6(std::string name, std::vector<double> def, std::string unit, double min,
                   double max, std::string doc, To to) {
    schema_.addVector(name, std::move(def), 6, std::move(unit), min, max, std::move(doc));
    return bind(std::move(name), std::move(to), &Params::getVec6);
  }
  /// Another table's parameters (in its order, its checks included), read into c.*field.
  template <class S>
  ParamTable& include(S C::*field, const ParamTable<S>& sub) {
    for (const auto& s : sub.schema().specs()) schema_.add(s);
    binders_.push_back([field, sub](const Params& p, C& c) { sub.readInto(p, c.*field); });
    return *this;
  }
  /// A cross-check on the config (e.g. enter < exit), run in declaration order: after the values
  /// declared before it. It throws ConfigError with its one-line message.
  ParamTable& check(Check c) {
    binders_.push_back([c = std::move(c)](const Params& /*p*/, const C& cfg) { c(cfg); });
    return *this;
  }

  const ParamSchema& schema() const { return schema_; }

  /// Every value of `p` (resolved against schema()) into `c`, and the checks, in their order.
  void readInto(const Params& p, C& c) const {
    for (const auto& b : binders_) b(p, c);
  }
  /// The same into a default-constructed C.
  C read(const Params& p) const {
    C c{};
    readInto(p, c);
    return c;
  }

 private:
  template <class To, class V>
  static void assign(const To& to, C& c, V&& v) {
    if constexpr (std::is_member_object_pointer_v<To>)
      c.*to = std::forward<V>(v);
    else
      to(c, std::forward<V>(v));
  }
  template <class To, class Get>
  ParamTable& bind(std::string name, To to, Get get) {
    binders_.push_back([name = std::move(name), to = std::move(to), get](const Params& p, C& c) {
      assign(to, c, (p.*get)(name));
    });
    return *this;
  }

  ParamSchema schema_;
  std::vector<std::function<void(const Params&, C&)>> binders_;
};

/// Setter of a field in radians from a value in degrees (a number or six of them).
template <class C>
auto degToRad(double C::*field) {
  return [field](C& c, double deg) { c.*field = deg * kParamDegToRad; };
}
template <class C>
auto degToRad(Vec6 C::*field) {
  return [field](C& c, const Vec6& deg) { c.*field = deg * kParamDegToRad; };
}

}  // namespace opspace
