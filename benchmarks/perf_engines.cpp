// Plant engines: one 1 ms control period of the MuJoCo plant (one RK4 mj_step with the torque
// held, the friction hook, the saturation) beside the Simbody plant's, and a whole ideal 4 s run
// (configs/scenarios/ideal/wrist_feasible.yaml, in process, no files) in each engine, and the
// MuJoCo run with its trace's text, the log inline or on a thread of its own.
#include <benchmark/benchmark.h>

#include <string>

#include "opspace/config/robot_file.hpp"
#include "opspace/plant/engine.hpp"
#include "opspace/runner/closed_loop.hpp"

namespace opspace {
namespace {

void BM_PlantPeriod(benchmark::State& st, sim::Engine engine, bool friction) {
  const RobotDescription r =
      loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
  sim::PlantOptions o;
  o.friction = friction;
  const auto plant = sim::makePlant(engine, r, o);
  const Vec6 q0 = r.pose("qr") + Vec6::Constant(0.3), qd0 = Vec6::Constant(0.5);
  plant->setState(q0, qd0);
  const Vec6 tau = plant->inverseDynamics(Vec6::Zero());  // hold against gravity and bias
  long n = 0;
  for (auto _ : st) {
    if (++n % 1000 == 0) plant->setState(q0, qd0);  // stay near the start (1 s)
    benchmark::DoNotOptimize(plant->step(tau));
  }
  st.counters["steps_per_period"] =
      static_cast<double>(plant->integratorSteps()) / static_cast<double>(n);
}

void BM_IdealRun(benchmark::State& st, const char* engine) {
  Scenario s = loadScenario(OPSPACE_SOURCE_DIR "/configs/scenarios/ideal/wrist_feasible.yaml");
  s.plant.engine = engine;
  RunOptions o;
  o.write_trace = false;  // the plant and the host's loop, not the trace's text
  for (auto _ : st) benchmark::DoNotOptimize(runScenario(s, o).metrics.rms_pos_err_mm);
  st.counters["x_real_time"] = benchmark::Counter(
      s.duration_s * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

/// The same MuJoCo run with its trace's text made (not written), the log inline or on its own
/// thread (RunOptions::log_thread), in wall time: what `opspace run` waits for.
void BM_IdealRunTraced(benchmark::State& st, bool log_thread) {
  Scenario s = loadScenario(OPSPACE_SOURCE_DIR "/configs/scenarios/ideal/wrist_feasible.yaml");
  s.plant.engine = "mujoco";
  RunOptions o;
  o.log_thread = log_thread;
  for (auto _ : st) benchmark::DoNotOptimize(runScenario(s, o).metrics.rms_pos_err_mm);
  st.counters["x_real_time"] = benchmark::Counter(
      s.duration_s * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

int registerAll() {
  for (const auto& [name, e] :
       {std::pair{"mujoco", sim::Engine::kMujoco}, std::pair{"simbody", sim::Engine::kSimbody}})
    for (const bool f : {false, true})
      benchmark::RegisterBenchmark(
          (std::string("BM_PlantPeriod/") + name + (f ? "/friction" : "/ideal")).c_str(),
          BM_PlantPeriod, e, f)
          ->Unit(benchmark::kMicrosecond);
  for (const char* e : {"mujoco", "simbody"})
    benchmark::RegisterBenchmark((std::string("BM_IdealRun4s/") + e).c_str(), BM_IdealRun, e)
        ->Unit(benchmark::kMillisecond);
  for (const bool t : {false, true})
    benchmark::RegisterBenchmark(
        t ? "BM_IdealRun4sTraced/mujoco/log_thread" : "BM_IdealRun4sTraced/mujoco/inline",
        BM_IdealRunTraced, t)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  return 0;
}

const int kRegistered = registerAll();

}  // namespace
}  // namespace opspace
