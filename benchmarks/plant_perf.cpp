// opspace_perf, plant part: one 1 ms period of sim::Plant (zero-order hold, AKB armature, with and
// without friction) against the bare Simbody chain (the same six Pins, no armature, no hold)
// stepped 1 ms through Simbody's own TimeStepper (also built with Simbody's API alone: the floor
// without opspace's code), and whole 4 s closed-loop runs in process
// (counter rt_factor: simulated time / wall time, without process start and file writing).
#include <benchmark/benchmark.h>

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

#include "opspace/config/robot_file.hpp"
#include "opspace/config/scenario.hpp"
#include "opspace/plant/plant.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "puma_system.hpp"

namespace {

using namespace opspace;

constexpr double kPeriod = 1e-3;
constexpr double kAccuracy = 1e-6;  // the plant's default (PlantOptions, docs/plant.md)

// The passive start of docs/plant.md's accuracy table (|E0| about 35 J).
Vec6 startQ() {
  return (Vec6() << 0.3, -0.8, 1.2, 0.5, 0.7, -0.4).finished();
}
Vec6 startQd() {
  return (Vec6() << 0.5, -0.5, 0.8, 1.0, -1.0, 2.0).finished();
}

const RobotDescription& puma() {
  static const RobotDescription d =
      loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
  return d;
}

/// Sets the passive start (startQ, startQd) on six Pins.
template <class Pins>
void setStart(const Pins& pins, SimTK::State& s) {
  for (int i = 0; i < kDof; ++i) {
    pins[static_cast<std::size_t>(i)].setOneQ(s, 0, startQ()[i]);
    pins[static_cast<std::size_t>(i)].setOneU(s, 0, startQd()[i]);
  }
}

/// From s, one 1 ms TimeStepper step per iteration (RungeKuttaMerson at the plant's accuracy,
/// interpolation allowed, Simbody's defaults).
void stepChain(benchmark::State& st, const SimTK::MultibodySystem& system, const SimTK::State& s) {
  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(kAccuracy);
  SimTK::TimeStepper ts(system, integ);
  ts.initialize(s);
  double t = 0.0;
  for (auto _ : st) {
    t += kPeriod;
    ts.stepTo(t);
    benchmark::DoNotOptimize(integ.getState().getU()[0]);
  }
  st.counters["steps_per_period"] =
      benchmark::Counter(integ.getNumStepsTaken(), benchmark::Counter::kAvgIterations);
}

/// The reference: the PUMA's six Pins and gravity (sim/plant's builder, no armature), stepped.
void BM_SimbodyChainStep(benchmark::State& st) {
  RobotDescription bare = puma();
  bare.reflected_motor_inertia = false;
  const std::unique_ptr<sim::PumaSystem> ps = sim::buildPumaSystem(bare, sim::PlantOptions{});
  SimTK::State s = ps->system.getDefaultState();
  setStart(ps->links, s);
  stepChain(st, ps->system, s);
}

/// The floor without any of opspace's code: six Pins and gravity built with Simbody's API alone
/// (unit-ish links, not the PUMA's numbers: a realization's cost does not depend on them),
/// stepped the same way. What Debian's Simbody costs on this machine.
void BM_SimbodyApiChainStep(benchmark::State& st) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, SimTK::Vec3(0, 0, -9.81));
  SimTK::MobilizedBody parent = matter.Ground();
  std::vector<SimTK::MobilizedBody> pins;
  for (int i = 0; i < kDof; ++i) {
    const SimTK::Body::Rigid body(SimTK::MassProperties(1.0 + i, SimTK::Vec3(0.02, 0.01, 0.05),
                                                        SimTK::Inertia(0.5, 0.6, 0.4)));
    const SimTK::Transform x_pf(
        SimTK::Rotation(i % 2 ? SimTK::Pi / 2 : -SimTK::Pi / 2, SimTK::XAxis),
        SimTK::Vec3(0.1 * (i % 3), 0, 0));
    parent =
        SimTK::MobilizedBody::Pin(parent, x_pf, body, SimTK::Transform(SimTK::Vec3(0, 0, -0.1)));
    pins.push_back(parent);
  }
  SimTK::State s = system.realizeTopology();
  setStart(pins, s);
  stepChain(st, system, s);
}

/// One derivative evaluation of the bare chain: realize from Stage::Time to Acceleration.
void BM_SimbodyChainRealize(benchmark::State& st) {
  RobotDescription bare = puma();
  bare.reflected_motor_inertia = false;
  const std::unique_ptr<sim::PumaSystem> ps = sim::buildPumaSystem(bare, sim::PlantOptions{});
  SimTK::State s = ps->system.getDefaultState();
  for (int i = 0; i < kDof; ++i) ps->links[static_cast<std::size_t>(i)].setOneQ(s, 0, startQ()[i]);
  ps->system.realize(s, SimTK::Stage::Time);
  for (auto _ : st) {
    s.updQ()[0] += 1e-9;  // invalidates Position and above
    ps->system.realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(s.getUDot()[0]);
  }
}

enum class Drive { kPassive, kPd };

/// One plant period: step(tau) with tau held 1 ms. kPassive: tau = 0 (the reference's motion
/// plus the armature); kPd: a torque that changes every period, tau = -Kp (q - q0) - Kd q'.
void BM_PlantPeriod(benchmark::State& st, bool friction, Drive drive) {
  sim::PlantOptions po;
  po.friction = friction;
  sim::Plant plant(puma(), po);
  plant.setState(startQ(), startQd());
  const long steps0 = plant.integratorSteps();
  Vec6 tau = Vec6::Zero();
  for (auto _ : st) {
    if (drive == Drive::kPd) tau = -100.0 * (plant.q() - startQ()) - 10.0 * plant.qd();
    benchmark::DoNotOptimize(plant.step(tau));
  }
  st.counters["steps_per_period"] = benchmark::Counter(
      static_cast<double>(plant.integratorSteps() - steps0), benchmark::Counter::kAvgIterations);
}

/// A whole run in process (plugins, plant, closed loop, metrics and the trace text; no files).
void BM_Run(benchmark::State& st, const char* config) {
  const Scenario s = loadScenario(std::string(OPSPACE_SOURCE_DIR "/configs/scenarios/") + config);
  RunOptions o;  // no out_dir: nothing written
  for (auto _ : st) benchmark::DoNotOptimize(runScenario(s, o).metrics.cycles);
  st.counters["rt_factor"] =
      benchmark::Counter(s.duration_s, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_SimbodyChainStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimbodyApiChainStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimbodyChainRealize)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PlantPeriod, passive, false, Drive::kPassive)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PlantPeriod, pd, false, Drive::kPd)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PlantPeriod, pd_friction, true, Drive::kPd)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Run, ideal_wrist_escape, "ideal/wrist_escape.yaml")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Run, realistic_head_escape, "head_escape.yaml")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
