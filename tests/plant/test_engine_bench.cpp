// `opspace bench --engine`: every run's generated config names the engine, bench.json's engine
// says it, and a scenario MuJoCo cannot simulate (rotor_mount parent) is refused before any run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <stdlib.h>

#include "opspace/config/scenario.hpp"
#include "opspace/math/error.hpp"
#include "opspace/runner/bench.hpp"

namespace opspace {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = OPSPACE_SOURCE_DIR "/configs/scenarios";

std::string writeBench(const fs::path& dir, const std::string& scenario, bool plant_override) {
  const fs::path p = dir / "bench.yaml";
  std::ofstream(p.string()) << "bench: t\nscenarios: [" << scenario
                            << "]\ncontrollers:\n  - {label: plain, strategy: {name: osc_plain}}\n"
                            << (plant_override
                                    ? "overrides: {plant: {integrator_accuracy: 1.0e-7}}\n"
                                    : "");
  return p.string();
}

class EngineBench : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (fs::temp_directory_path() / "opspace-engine-bench-XXXXXX").string();
    ASSERT_NE(::mkdtemp(templ.data()), nullptr);
    dir_ = templ;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(EngineBench, OverrideReachesEveryRunConfig) {
  const std::string ideal = kScenarios + "/ideal/nonsingular.yaml";
  for (const bool with_plant : {false, true}) {
    const BenchConfig b = loadBench(writeBench(dir_, ideal, with_plant), "mujoco");
    EXPECT_EQ(b.engine, "mujoco");
    const std::string text = runConfigText(b, b.scenarios[0], b.controllers[0], 0);
    const Scenario run = parseScenario(YamlNode::loadString(text, "run.yaml"), dir_.string());
    EXPECT_EQ(run.plant.engine, "mujoco") << text;
    if (with_plant) {
      EXPECT_EQ(run.plant.integrator_accuracy, 1e-7) << text;  // merged, not lost
    }
  }
  EXPECT_EQ(loadBench(writeBench(dir_, ideal, false)).engine, "simbody");  // the scenario's own
}

TEST_F(EngineBench, MujocoRefusesParentRotors) {
  const fs::path s = dir_ / "parent.yaml";
  std::ofstream(s.string()) << "base: " << kScenarios
                            << "/ideal/nonsingular.yaml\nplant: {rotor_mount: parent}\n";
  const std::string bench = writeBench(dir_, s.string(), false);
  EXPECT_NO_THROW(loadBench(bench, "simbody"));
  try {
    loadBench(bench, "mujoco");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor_mount"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace opspace
