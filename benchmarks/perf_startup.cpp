// Start-up, the parts of a run's fixed cost that happen in process (docs/performance.md,
// "Start-up"): parsing the robot description (one checked YAML parse, core/config yaml_guard)
// and the whole scenario (the scenario, its base and the robot file), and building each
// engine's plant from the description (the MuJoCo one writes and compiles an MJCF model).
#include <benchmark/benchmark.h>

#include "opspace/config/robot_file.hpp"
#include "opspace/config/scenario.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/plant/engine.hpp"

namespace opspace {
namespace {

constexpr const char* kRobot = OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml";

void BM_ParseRobotYaml(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(YamlNode::loadFile(kRobot).size());
}
BENCHMARK(BM_ParseRobotYaml)->Unit(benchmark::kMicrosecond);

void BM_LoadRobotDescription(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(loadRobotDescription(kRobot).name);
}
BENCHMARK(BM_LoadRobotDescription)->Unit(benchmark::kMicrosecond);

void BM_LoadScenario(benchmark::State& st) {
  for (auto _ : st)
    benchmark::DoNotOptimize(
        loadScenario(OPSPACE_SOURCE_DIR "/configs/scenarios/ideal/wrist_escape.yaml").name);
}
BENCHMARK(BM_LoadScenario)->Unit(benchmark::kMicrosecond);

void BM_MakePlant(benchmark::State& st, sim::Engine engine) {
  const RobotDescription r = loadRobotDescription(kRobot);
  for (auto _ : st) benchmark::DoNotOptimize(sim::makePlant(engine, r, sim::PlantOptions{}));
}
BENCHMARK_CAPTURE(BM_MakePlant, simbody, sim::Engine::kSimbody)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MakePlant, mujoco, sim::Engine::kMujoco)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace opspace
