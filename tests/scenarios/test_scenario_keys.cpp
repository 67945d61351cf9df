// The scenario key table (core/config/src/scenario_keys.cpp): the docs' key list is the table, the
// parsing it drives reads every typed key and refuses it out of range, the allowed keys of each
// block are those the loader always named, and the config hash of the shipped scenarios is the
// one `opspace run` wrote before the table existed.
#include <gtest/gtest.h>

#include <climits>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <unistd.h>

#include "opspace/config/json_writer.hpp"
#include "opspace/config/scenario.hpp"
#include "opspace/config/scenario_keys.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/math/error.hpp"

namespace opspace {
namespace {

const std::string kScenarios = OPSPACE_SOURCE_DIR "/configs/scenarios";

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// What a key takes, as the docs' table says it.
std::string takes(const ScenarioKey& k) {
  const std::string hi = k.type == KeyType::kInt && k.hi >= static_cast<double>(LONG_MAX)
                             ? std::to_string(LONG_MAX)
                             : num(k.hi);
  switch (k.type) {
    case KeyType::kMap:
      return "a map";
    case KeyType::kReal:
      return "a number in [" + num(k.lo) + ", " + hi + "]";
    case KeyType::kPositive:
      return "a number in (0, " + hi + "]";
    case KeyType::kDuration:
      return "a duration in [0.001, " + hi + "] s";
    case KeyType::kInt:
      return "an integer in [" + num(k.lo) + ", " + hi + "]";
    case KeyType::kBool:
      return "true or false";
    case KeyType::kText:
      return "text";
    case KeyType::kChoice: {
      const std::string c = k.choices;
      const std::size_t bar = c.find('|');
      return "`" + c.substr(0, bar) + "` or `" + c.substr(bar + 1) + "`";
    }
    case KeyType::kCustom:
      return k.form;
  }
  return "";
}

std::string defaultText(const ScenarioKey& k) {
  if (k.fixed_default) return k.fixed_default;
  if (k.type == KeyType::kMap || !k.get) return "";
  return keyValueText(k, k.get(Scenario{}));
}

std::string keyTable() {
  std::string out = "| key | takes | default | meaning |\n|---|---|---|---|\n";
  for (const ScenarioKey& k : scenarioKeys())
    out += std::string("| `") + k.path + "` | " + takes(k) + " | " + defaultText(k) + " | " +
           k.what + (k.reset ? "; replaces the base's block whole" : "") + " |\n";
  return out;
}

TEST(ScenarioKeys, TheDocsKeyListIsTheTable) {
  std::ifstream in(OPSPACE_SOURCE_DIR "/docs/scenario-config.md");
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::size_t b = text.find("| key | takes | default | meaning |\n");
  ASSERT_NE(b, std::string::npos) << "docs/scenario-config.md has no key table; it should be:\n"
                                  << keyTable();
  const std::size_t e = text.find("\n\n", b);
  EXPECT_EQ(text.substr(b, e + 1 - b), keyTable())
      << "docs/scenario-config.md's key table differs from scenarioKeys(); it should be:\n"
      << keyTable();
}

TEST(ScenarioKeys, EachPathOnce) {
  std::set<std::string> paths;
  for (const ScenarioKey& k : scenarioKeys()) EXPECT_TRUE(paths.insert(k.path).second) << k.path;
}

// The allowed keys of each block, in the order the loader's messages have always listed them.
TEST(ScenarioKeys, BlocksAllowTheKeysTheLoaderAlwaysNamed) {
  const auto joined = [](const std::string& block) {
    std::string s;
    for (const auto& k : childKeys(block)) s += (s.empty() ? "" : ", ") + k;
    return s;
  };
  EXPECT_EQ(joined(""),
            "base, scenario, description, robot, initial, trajectory, control, strategy, "
            "potentials, plugin_dirs, duration_s, seed, imperfections, plant, safety, goal, "
            "metrics");
  EXPECT_EQ(joined("imperfections"),
            "plant_friction, model_mass_error_pct, model_inertia_error_pct, q_noise_std_rad, "
            "q_quantum_rad, qd_noise_std_rad_s, control_delay_cycles, model_friction_error_pct, "
            "plant_stiction, qd_estimator, qd_filter_hz");
  EXPECT_EQ(joined("control"), "rate_hz, gains, null_space_compensation, friction_compensation");
  EXPECT_EQ(joined("control.gains"), "kp_pos, kv_pos, kp_ori, kv_ori");
  EXPECT_EQ(joined("initial"), "q_deg, q_rad, pose, qd_deg_s, qd_rad_s");
  EXPECT_EQ(joined("trajectory"), "waypoints, restart_min_duration_s");
  EXPECT_EQ(joined("trajectory.waypoints[]"),
            "duration_s, q_deg, q_rad, position_m, delta_position_m, delta_rotation_deg, frame");
  EXPECT_EQ(joined("strategy"), "name, params");
  EXPECT_EQ(joined("potentials[]"), "name, params");
  EXPECT_EQ(joined("plant"), "engine, rotor_mount, integrator_accuracy");
  EXPECT_EQ(joined("safety"), "fallback_kd_per_s, compute_budget_us");
  EXPECT_EQ(joined("goal"), "pos_floor_mm, ori_floor_deg, settle_s");
  EXPECT_EQ(joined("metrics"), "window_from");
  std::string required;
  for (const auto& k : requiredKeys()) required += (required.empty() ? "" : ", ") + k;
  EXPECT_EQ(required, "scenario, robot, initial, trajectory, strategy, duration_s");
}

std::string messageOf(const std::string& yaml) {
  try {
    Scenario s;
    applyScenarioKeys(YamlNode::loadString(yaml, "x.yaml"), kScenarios, s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Every typed key: a value off its default is read into the scenario; one past its range is
// refused naming the key.
TEST(ScenarioKeys, TypedKeysAreReadAndRangeChecked) {
  for (const ScenarioKey& k : scenarioKeys()) {
    if (k.type == KeyType::kMap || k.type == KeyType::kCustom) continue;
    const std::string path = k.path;
    std::string value, bad;
    switch (k.type) {
      case KeyType::kBool:
        value = "true", bad = "2";
        break;
      case KeyType::kText:
        value = "something", bad = "[1]";
        break;
      case KeyType::kChoice:
        value = std::string(k.choices).substr(std::string(k.choices).find('|') + 1);
        bad = "neither";
        break;
      case KeyType::kInt:
        value = "1", bad = "-1";
        break;
      default:
        value = num(k.hi), bad = num(k.hi * 2);
    }
    std::string yaml, indent;
    std::size_t b = 0;
    for (std::size_t e; (e = path.find('.', b)) != std::string::npos; b = e + 1) {
      yaml += indent + path.substr(b, e - b) + ":\n";
      indent += "  ";
    }
    const std::string leaf = path.substr(b);
    Scenario s;
    applyScenarioKeys(YamlNode::loadString(yaml + indent + leaf + ": " + value, "x.yaml"),
                      kScenarios, s);
    EXPECT_EQ(keyValueText(k, k.get(s)), value) << path;
    const std::string msg = messageOf(yaml + indent + leaf + ": " + bad);
    EXPECT_NE(msg.find("key '" + path + "'"), std::string::npos) << path << ": " << msg;
  }
}

TEST(ScenarioKeys, MujocoWithParentRotorsIsRefusedAtTheKeyThatMakesThePair) {
  const std::string msg = messageOf("plant:\n  engine: mujoco\n  rotor_mount: parent\n");
  EXPECT_NE(msg.find("key 'plant.rotor_mount'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("MuJoCo has no parent-mounted rotor"), std::string::npos) << msg;
}

TEST(ScenarioKeys, BlocksReplaceTheBaseBlockWholeWhereTheyAlwaysDid) {
  Scenario s;
  s.imperfections.plant_friction = true;
  s.imperfections.q_noise_std_rad = 1e-3;
  s.plant.integrator_accuracy = 1e-8;
  s.friction_compensation = FrictionCompensation::kModel;
  applyScenarioKeys(YamlNode::loadString("imperfections: {q_quantum_rad: 1.0e-4}\n"
                                         "plant: {engine: mujoco}\ncontrol: {rate_hz: 500}\n",
                                         "x.yaml"),
                    kScenarios, s);
  EXPECT_FALSE(s.imperfections.plant_friction);
  EXPECT_EQ(s.imperfections.q_noise_std_rad, 0.0);
  EXPECT_EQ(s.imperfections.q_quantum_rad, 1e-4);
  EXPECT_EQ(s.plant.integrator_accuracy, 1e-8);  // plant keys replace one by one
  EXPECT_EQ(s.plant.engine, "mujoco");
  EXPECT_EQ(s.friction_compensation, FrictionCompensation::kNone);
  EXPECT_EQ(s.rate_hz, 500.0);
  EXPECT_NE(messageOf("imperfections: {q_quantum_rad: 1.0e-12}\n").find("0 (no quantisation)"),
            std::string::npos);
}

// The bench's JSON of the imperfections: the seven keys it has always had, in their order.
TEST(ScenarioKeys, BenchJsonOfTheImperfectionsKeepsItsKeys) {
  Scenario s;
  s.imperfections.plant_friction = true;
  s.imperfections.q_quantum_rad = 1e-4;
  s.imperfections.control_delay_cycles = 2;
  s.imperfections.plant_stiction = true;  // a later key: not in the bench's JSON
  JsonWriter w(10, false);
  writeImperfectionsJson(w, s);
  EXPECT_EQ(w.str(),
            "{\"plant_friction\":true,\"model_mass_error_pct\":0,\"model_inertia_error_pct\":0,"
            "\"q_noise_std_rad\":0,\"q_quantum_rad\":0.0001,\"qd_noise_std_rad_s\":0,"
            "\"control_delay_cycles\":2}");
}

// The hashes `opspace run` wrote for these files at 17774a4, before the table: a realistic
// scenario (the later imperfection keys set) and its ideal variant (none of them).
TEST(ScenarioKeys, ConfigHashOfShippedScenariosIsUnchanged) {
  EXPECT_EQ(hashText(canonicalText(loadScenario(kScenarios + "/wrist_escape.yaml"))),
            "a68bce1ef6b77210");
  EXPECT_EQ(hashText(canonicalText(loadScenario(kScenarios + "/ideal/wrist_escape.yaml"))),
            "94051607b18b5a7e");
}

// A twin's hash names its window_from sibling by content: the same files in two folders give the
// same hash (no absolute path in the text), and an edit of the sibling changes it.
TEST(ScenarioKeys, WindowFromEntersTheHashByContentNotPath) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                     ("opspace_window_hash_" + std::to_string(::getpid()));
  auto write = [](const std::filesystem::path& dir, const std::string& sibling_extra) {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "s.yaml") << "base: " << kScenarios << "/ideal/wrist_escape.yaml\n"
                                  << sibling_extra;
    std::ofstream(dir / "t.yaml") << "base: " << kScenarios << "/ideal/wrist_escape_twin.yaml\n"
                                  << "metrics: {window_from: s.yaml}\n";
    return hashText(canonicalText(loadScenario((dir / "t.yaml").string())));
  };
  const std::string a = write(root / "a", "");
  const std::string b = write(root / "b" / "deeper", "");
  const std::string c = write(root / "c", "duration_s: 3.5\n");
  std::filesystem::remove_all(root);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace opspace
