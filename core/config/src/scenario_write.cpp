// A resolved scenario written whole as YAML: the table's keys by their type (scenario_keys.cpp),
// the custom keys by the writers below. Every path absolute and every number exact, so that
// parsing the text gives the same scenario (tests/validation/test_run_config.cpp).
#include <charconv>
#include <filesystem>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "opspace/config/scenario_keys.hpp"
#include "opspace/config/scenario_yaml.hpp"

namespace opspace {

namespace {

using Emit = YAML::Emitter;

/// The shortest text that reads back as `v` (std::to_chars), with a '.' in its mantissa so that
/// YAML 1.1 readers (PyYAML: the report) take "1.0e-06" for a number too.
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  const std::size_t e = s.find('e');
  if (e != std::string::npos && s.find('.') == std::string::npos) s.insert(e, ".0");
  return s;
}

std::string absolutePath(const std::string& p) {
  return std::filesystem::absolute(p).lexically_normal().string();
}

template <class V>
void numbers(Emit& e, const V& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < v.size(); ++i) e << exact(v[i]);
  e << YAML::EndSeq;
}

void quoted(Emit& e, const std::string& text) {
  e << YAML::DoubleQuoted << text;
}

void writeName(Emit& e, const Scenario& s) {
  quoted(e, s.name);
}

void writeRobot(Emit& e, const Scenario& s) {
  quoted(e, absolutePath(s.robot_file));
}

void writeInitial(Emit& e, const Scenario& s) {
  e << YAML::BeginMap << YAML::Key << "q_rad" << YAML::Value;
  numbers(e, s.q0);
  e << YAML::Key << "qd_rad_s" << YAML::Value;
  numbers(e, s.qd0);
  e << YAML::EndMap;
}

// A joint waypoint ignores the pose keys (readWaypoint), so it has their defaults.
void writeWaypoint(Emit& e, const WaypointSpec& w) {
  e << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "duration_s" << YAML::Value << exact(w.duration_s);
  if (w.q_rad) {
    e << YAML::Key << "q_rad" << YAML::Value;
    numbers(e, *w.q_rad);
  } else {
    if (w.position_m) {
      e << YAML::Key << "position_m" << YAML::Value;
      numbers(e, *w.position_m);
    }
    e << YAML::Key << "delta_position_m" << YAML::Value;
    numbers(e, w.delta_position_m);
    e << YAML::Key << "delta_rotation_deg" << YAML::Value;
    numbers(e, w.delta_rotation_deg);
    e << YAML::Key << "frame" << YAML::Value;
    quoted(e, w.frame);
  }
  e << YAML::EndMap;
}

void writeTrajectory(Emit& e, const Scenario& s) {
  e << YAML::BeginMap;
  e << YAML::Key << "restart_min_duration_s" << YAML::Value << exact(s.restart_min_duration_s);
  e << YAML::Key << "waypoints" << YAML::Value << YAML::BeginSeq;
  for (const WaypointSpec& w : s.waypoints) writeWaypoint(e, w);
  e << YAML::EndSeq << YAML::EndMap;
}

// A value as it was written: a quoted scalar quoted again (a string), a plain one plain.
void writeParamValue(Emit& e, const ParamText& v) {
  switch (v.kind) {
    case ParamText::Kind::kScalar:
      if (v.quoted)
        quoted(e, v.text);
      else
        e << v.text;
      return;
    case ParamText::Kind::kSequence:
      e << YAML::Flow << YAML::BeginSeq;
      for (const ParamText& item : v.items) writeParamValue(e, item);
      e << YAML::EndSeq;
      return;
    case ParamText::Kind::kNull:
      e << YAML::Null;
      return;
    case ParamText::Kind::kOther:  // refused by every parameter type (never in a valid run)
      e << YAML::Flow << YAML::BeginMap << YAML::EndMap;
      return;
  }
}

void writePlugin(Emit& e, const PluginConfig& p) {
  e << YAML::BeginMap << YAML::Key << "name" << YAML::Value;
  quoted(e, p.name);  // a path is already absolute (resolvePluginName)
  if (p.params) {
    e << YAML::Key << "params" << YAML::Value;
    if (p.params->form != ParamBlock::Form::kMap) {
      e << YAML::Null;  // a block that is not a map is refused when the scenario is read
    } else {
      e << YAML::BeginMap;
      for (const ParamEntry& entry : p.params->entries) {
        e << YAML::Key << entry.key << YAML::Value;
        writeParamValue(e, entry.value);
      }
      e << YAML::EndMap;
    }
  }
  e << YAML::EndMap;
}

void writeStrategy(Emit& e, const Scenario& s) {
  writePlugin(e, s.strategy);
}

void writePotentials(Emit& e, const Scenario& s) {
  if (s.potentials.empty()) e << YAML::Flow;  // "[]" on the key's line
  e << YAML::BeginSeq;
  for (const PluginConfig& p : s.potentials) writePlugin(e, p);
  e << YAML::EndSeq;
}

void writePluginDirs(Emit& e, const Scenario& s) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const std::string& d : s.plugin_dirs) quoted(e, absolutePath(d));
  e << YAML::EndSeq;
}

void writeSettle(Emit& e, const Scenario& s) {
  e << exact(*s.goal.settle_s);
}

void writeWindowFrom(Emit& e, const Scenario& s) {
  quoted(e, absolutePath(s.metrics.window_from));
}

/// A key the table does not write by type: given (present), and how.
struct CustomWriter {
  const char* path;
  bool (*present)(const Scenario&);  ///< nullptr: always written.
  void (*write)(Emit&, const Scenario&);
};

const std::vector<CustomWriter>& customWriters() {
  static const std::vector<CustomWriter> w = {
      {"scenario", nullptr, writeName},
      {"robot", nullptr, writeRobot},
      {"initial", nullptr, writeInitial},
      {"trajectory", nullptr, writeTrajectory},
      {"strategy", nullptr, writeStrategy},
      {"potentials", nullptr, writePotentials},
      {"plugin_dirs", nullptr, writePluginDirs},
      {"goal.settle_s", [](const Scenario& s) { return s.goal.settle_s.has_value(); }, writeSettle},
      {"metrics.window_from", [](const Scenario& s) { return !s.metrics.window_from.empty(); },
       writeWindowFrom},
  };
  return w;
}

const CustomWriter* customWriter(const std::string& path) {
  for (const CustomWriter& w : customWriters())
    if (path == w.path) return &w;
  return nullptr;
}

std::string childPath(const std::string& block, const std::string& leaf) {
  return block.empty() ? leaf : block + "." + leaf;
}

const ScenarioKey& keyAt(const std::string& path) {
  for (const ScenarioKey& k : scenarioKeys())
    if (path == k.path) return k;
  throw std::logic_error("no scenario key " + path);
}

// Written: a typed key always, a block when a key under it is, a custom key by its writer (the
// base and keys read with their parent: never).
bool written(const ScenarioKey& k, const Scenario& s) {
  if (const CustomWriter* w = customWriter(k.path)) return !w->present || w->present(s);
  if (k.type == KeyType::kMap) {
    for (const std::string& leaf : childKeys(k.path))
      if (written(keyAt(childPath(k.path, leaf)), s)) return true;
    return false;
  }
  if (k.type != KeyType::kCustom) return true;
  if (k.read) throw std::logic_error(std::string("scenario key without a writer: ") + k.path);
  return false;
}

void writeTyped(Emit& e, const ScenarioKey& k, const Scenario& s) {
  const KeyValue v = k.get(s);
  switch (k.type) {
    case KeyType::kInt:
      e << std::to_string(v.integer);
      return;
    case KeyType::kBool:
      e << (v.flag ? "true" : "false");
      return;
    case KeyType::kText:
      quoted(e, v.text);
      return;
    case KeyType::kChoice:
      e << v.text;
      return;
    default:
      e << exact(v.real);
  }
}

void writeBlock(Emit& e, const Scenario& s, const std::string& block) {
  e << YAML::BeginMap;
  for (const std::string& leaf : childKeys(block)) {
    const ScenarioKey& k = keyAt(childPath(block, leaf));
    if (!written(k, s)) continue;
    e << YAML::Key << leaf << YAML::Value;
    if (const CustomWriter* w = customWriter(k.path))
      w->write(e, s);
    else if (k.type == KeyType::kMap)
      writeBlock(e, s, k.path);
    else
      writeTyped(e, k, s);
  }
  e << YAML::EndMap;
}

}  // namespace

std::string writeScenarioYaml(const Scenario& s) {
  Emit e;
  writeBlock(e, s, "");
  if (!e.good()) throw std::logic_error("scenario YAML: " + e.GetLastError());
  return std::string(e.c_str()) + "\n";
}

}  // namespace opspace
