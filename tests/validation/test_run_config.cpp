// A scenario written whole (writeScenarioYaml) reads back as the same scenario: every shipped
// scenario, every run of every shipped bench (its config.yaml), and one that sets every custom
// key. What canonicalText does not hold (paths, description, params as written) is compared too.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "opspace/config/scenario.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/runner/bench.hpp"

namespace opspace {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> yamlFiles(const std::string& dir, bool recursive) {
  std::vector<std::string> out;
  auto add = [&](const fs::path& p) {
    if (p.extension() == ".yaml" && p.filename() != "check_r1.yaml") out.push_back(p.string());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(dir)) add(e.path());
  else
    for (const auto& e : fs::directory_iterator(dir)) add(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string absolute(const std::string& p) {
  return p.empty() ? p : fs::absolute(p).lexically_normal().string();
}

bool sameText(const ParamText& a, const ParamText& b) {
  if (a.kind != b.kind || a.text != b.text || a.quoted != b.quoted || a.got != b.got ||
      a.items.size() != b.items.size())
    return false;
  for (std::size_t i = 0; i < a.items.size(); ++i)
    if (!sameText(a.items[i], b.items[i])) return false;
  return true;
}

// The plugin as written, its locations aside.
void expectSamePlugin(const PluginConfig& a, const PluginConfig& b, const std::string& what) {
  EXPECT_EQ(a.name, b.name) << what;
  ASSERT_EQ(a.params.has_value(), b.params.has_value()) << what;
  if (!a.params) return;
  EXPECT_EQ(a.params->form, b.params->form) << what;
  ASSERT_EQ(a.params->entries.size(), b.params->entries.size()) << what;
  for (std::size_t i = 0; i < a.params->entries.size(); ++i) {
    EXPECT_EQ(a.params->entries[i].key, b.params->entries[i].key) << what;
    EXPECT_TRUE(sameText(a.params->entries[i].value, b.params->entries[i].value))
        << what << ": " << a.params->entries[i].key;
  }
}

/// Writes `s`, parses the text, and compares.
void expectRoundTrip(const Scenario& s, const std::string& what) {
  const std::string text = writeScenarioYaml(s);
  const Scenario r = parseScenario(YamlNode::loadString(text, "written.yaml"), "/nowhere");
  EXPECT_EQ(canonicalText(r), canonicalText(s)) << what << "\n" << text;
  EXPECT_EQ(r.name, s.name) << what;
  EXPECT_EQ(r.description, s.description) << what;
  EXPECT_EQ(r.robot_file, absolute(s.robot_file)) << what;
  EXPECT_EQ(r.plant.engine, s.plant.engine) << what;
  EXPECT_EQ(r.metrics.window_from, absolute(s.metrics.window_from)) << what;
  ASSERT_EQ(r.plugin_dirs.size(), s.plugin_dirs.size()) << what;
  for (std::size_t i = 0; i < s.plugin_dirs.size(); ++i)
    EXPECT_EQ(r.plugin_dirs[i], absolute(s.plugin_dirs[i])) << what;
  expectSamePlugin(r.strategy, s.strategy, what);
  ASSERT_EQ(r.potentials.size(), s.potentials.size()) << what;
  for (std::size_t i = 0; i < s.potentials.size(); ++i)
    expectSamePlugin(r.potentials[i], s.potentials[i], what);
}

TEST(RunConfig, ShippedScenariosReadBackWhole) {
  const auto files = yamlFiles(OPSPACE_SOURCE_DIR "/configs/scenarios", true);
  ASSERT_GE(files.size(), 10u);
  for (const std::string& f : files) expectRoundTrip(loadScenario(f), f);
}

// Each run's config.yaml (runConfigText) gives the run's scenario as the bench validated it.
TEST(RunConfig, EveryRunOfTheShippedBenchesReadsBackWhole) {
  const auto benches = yamlFiles(OPSPACE_SOURCE_DIR "/configs/bench", false);
  ASSERT_GE(benches.size(), 3u);
  for (const std::string& file : benches) {
    const BenchConfig b = loadBench(file);
    for (const BenchScenario& s : b.scenarios) {
      const Scenario base = loadScenario(s.file);
      for (std::size_t ci = 0; ci < b.controllers.size(); ++ci) {
        const std::string what = file + ": " + s.name + " x " + b.controllers[ci].label;
        const Scenario run = benchRunScenario(b, s, ci, base, 1);
        expectRoundTrip(run, what);
        const std::string text = runConfigText(b, s, b.controllers[ci], 1);
        const Scenario r = parseScenario(YamlNode::loadString(text, "config.yaml"), "/nowhere");
        EXPECT_EQ(canonicalText(r), canonicalText(run)) << what;
        EXPECT_EQ(r.seed, runSeed(b, s, 1)) << what;
      }
    }
  }
}

// The custom keys the shipped files leave out: pose waypoints, a settling time, plugin folders,
// params of every form (quoted, a sequence, nothing), numbers that need all 17 digits.
TEST(RunConfig, EveryCustomKeyReadsBackWhole) {
  const fs::path dir =
      fs::temp_directory_path() / ("opspace_run_config_" + std::to_string(::getpid()));
  fs::create_directories(dir / "plugins");
  std::ofstream(dir / "s.yaml")
      << "base: " << OPSPACE_SOURCE_DIR << "/configs/scenarios/ideal/wrist_escape.yaml\n"
      << "description: \"two lines:\\n 'quoted' \\\"text\\\"\"\n"
      << "initial: {pose: qr, qd_deg_s: [0.1, 0, 0, 0, 0, 1e-3]}\n"
      << "trajectory:\n  waypoints:\n"
      << "    - {duration_s: 0.30000000000000004, position_m: [0.1, 0.2, 0.3], frame: B,\n"
      << "       delta_rotation_deg: [33.3, 0, 1e-7]}\n"
      << "    - {duration_s: 1, q_deg: [10, 20, 30, 40, 50, 60.123456789]}\n"
      << "strategy: {name: dls, params: {mode: 'variable', lambda_max: 1.0e-1, v: [1, 2.5]}}\n"
      << "potentials: [{name: wrist_escape, params: }, {name: head_escape, params: {}}]\n"
      << "plugin_dirs: [plugins]\n"
      << "goal: {settle_s: 0.1}\n"
      << "metrics: {window_from: " << OPSPACE_SOURCE_DIR
      << "/configs/scenarios/ideal/wrist_escape.yaml}\n";
  const fs::path cwd = fs::current_path();
  fs::current_path(dir.parent_path());  // a relative scenario path: its paths made absolute
  const Scenario s = loadScenario(dir.filename().string() + "/s.yaml");
  ASSERT_EQ(s.plugin_dirs.size(), 1u);
  EXPECT_FALSE(fs::path(s.plugin_dirs[0]).is_absolute());
  expectRoundTrip(s, "s.yaml");
  fs::current_path(cwd);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace opspace
