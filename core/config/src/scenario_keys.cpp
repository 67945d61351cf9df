// The keys of a scenario file: the one table (scenario_keys.hpp), and the parsing it drives.
#include "opspace/config/scenario_keys.hpp"

#include <climits>
#include <cstdio>

#include "opspace/config/json_writer.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "scenario_read.hpp"

namespace opspace {

namespace {

namespace rd = scenario_read;

KeyValue realValue(double v) {
  KeyValue k;
  k.real = v;
  return k;
}
KeyValue intValue(long v) {
  KeyValue k;
  k.integer = v;
  return k;
}
KeyValue flagValue(bool v) {
  KeyValue k;
  k.flag = v;
  return k;
}
KeyValue textValue(std::string v) {
  KeyValue k;
  k.text = std::move(v);
  return k;
}

// Setter and getter of a Scenario member `expr` of each value type.
#define OPSPACE_REAL(expr)                                 \
  [](Scenario& s, const KeyValue& v) { s.expr = v.real; }, \
      [](const Scenario& s) { return realValue(s.expr); }
#define OPSPACE_INT(expr)                                                                    \
  [](Scenario& s, const KeyValue& v) { s.expr = static_cast<decltype(s.expr)>(v.integer); }, \
      [](const Scenario& s) { return intValue(static_cast<long>(s.expr)); }
#define OPSPACE_FLAG(expr)                                 \
  [](Scenario& s, const KeyValue& v) { s.expr = v.flag; }, \
      [](const Scenario& s) { return flagValue(s.expr); }
#define OPSPACE_TEXT(expr)                                 \
  [](Scenario& s, const KeyValue& v) { s.expr = v.text; }, \
      [](const Scenario& s) { return textValue(s.expr); }
// An enum member of two values, read from their texts `a` (value 0) and `b` (value 1).
#define OPSPACE_ENUM(expr, type, a, b)                                              \
  [](Scenario& s, const KeyValue& v) { s.expr = v.text == a ? type(0) : type(1); }, \
      [](const Scenario& s) { return textValue(s.expr == type(0) ? a : b); }

using Set = void (*)(Scenario&, const KeyValue&);
using Get = KeyValue (*)(const Scenario&);
using Read = void (*)(const YamlNode&, const std::string&, Scenario&);
using Reset = void (*)(Scenario&);
using Check = void (*)(const YamlNode&, const Scenario&);

ScenarioKey map(const char* path, const char* what, Reset reset = nullptr) {
  return {path,    KeyType::kMap, 0,       0,     nullptr, what,    nullptr,       nullptr,
          nullptr, nullptr,       nullptr, reset, nullptr, nullptr, KeyHash::kNone};
}
ScenarioKey custom(const char* path, const char* form, const char* def, const char* what,
                   Read read = nullptr) {
  return {path,    KeyType::kCustom, 0,    0,       nullptr, what,    form,          def,
          nullptr, nullptr,          read, nullptr, nullptr, nullptr, KeyHash::kNone};
}
ScenarioKey typed(const char* path, KeyType type, double lo, double hi, const char* what, Set set,
                  Get get, const char* hash_name = nullptr, KeyHash hash = KeyHash::kNone,
                  Check check = nullptr) {
  return {path, type, lo,      hi,      nullptr, what,      nullptr, nullptr,
          set,  get,  nullptr, nullptr, check,   hash_name, hash};
}
ScenarioKey choice(const char* path, const char* choices, const char* what, Set set, Get get,
                   const char* hash_name = nullptr, KeyHash hash = KeyHash::kNone,
                   Check check = nullptr) {
  return {path, KeyType::kChoice, 0,       0,     choices,   what, nullptr, nullptr, set,
          get,  nullptr,          nullptr, check, hash_name, hash};
}

// The docs' default of a key that a scenario without `base` must give.
constexpr const char* kRequired = "required";

ScenarioKey withDefault(ScenarioKey k, const char* fixed_default) {
  k.fixed_default = fixed_default;
  return k;
}

void resetControl(Scenario& s) {
  // A block replaces the base's block whole (as imperfections does): an ideal variant's control
  // block must not inherit the realistic base's friction compensation.
  const Scenario defaults;
  s.rate_hz = defaults.rate_hz;
  s.gains = defaults.gains;
  s.compensation = defaults.compensation;
  s.friction_compensation = defaults.friction_compensation;
}

constexpr KeyType kReal = KeyType::kReal;
constexpr KeyType kPositive = KeyType::kPositive;
constexpr KeyType kBool = KeyType::kBool;
constexpr KeyHash kAlways = KeyHash::kAlways;
constexpr KeyHash kWhenSet = KeyHash::kWhenSet;

std::vector<ScenarioKey> topKeys() {
  return {
      custom("base", "a scenario file", "none",
             "start from that scenario (relative to this file); the keys given here replace "
             "its keys"),
      custom("scenario", "a name", kRequired,
             "the run's name (1 to 64 of A-Z a-z 0-9 . _ -, not starting with .)", rd::readName),
      typed("description", KeyType::kText, 0, 0, "free text", OPSPACE_TEXT(description)),
      custom("robot", "a robot file", kRequired, "the robot description (relative to this file)",
             rd::readRobot),
      custom("initial", "a map", kRequired, "where the arm starts", rd::readInitial),
      custom("initial.q_deg", "6 numbers (deg)", "", "initial joint angles (or q_rad, or pose)"),
      custom("initial.q_rad", "6 numbers (rad)", "", "initial joint angles in radians"),
      custom("initial.pose", "a pose name", "", "a named pose of the robot file"),
      custom("initial.qd_deg_s", "6 numbers in [-1e4, 1e4] (deg/s)", "0",
             "initial joint speeds (or qd_rad_s)"),
      custom("initial.qd_rad_s", "6 numbers (rad/s)", "0", "initial joint speeds in rad/s"),
      custom("trajectory", "a map", kRequired, "the path to follow", rd::readTrajectory),
      custom("trajectory.waypoints", "a non-empty sequence", "required",
             "each waypoint starts where the previous one ended (the first at the pose at q0)"),
      custom("trajectory.waypoints[].duration_s", "a duration in [0.001, 1e4] s", "1",
             "time to reach the waypoint"),
      custom("trajectory.waypoints[].q_deg", "6 numbers (deg)", "",
             "target pose: forward kinematics of these angles (or q_rad)"),
      custom("trajectory.waypoints[].q_rad", "6 numbers (rad)", "", "the same in radians"),
      custom("trajectory.waypoints[].position_m", "3 numbers in [-100, 100] (m)", "",
             "absolute wrist-centre position in {0} (the delta added after)"),
      custom("trajectory.waypoints[].delta_position_m", "3 numbers in [-100, 100] (m)", "0",
             "wrist-centre displacement, in `frame`"),
      custom("trajectory.waypoints[].delta_rotation_deg", "3 numbers in [-1e4, 1e4] (deg)", "0",
             "rotation vector (axis * angle), in `frame`, pre-multiplied"),
      custom("trajectory.waypoints[].frame", "\"0\", \"1\", \"B\", \"4\" or \"6\"", "\"0\"",
             "the axes of the deltas, at the initial q"),
      custom("trajectory.restart_min_duration_s", "a duration in [0.001, 100] s", "0.5",
             "shortest new segment of a re-anchor when no time remains (Section 8)"),
  };
}

std::vector<ScenarioKey> controlKeys() {
  return {
      map("control", "the controller's rate, gains and compensations", resetControl),
      typed("control.rate_hz", kReal, 10.0, 100000.0, "control rate (Hz)", OPSPACE_REAL(rate_hz)),
      map("control.gains", "task-space PD gains (eq. 3)"),
      typed("control.gains.kp_pos", kReal, 0.0, 1e6, "position stiffness (1/s^2)",
            OPSPACE_REAL(gains.kp_pos)),
      typed("control.gains.kv_pos", kReal, 0.0, 1e4, "position damping (1/s)",
            OPSPACE_REAL(gains.kv_pos)),
      typed("control.gains.kp_ori", kReal, 0.0, 1e6, "orientation stiffness (1/s^2)",
            OPSPACE_REAL(gains.kp_ori)),
      typed("control.gains.kv_ori", kReal, 0.0, 1e4, "orientation damping (1/s)",
            OPSPACE_REAL(gains.kv_ori)),
      choice("control.null_space_compensation", "full|task_only",
             "task_only: the paper's literal eq. 1-2",
             OPSPACE_ENUM(compensation, NullSpaceCompensation, "full", "task_only")),
      choice("control.friction_compensation", "none|model",
             "model: joint friction compensation from the controller's model",
             OPSPACE_ENUM(friction_compensation, FrictionCompensation, "none", "model")),
      custom("strategy", "a map", kRequired, "the strategy plugin", rd::readStrategy),
      custom("strategy.name", "a plugin name or path", "required",
             "looked up in the plugin folders; a path is relative to this file"),
      custom("strategy.params", "a map", "defaults",
             "the plugin's parameters (`opspace plugins --describe NAME`)"),
      custom("potentials", "a sequence", "none",
             "null-space potentials, in order; each gets the degenerate directions",
             rd::readPotentials),
      custom("potentials[].name", "a plugin name or path", "required", "as strategy.name"),
      custom("potentials[].params", "a map", "defaults", "as strategy.params"),
      custom("plugin_dirs", "a sequence of folders", "none",
             "extra plugin folders (relative to this file; each must exist)", rd::readPluginDirs),
      withDefault(
          typed("duration_s", kPositive, 0, 1e4, "length of the run (s)", OPSPACE_REAL(duration_s)),
          kRequired),
      typed("seed", KeyType::kInt, 0, static_cast<double>(LONG_MAX),
            "noise and model errors are drawn from it", OPSPACE_INT(seed)),
  };
}

std::vector<ScenarioKey> imperfectionKeys() {
  return {
      map("imperfections", "the conditions of the run (all default to none)",
          [](Scenario& s) { s.imperfections = Imperfections{}; }),
      typed("imperfections.plant_friction", kBool, 0, 0,
            "viscous and smooth Coulomb friction in the plant (robot file)",
            OPSPACE_FLAG(imperfections.plant_friction), "friction", kAlways),
      typed("imperfections.model_mass_error_pct", kReal, 0.0, 90.0,
            "controller model: each link mass x U[1-e, 1+e] (%, seeded)",
            OPSPACE_REAL(imperfections.model_mass_error_pct), "mass_err", kAlways),
      typed("imperfections.model_inertia_error_pct", kReal, 0.0, 90.0,
            "... and each link inertia (%)", OPSPACE_REAL(imperfections.model_inertia_error_pct),
            "inertia_err", kAlways),
      typed("imperfections.q_noise_std_rad", kReal, 0.0, 0.1,
            "Gaussian noise on measured q (rad, seeded)",
            OPSPACE_REAL(imperfections.q_noise_std_rad), "q_noise", kAlways),
      typed("imperfections.q_quantum_rad", kReal, 0.0, 0.1,
            "encoder resolution (rad): 0 (none) or at least 1e-9",
            OPSPACE_REAL(imperfections.q_quantum_rad), "q_quantum", kAlways, rd::checkQuantum),
      typed("imperfections.qd_noise_std_rad_s", kReal, 0.0, 10.0,
            "Gaussian noise on measured q' (rad/s; qd_estimator noise)",
            OPSPACE_REAL(imperfections.qd_noise_std_rad_s), "qd_noise", kAlways),
      typed("imperfections.control_delay_cycles", KeyType::kInt, 0, 100,
            "torque applied this many cycles late", OPSPACE_INT(imperfections.control_delay_cycles),
            "delay", kAlways),
      typed("imperfections.model_friction_error_pct", kReal, 0.0, 90.0,
            "controller model: each joint's friction x U[1-e, 1+e] (%, seeded)",
            OPSPACE_REAL(imperfections.model_friction_error_pct), "friction_err", kWhenSet),
      typed("imperfections.plant_stiction", kBool, 0, 0,
            "with plant_friction: a breakaway peak the model lacks (docs/plant.md)",
            OPSPACE_FLAG(imperfections.plant_stiction), "stiction", kWhenSet),
      choice("imperfections.qd_estimator", "noise|encoder_difference",
             "q' measured: true q' + noise, or differenced encoder counts, low-passed",
             OPSPACE_TEXT(imperfections.qd_estimator), "qd_estimator", kWhenSet),
      // Upper bound: the Nyquist frequency of the fastest control rate accepted (100 kHz). Only
      // encoder_difference uses it, which puts the line into the hash.
      typed("imperfections.qd_filter_hz", kPositive, 0, 5e4,
            "encoder_difference: cutoff of its first-order low-pass (Hz)",
            OPSPACE_REAL(imperfections.qd_filter_hz), "qd_filter_hz", KeyHash::kWithSet),
  };
}

std::vector<ScenarioKey> plantKeys() {
  return {
      map("plant", "the simulated arm"),
      choice("plant.engine", "simbody|mujoco", "the plant engine (docs/mujoco-plant.md)",
             OPSPACE_TEXT(plant.engine)),
      choice("plant.rotor_mount", "ground|parent",
             "armature model or rotor bodies on the parent link (docs/plant.md; simbody only)",
             OPSPACE_TEXT(plant.rotor_mount), nullptr, KeyHash::kNone, rd::checkRotorMount),
      typed("plant.integrator_accuracy", kReal, 1e-10, 1e-2,
            "Simbody's RungeKuttaMerson accuracy (mujoco: fixed-step RK4, unused)",
            OPSPACE_REAL(plant.integrator_accuracy)),
      map("safety", "what the host does when a plugin fails"),
      typed("safety.fallback_kd_per_s", kReal, 0.0, 1e3,
            "damping of the safe hold, the host's after a plugin failure and a strategy's when "
            "its task cannot be solved: b + g - A kd q' (1/s)",
            OPSPACE_REAL(safety.fallback_kd_per_s)),
      typed("safety.compute_budget_us", kReal, 0.0, 1e6,
            "> 0: a compute slower than this fails the run, naming the plugin (us)",
            OPSPACE_REAL(safety.compute_budget_us)),
      map("goal", "when the goal counts as reached", [](Scenario& s) { s.goal = GoalConfig{}; }),
      typed("goal.pos_floor_mm", kPositive, 0, 1e5, "position floor (mm)",
            OPSPACE_REAL(goal.pos_floor_mm)),
      typed("goal.ori_floor_deg", kPositive, 0, 180.0, "orientation floor (deg)",
            OPSPACE_REAL(goal.ori_floor_deg)),
      withDefault(
          typed(
              "goal.settle_s", kReal, 0.0, 1e4, "settling allowance after the reference's end (s)",
              [](Scenario& s, const KeyValue& v) { s.goal.settle_s = v.real; },
              [](const Scenario& s) { return realValue(s.goal.settle_s.value_or(0)); }),
          "derived from control.gains"),
      map("metrics", "how the run's metrics are taken",
          [](Scenario& s) { s.metrics = MetricsConfig{}; }),
      custom("metrics.window_from", "a scenario file", "none",
             "take the singular window from this scenario (relative to this file)",
             rd::readWindowFrom),
  };
}

std::vector<ScenarioKey> allKeys() {
  std::vector<ScenarioKey> keys;
  for (auto part : {topKeys, controlKeys, imperfectionKeys, plantKeys})
    for (ScenarioKey& k : part()) keys.push_back(k);
  return keys;
}

#undef OPSPACE_REAL
#undef OPSPACE_INT
#undef OPSPACE_FLAG
#undef OPSPACE_TEXT
#undef OPSPACE_ENUM

std::string parentOf(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}
std::string leafOf(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

void readKey(const ScenarioKey& k, const YamlNode& n, const std::string& dir, Scenario& s);

// The keys of `block` (at `path`) in table order, each read if given, then its check.
void readBlock(const YamlNode& block, const std::string& path, const std::string& dir,
               Scenario& s) {
  block.requireOnlyKeys(childKeys(path));
  for (const ScenarioKey& k : scenarioKeys()) {
    if (parentOf(k.path) != path) continue;
    const std::string name = leafOf(k.path);
    if (block.has(name)) readKey(k, block.at(name), dir, s);
    if (k.check) k.check(block, s);
  }
}

std::string choicesText(const char* choices) {  // "a|b": "'a' or 'b'"
  const std::string c = choices;
  const std::size_t bar = c.find('|');
  return "'" + c.substr(0, bar) + "' or '" + c.substr(bar + 1) + "'";
}

void readKey(const ScenarioKey& k, const YamlNode& n, const std::string& dir, Scenario& s) {
  if (k.reset) k.reset(s);
  KeyValue v;
  switch (k.type) {
    case KeyType::kMap:
      return readBlock(n, k.path, dir, s);
    case KeyType::kCustom:
      if (k.read) k.read(n, dir, s);
      return;
    case KeyType::kReal:
      v.real = n.asDoubleIn(k.lo, k.hi);
      break;
    case KeyType::kPositive:
      v.real = rd::positive(n, k.hi);
      break;
    case KeyType::kDuration:
      v.real = rd::segmentDuration(n, k.hi);
      break;
    case KeyType::kInt:
      v.integer =
          n.asIntIn(static_cast<long>(k.lo),
                    k.hi >= static_cast<double>(LONG_MAX) ? LONG_MAX : static_cast<long>(k.hi));
      break;
    case KeyType::kBool:
      v.flag = n.asBool();
      break;
    case KeyType::kText:
      v.text = n.asString();
      break;
    case KeyType::kChoice: {
      v.text = n.asString();
      const std::string c = std::string("|") + k.choices + "|";
      if (c.find("|" + v.text + "|") == std::string::npos)
        n.fail(choicesText(k.choices), n.describe());
      break;
    }
  }
  k.set(s, v);
}

bool sameValue(const KeyValue& a, const KeyValue& b) {
  return a.real == b.real && a.integer == b.integer && a.flag == b.flag && a.text == b.text;
}

// A value as canonicalText writes it (the stream's precision; booleans 0/1).
void canonicalValue(std::ostream& os, const ScenarioKey& k, const KeyValue& v) {
  switch (k.type) {
    case KeyType::kInt:
      os << v.integer;
      break;
    case KeyType::kBool:
      os << v.flag;
      break;
    case KeyType::kText:
    case KeyType::kChoice:
      os << v.text;
      break;
    default:
      os << v.real;
  }
}

}  // namespace

const std::vector<ScenarioKey>& scenarioKeys() {
  static const std::vector<ScenarioKey> keys = allKeys();
  return keys;
}

std::vector<std::string> childKeys(const std::string& block) {
  std::vector<std::string> out;
  for (const ScenarioKey& k : scenarioKeys())
    if (parentOf(k.path) == block) out.push_back(leafOf(k.path));
  return out;
}

std::string keyValueText(const ScenarioKey& k, const KeyValue& v) {
  char buf[32];
  switch (k.type) {
    case KeyType::kInt:
      return std::to_string(v.integer);
    case KeyType::kBool:
      return v.flag ? "true" : "false";
    case KeyType::kText:
    case KeyType::kChoice:
      return v.text;
    default:
      std::snprintf(buf, sizeof buf, "%g", v.real);
      return buf;
  }
}

std::vector<std::string> requiredKeys() {
  std::vector<std::string> out;
  for (const ScenarioKey& k : scenarioKeys())
    if (parentOf(k.path).empty() && k.fixed_default == kRequired) out.push_back(k.path);
  return out;
}

void applyScenarioKeys(const YamlNode& root, const std::string& dir, Scenario& s) {
  readBlock(root, "", dir, s);
}

void writeImperfectionsCanonical(std::ostream& os, const Scenario& s) {
  const Scenario defaults;
  bool first = true, set = s.friction_compensation != FrictionCompensation::kNone;
  for (const ScenarioKey& k : scenarioKeys()) {
    if (k.hash == kAlways) {
      os << (first ? "" : " ") << k.hash_name << "=";
      canonicalValue(os, k, k.get(s));
      first = false;
    }
    set = set || (k.hash == kWhenSet && !sameValue(k.get(s), k.get(defaults)));
  }
  os << "\n";
  // Printed only when set, so that the hash of a scenario without the keys stays as it was.
  if (!set) return;
  first = true;
  for (const ScenarioKey& k : scenarioKeys()) {
    if (k.hash != kWhenSet && k.hash != KeyHash::kWithSet) continue;
    os << (first ? "" : " ") << k.hash_name << "=";
    canonicalValue(os, k, k.get(s));
    first = false;
  }
  os << " friction_compensation=" << static_cast<int>(s.friction_compensation) << "\n";
}

void writeImperfectionsJson(JsonWriter& w, const Scenario& s) {
  w.beginObject();
  for (const ScenarioKey& k : scenarioKeys()) {
    if (k.hash != kAlways) continue;
    const KeyValue v = k.get(s);
    w.key(leafOf(k.path));
    if (k.type == KeyType::kBool)
      w.value(v.flag);
    else if (k.type == KeyType::kInt)
      w.value(v.integer);
    else
      w.value(v.real);
  }
  w.endObject();
}

}  // namespace opspace
