// The closed loop: each cycle is read -> compute -> saturate -> write -> log.
#include "opspace/runner/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "checked_potential.hpp"
#include "opspace/alloc_counter.hpp"
#include "opspace/error.hpp"
#include "opspace/friction_compensation.hpp"
#include "opspace/osc.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/robot_model.hpp"
#include "opspace/runner/control_cycle.hpp"
#include "opspace/runner/validate.hpp"
#include "opspace/sim/engine.hpp"
#include "run_files.hpp"
#include "run_log.hpp"
#include "sensors.hpp"

namespace opspace {

namespace {

using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1),
                                                           std::floor(p * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

bool stopped(const RunMetrics& m) {
  return (m.flags & (kRunDiverged | kRunFailed)) != 0;
}

void fail(RunMetrics& m, RunFlag flag, const std::string& who, const std::string& what) {
  if (stopped(m)) return;  // first cause wins
  m.flags |= flag;
  m.failed_plugin = who;
  m.failure = what;
}

std::string microseconds(double us) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f us", us);
  return buf;
}

/// A cycle over the compute budget: names the plugin that took the most of it (the strategy's
/// own share is the cycle's time less its potentials', which it calls).
void overBudget(RunMetrics& m, const std::string& strategy, const std::vector<CheckedPotential>& pots,
                double us, double budget_us) {
  std::string who = strategy;
  double own = us, worst = 0.0;
  for (const auto& p : pots) own -= p.cycleUs();
  for (const auto& p : pots)
    if (p.cycleUs() > own && p.cycleUs() > worst) {
      who = p.name();
      worst = p.cycleUs();
    }
  const double share = who == strategy ? own : worst;
  fail(m, kRunFailed, who,
       "compute took " + microseconds(us) + " (" + who + ": " + microseconds(share) +
           "), over the budget of " + microseconds(budget_us) + " (safety.compute_budget_us)");
}

}  // namespace

RunResult runScenario(const Scenario& s, const RunOptions& o) {
  const auto wall0 = Clock::now();
  RunResult result;
  RunMetrics& m = result.metrics;

  // Set-up (may allocate): plugins, models, plant, trajectories.
  // The plugins first (validateScenario's checks): a bad config throws before anything else.
  const PluginHost host(scenarioPluginDirs(s, o.extra_plugin_dirs));
  const Model model(perturbedModel(s, s.seed));  // the controller's own model
  Data data(model);
  ScenarioPlugins plugins = createScenarioPlugins(s, host, model);
  PluginHandle<Strategy>& strategy = plugins.strategy;
  std::vector<PluginHandle<NullSpacePotential>>& potentials = plugins.potentials;
  std::vector<CheckedPotential> checked;
  checked.reserve(potentials.size());
  for (auto& p : potentials) checked.emplace_back(p.object.get(), p.record.name);
  std::vector<NullSpacePotential*> potential_ptrs;
  for (auto& c : checked) potential_ptrs.push_back(&c);
  result.plugins.push_back({"strategy", strategy.record.name, strategy.record.version, strategy.record.file});
  for (auto& p : potentials)
    result.plugins.push_back({"potential", p.record.name, p.record.version, p.record.file});
  result.config_hash = hashText(canonicalText(s));

  sim::PlantOptions po;
  po.friction = s.imperfections.plant_friction;
  po.stiction = s.imperfections.plant_stiction;
  po.rotor_mount = s.plant.rotor_mount == "parent" ? sim::RotorMount::kParent : sim::RotorMount::kGround;
  po.control_period_s = s.dt();
  po.integrator_accuracy = s.plant.integrator_accuracy;
  const auto plant_ptr = sim::makePlant(sim::engineFromName(s.plant.engine), s.robot, po);
  sim::PlantEngine& plant = *plant_ptr;
  plant.setState(s.q0, s.qd0);

  const Trajectory original = buildTrajectory(s);
  Trajectory current = original;  // the reference in use: re-anchored by runControlCycle
  ControlSettings control;
  control.gains = s.gains;
  control.compensation = s.compensation;
  control.potentials = potential_ptrs.data();
  control.num_potentials = potential_ptrs.size();
  control.dt = s.dt();
  control.restart_min_duration_s = s.restart_min_duration_s;
  strategy->reset();
  for (auto& p : potentials) p->reset();
  Sensors sensors(s.imperfections, s.seed, s.dt());
  const bool compensate = s.friction_compensation == FrictionCompensation::kModel;
  const FrictionCompensator friction(model.description().joints,
                                     FrictionCompensator::bandFor(sensors.speedNoiseStd()));

  const long n = s.cycles();
  const double dt = s.dt();
  const Vec6 limits = s.robot.torqueLimits();
  std::vector<double> cycle_us;
  cycle_us.reserve(static_cast<std::size_t>(n));
  std::vector<Vec6> delay_line(static_cast<std::size_t>(s.imperfections.control_delay_cycles) + 1,
                               Vec6::Zero());
  RunLog log(s, original, o.write_trace);
  const bool counting = allocationCountingEnabled();
  std::uint64_t allocs = 0;
  bool safe_mode = false;
  Vec6 q_meas, qd_meas;
  SingularitySet host_dirs;
  double plant_s = 0.0;

  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    // read
    const Vec6 q_true = plant.q(), qd_true = plant.qd();
    sensors.read(q_true, qd_true, q_meas, qd_meas);

    // compute (timed, allocation-counted: the model update, the strategy's decide and compute;
    // not the host's re-anchor between them, which allocates a new segment list)
    const std::uint64_t a0 = counting ? allocationCount() : 0;
    for (auto& c : checked) c.startCycle();
    const auto c0 = Clock::now();
    computeAll(model, data, q_meas, qd_meas);
    const auto c1 = Clock::now();
    if (counting) allocs += allocationCount() - a0;
    ControlCycle cc;
    if (!safe_mode) {
      runControlCycle(*strategy, model, data, control, t, counting, current, cc);
      if (cc.threw) {
        fail(m, kRunFailed, strategy.record.name, std::string(cc.threw) + " threw: " + cc.what);
      } else if (compensate) {  // controller-side friction compensation, timed with the compute
        const auto f0 = Clock::now();
        cc.out.tau += friction.torque(cc.out.tau, data, qd_meas);
        cc.us += std::chrono::duration<double, std::micro>(Clock::now() - f0).count();
      }
    } else {
      cc.desired = current.evaluate(t);
    }
    if (counting) allocs += cc.allocs;
    const double us = std::chrono::duration<double, std::micro>(c1 - c0).count() + cc.us;
    const TaskTarget& desired = cc.desired;
    StrategyOutput& out = cc.out;
    const bool reanchored = cc.reanchored;
    if (reanchored) ++m.restarts;
    cycle_us.push_back(us);
    for (const auto& c : checked)
      if (c.failed()) fail(m, c.status(), c.name(), c.what());
    if (!safe_mode && !stopped(m) && !out.tau.allFinite())
      fail(m, kRunDiverged, strategy.record.name, "compute returned a non-finite torque");
    if (!safe_mode && s.safety.compute_budget_us > 0 && us > s.safety.compute_budget_us)
      overBudget(m, strategy.record.name, checked, us, s.safety.compute_budget_us);
    safe_mode = safe_mode || stopped(m);
    if (safe_mode) {
      out = StrategyOutput{};
      out.mode = "safe_hold";
      out.tau = computeSafeHoldTorque(data, s.safety.fallback_kd_per_s);
    }

    // saturate
    const Vec6 tau_sat = out.tau.cwiseMax(-limits).cwiseMin(limits);
    const bool saturated = (out.tau.cwiseAbs().array() > limits.array()).any();
    std::rotate(delay_line.begin(), delay_line.begin() + 1, delay_line.end());
    delay_line.back() = tau_sat;
    if (k == 0) std::fill(delay_line.begin(), delay_line.end(), tau_sat);
    const Vec6 tau_apply = delay_line.front();

    // log (true state at t, against the original path, the reference in use and the goal)
    const unsigned host_active =
        log.add({t, q_true, qd_true, desired, out, tau_apply, saturated, reanchored});

    if (o.on_cycle) {
      CycleView v;
      v.t = t;
      v.q = q_true;
      v.actual = log.truthData().T_0c;
      v.desired = desired.pose;
      v.mode = out.mode;
      v.strategy_active = out.singular.active;
      v.host_active = host_active;
      computeDegenerateDirections(log.truth(), log.truthData(), v.directions);
      if (out.singular.active & kHeadLock) v.directions.head_dir = out.singular.head_dir;
      if (out.singular.active & kElbowLock) v.directions.elbow_dir = out.singular.elbow_dir;
      if (out.singular.active & kWristLock) v.directions.wrist_dir = out.singular.wrist_dir;
      v.directions.active = v.strategy_active | v.host_active;
      o.on_cycle(v);
    }

    // write
    try {
      const auto p0 = Clock::now();
      plant.step(tau_apply);
      plant_s += std::chrono::duration<double>(Clock::now() - p0).count();
    } catch (const std::exception& e2) {
      fail(m, kRunDiverged, "plant", std::string("simulation failed: ") + e2.what());
      break;
    }
    if (!plant.q().allFinite() || plant.qd().cwiseAbs().maxCoeff() > 1e3) {
      fail(m, kRunDiverged, "plant", "joint speed above 1000 rad/s or non-finite state");
      break;
    }
  }

  log.finish(m, current.endTime());
  m.status = statusWord(m.flags);
  result.timing.cycle_us_median = percentile(cycle_us, 0.5);
  result.timing.cycle_us_p99 = percentile(cycle_us, 0.99);
  result.timing.heap_allocs_per_cycle =
      counting ? static_cast<double>(allocs) / static_cast<double>(std::max<long>(m.cycles, 1)) : -1.0;
  result.timing.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  result.timing.plant_s = plant_s;
  result.timing.plant_steps = plant.integratorSteps();
  result.timing.plant_rejected_steps = plant.rejectedSteps();
  if (!o.out_dir.empty())
    writeRunFiles(s, result, o.write_trace ? &log.traceText() : nullptr, o.out_dir);
  return result;
}

}  // namespace opspace
