// The keys of a scenario file, listed once (scenario_keys.cpp): each key's path, type, range,
// meaning, where its value goes and how it is hashed. The table drives the parsing
// (applyScenarioKeys), the allowed keys of every block, the imperfections' part of
// canonicalText, the bench's JSON of the imperfections and docs/scenario-config.md's key list
// (a test compares the two).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "opspace/config/scenario.hpp"
#include "opspace/config/yaml_node.hpp"

namespace opspace {

class JsonWriter;

/// What a key's value is. kReal and kInt: in [lo, hi]; kPositive: in (0, hi]; kDuration: a
/// segment duration in [1 ms, hi] s; kChoice: one of `choices`; kMap: a block of the keys under
/// it; kCustom: read by its own function (`form` says what it takes).
enum class KeyType { kMap, kReal, kPositive, kDuration, kInt, kBool, kText, kChoice, kCustom };

/// How a key enters canonicalText (and so the config hash). kAlways: always written (and in the
/// bench's JSON); kWhenSet: written, with the kWithSet keys, only when one of the kWhenSet keys
/// is off its default, so that the hash of a scenario without these later keys stays as it was.
enum class KeyHash { kNone, kAlways, kWhenSet, kWithSet };

/// A key's value as the table moves it.
struct KeyValue {
  double real = 0;
  long integer = 0;
  bool flag = false;
  std::string text;
};

struct ScenarioKey {
  const char* path;  ///< "imperfections.q_noise_std_rad"; "[]" marks a sequence's elements.
  KeyType type;
  double lo, hi;
  const char* choices;        ///< kChoice: "a|b".
  const char* what;           ///< One line for the docs.
  const char* form;           ///< kCustom: what it takes; otherwise nullptr (from the type).
  const char* fixed_default;  ///< The docs' default when it is not the value of Scenario{}.
  void (*set)(Scenario&, const KeyValue&);
  KeyValue (*get)(const Scenario&);
  /// kCustom: reads the key's node; nullptr: read elsewhere (base, a sequence's elements).
  void (*read)(const YamlNode&, const std::string& dir, Scenario&);
  void (*reset)(Scenario&);  ///< A block that replaces the base's block whole: its reset.
  /// Called after the key's turn in its block, given or not (cross-checks).
  void (*check)(const YamlNode& block, const Scenario&);
  const char* hash_name;  ///< Its name in canonicalText (KeyHash other than kNone).
  KeyHash hash;
};

/// Every key, each block followed by the keys under it, in the order they are read.
const std::vector<ScenarioKey>& scenarioKeys();
/// The names of the keys directly under `block` ("" for the top level, "trajectory.waypoints[]"
/// for a waypoint), in table order.
std::vector<std::string> childKeys(const std::string& block);
/// The top-level keys a scenario without `base` must give, in table order.
std::vector<std::string> requiredKeys();
/// The text of a value of `k` as the docs show it (numbers as %g, booleans true/false).
std::string keyValueText(const ScenarioKey& k, const KeyValue& v);

/// The imperfections' lines of canonicalText.
void writeImperfectionsCanonical(std::ostream& os, const Scenario& s);
/// The bench's JSON object of a scenario's imperfections (the kAlways keys).
void writeImperfectionsJson(JsonWriter& w, const Scenario& s);

}  // namespace opspace
