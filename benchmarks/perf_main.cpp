// opspace_perf: per-cycle cost of the model update (computeAll) and of each strategy's compute
// (computeAll + compute, as the closed loop times it), near a regular state and near a wrist-lock
// singular state. A strategy's state moves from cycle to cycle as in a run (what it carries from
// the last cycle, e.g. SigmaMinTracker, is not handed the same state again): q = q0 + qd0 (T / 2
// pi) sin(2 pi t / T), T = 0.2 s, within 3.2 mrad of q0. Counter allocs_per_iter: operator new
// calls per iteration (should be 0).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "opspace/config/plugin_params.hpp"
#include "opspace/config/robot_file.hpp"
#include "opspace/math/alloc_counter.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/math/sigma_min_tracker.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/plugin/strategy.hpp"

namespace {

using namespace opspace;

constexpr double kDt = 1e-3;
constexpr double kPeriod = 0.2;  ///< Of the strategies' state's motion (s).

Vec6 fromDegrees(double a, double b, double c, double d, double e, double f) {
  Vec6 q;
  q << a, b, c, d, e, f;
  return q * (M_PI / 180.0);
}

struct State {
  const char* name;
  Vec6 q;
};

const State& regularState() {
  static const State s{"regular", fromDegrees(20, -30, 150, 10, -45, 20)};
  return s;
}
const State& singularState() {  // wrist lock: q5 = 0
  static const State s{"singular", fromDegrees(20, -30, 150, 0, 0, 0)};
  return s;
}

Vec6 benchVelocity() {
  return Vec6::Constant(0.1);
}

const Model& benchModel() {
  static const Model model(loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml"));
  return model;
}

const PluginHost& benchHost() {
  static const PluginHost host;
  return host;
}

void reportAllocs(benchmark::State& st, std::uint64_t a0) {
  const std::uint64_t allocs = allocationCount() - a0;
  st.counters["allocs_per_iter"] =
      benchmark::Counter(static_cast<double>(allocs), benchmark::Counter::kAvgIterations);
  if (!allocationCountingEnabled()) st.SetLabel("allocation counting off");
}

void BM_ComputeAll(benchmark::State& st, const State* s) {
  const Model& model = benchModel();
  Data data(model);
  const Vec6 qd = benchVelocity();
  const std::uint64_t a0 = allocationCount();
  for (auto _ : st) {
    computeAll(model, data, s->q, qd);
    benchmark::DoNotOptimize(data.A_llt);
    benchmark::ClobberMemory();
  }
  reportAllocs(st, a0);
}

/// sigma_min of diag(I/L, I) J_0 (L = 0.5 m) by the eigensolver (computeJacobianSigmaMin) or by
/// SigmaMinTracker, on a closed 1 kHz path of 1000 states round the given one (each joint +-0.1
/// rad, 0.63 rad/s at most; from the singular state q5 crosses the wrist lock twice). Counter
/// eigensolver_share: the tracker's calls that fell back to the eigensolver.
void BM_SigmaMin(benchmark::State& st, bool tracked, const State* s) {
  const Model& model = benchModel();
  Data data(model);
  std::vector<Mat6> path(1000);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double phase = 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(path.size());
    computeForwardKinematics(model, data, s->q + Vec6::Constant(0.1 * std::sin(phase)));
    computeJacobian(model, data);
    path[k] = data.J_0;
  }
  SigmaMinTracker tracker;
  std::size_t k = 0;
  for (auto _ : st) {
    data.J_0 = path[k];
    k = (k + 1) % path.size();
    benchmark::DoNotOptimize(tracked ? tracker.computeSigmaMin(data, 0.5)
                                     : computeJacobianSigmaMin(data, 0.5));
  }
  if (tracked)
    st.counters["eigensolver_share"] = benchmark::Counter(
        static_cast<double>(tracker.getFallbackCount()), benchmark::Counter::kAvgIterations);
}

struct StrategyCase {
  const char* label;   ///< Benchmark name part.
  const char* plugin;  ///< Plugin name.
  const char* params;  ///< YAML flow map, or nullptr for the defaults.
  bool potentials;     ///< Use wrist_escape, head_escape, elbow_escape.
};

void BM_Strategy(benchmark::State& st, const StrategyCase* c, const State* s) {
  const Model& model = benchModel();
  const PluginHost& host = benchHost();
  std::unique_ptr<YamlNode> params;
  if (c->params)
    params = std::make_unique<YamlNode>(
        YamlNode::loadString(std::string("params: ") + c->params, "perf").at("params"));
  const YamlParams yaml_params(params.get());
  PluginHandle<Strategy> strategy = host.createStrategy(c->plugin, &yaml_params, model);
  std::vector<PluginHandle<NullSpacePotential>> potentials;
  if (c->potentials)
    for (const char* p : {"wrist_escape", "head_escape", "elbow_escape"})
      potentials.push_back(host.createPotential(p, nullptr, model));
  std::vector<NullSpacePotential*> potential_ptrs;
  for (auto& p : potentials) potential_ptrs.push_back(p.object.get());

  Data data(model);
  const Vec6 qd = benchVelocity();
  computeAll(model, data, s->q, qd);
  TaskTarget desired;
  desired.pose = data.T_0c;
  desired.pose.translation() += Vec3(0.01, 0.0, 0.0);  // 1 cm away
  const TaskGains gains{};
  strategy->reset();
  for (auto& p : potentials) p->reset();

  StrategyOutput out;
  double t = 0.0;
  const std::uint64_t a0 = allocationCount();
  for (auto _ : st) {
    const double phase = 2.0 * M_PI * t / kPeriod;
    computeAll(model, data, s->q + qd * (kPeriod / (2.0 * M_PI) * std::sin(phase)),
               qd * std::cos(phase));
    const StrategyInput in{model,
                           data,
                           desired,
                           gains,
                           NullSpaceCompensation::kFull,
                           potential_ptrs.data(),
                           potential_ptrs.size(),
                           t,
                           kDt,
                           20.0};
    decideAndCompute(*strategy, in, out);
    benchmark::DoNotOptimize(out.tau);
    benchmark::ClobberMemory();
    t += kDt;
  }
  reportAllocs(st, a0);
  if (!out.tau.allFinite()) st.SkipWithError("non-finite torque");
}

const StrategyCase kCases[] = {
    {"osc_plain", "osc_plain", nullptr, false},
    {"row_collapse", "row_collapse", "{blend: false}", true},
    {"row_collapse_blend", "row_collapse", "{blend: true}", true},
    {"svd_collapse", "svd_collapse", nullptr, true},
    {"dls_variable", "dls", "{mode: variable}", false},
    {"joint_fallback", "joint_fallback", nullptr, false},
};

int registerAll() {
  for (const State* s : {&regularState(), &singularState()})
    benchmark::RegisterBenchmark((std::string("BM_ComputeAll/") + s->name).c_str(), BM_ComputeAll,
                                 s);
  for (const bool tracked : {false, true})
    for (const State* s : {&regularState(), &singularState()})
      benchmark::RegisterBenchmark(
          (std::string("BM_SigmaMin/") + (tracked ? "tracker/" : "eigensolver/") + s->name).c_str(),
          BM_SigmaMin, tracked, s);
  for (const StrategyCase& c : kCases)
    for (const State* s : {&regularState(), &singularState()})
      benchmark::RegisterBenchmark((std::string("BM_Strategy/") + c.label + "/" + s->name).c_str(),
                                   BM_Strategy, &c, s);
  return 0;
}

const int kRegistered = registerAll();

}  // namespace

#ifdef OPSPACE_PERF_OWN_MAIN
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
#endif
