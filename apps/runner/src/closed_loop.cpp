// The closed loop: ClosedLoop::run() is the cycle's steps in order (closed_loop.hpp).
#include "opspace/runner/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include <spdlog/spdlog.h>

#include "actuator.hpp"
#include "checked_potential.hpp"
#include "opspace/math/alloc_counter.hpp"
#include "opspace/math/osc.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/plant/engine.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/runner/control_cycle.hpp"
#include "opspace/runner/friction_compensation.hpp"
#include "opspace/runner/validate.hpp"
#include "run_failures.hpp"
#include "run_files.hpp"
#include "run_log_thread.hpp"
#include "sensors.hpp"

namespace opspace {

namespace {

using Clock = std::chrono::steady_clock;

double microsecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::min<double>(
      static_cast<double>(v.size() - 1), std::floor(p * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

std::vector<CheckedPotential> checkedPotentials(ScenarioPlugins& plugins) {
  std::vector<CheckedPotential> checked;
  checked.reserve(plugins.potentials.size());
  for (auto& p : plugins.potentials) checked.emplace_back(p.object.get(), p.record.name);
  return checked;
}

std::vector<NullSpacePotential*> pointersTo(std::vector<CheckedPotential>& checked) {
  std::vector<NullSpacePotential*> ptrs;
  for (auto& c : checked) ptrs.push_back(&c);
  return ptrs;
}

std::unique_ptr<sim::PlantEngine> makeRunPlant(const Scenario& s) {
  sim::PlantOptions po;
  po.friction = s.imperfections.plant_friction;
  po.stiction = s.imperfections.plant_stiction;
  po.rotor_mount =
      s.plant.rotor_mount == "parent" ? sim::RotorMount::kParent : sim::RotorMount::kGround;
  po.control_period_s = s.dt();
  po.integrator_accuracy = s.plant.integrator_accuracy;
  auto plant = sim::makePlant(sim::engineFromName(s.plant.engine), s.robot, po);
  plant->setState(s.q0, s.qd0);
  return plant;
}

ControlSettings controlSettings(const Scenario& s, const std::vector<NullSpacePotential*>& pots) {
  ControlSettings c;
  c.gains = s.gains;
  c.compensation = s.compensation;
  c.potentials = pots.data();
  c.num_potentials = pots.size();
  c.dt = s.dt();
  c.restart_min_duration_s = s.restart_min_duration_s;
  c.safe_hold_kd = s.safety.fallback_kd_per_s;
  return c;
}

/// One run: the set-up (may allocate) in the constructor, then run()'s cycles, then finish().
class ClosedLoop {
 public:
  ClosedLoop(const Scenario& s, const RunOptions& o, RunResult& result);
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// Every cycle, to the end of the scenario or the plant's failure.
  void run() {
    const long n = s_.cycles();
    for (long k = 0; k < n; ++k) {
      t_ = static_cast<double>(k) * s_.dt();
      readSensors();
      reAnchor();
      computeGuarded();
      holdIfFailed();
      actuate();
      record();
      if (!step()) break;
    }
  }

  /// The metrics, the timing, and the files (when out_dir is set).
  void finish();

 private:
  void readSensors();
  void reAnchor();
  void computeGuarded();
  void holdIfFailed();
  void actuate();
  void record();
  bool step();
  void observe(const HostReading& host) const;

  const Scenario& s_;
  const RunOptions& o_;
  RunResult& result_;
  RunMetrics& m_;
  const Clock::time_point wall0_ = Clock::now();
  // The plugins first (validateScenario's checks): a bad config throws before anything else.
  const PluginHost host_;
  const Model model_;  ///< The controller's own model.
  Data data_;          ///< Its kinematics and dynamics at the measured state.
  ScenarioPlugins plugins_;
  std::vector<CheckedPotential> checked_;
  std::vector<NullSpacePotential*> potential_ptrs_;  ///< Into checked_.
  const Trajectory original_;
  /// The metrics.window_from scenario, loaded once for the window and the config hash.
  const std::optional<Scenario> window_sibling_;
  /// RunLog, on a thread of its own when o.log_thread (no observer): started before the plant
  /// is built, so that the singular window's path is followed meanwhile.
  RunLogThread log_;
  const std::unique_ptr<sim::PlantEngine> plant_;
  Trajectory current_;  ///< The reference in use: re-anchored by reAnchor().
  const ControlSettings control_;
  Sensors sensors_;
  const bool compensate_;
  const FrictionCompensator friction_;
  Actuator actuator_;
  const bool counting_ = allocationCountingEnabled();
  std::vector<double> cycle_us_;
  std::uint64_t allocs_ = 0;
  double plant_s_ = 0.0;
  bool safe_mode_ = false;
  // This cycle.
  double t_ = 0.0;
  Vec6 q_true_, qd_true_, q_meas_, qd_meas_, tau_applied_;
  ControlCycle cycle_;
  double model_us_ = 0.0;  ///< The model update's share of the timed compute.
};

ClosedLoop::ClosedLoop(const Scenario& s, const RunOptions& o, RunResult& result)
    : s_(s),
      o_(o),
      result_(result),
      m_(result.metrics),
      host_(scenarioPluginDirs(s, o.extra_plugin_dirs)),
      model_(perturbedModel(s, s.seed)),
      data_(model_),
      plugins_(createScenarioPlugins(s, host_, model_)),
      checked_(checkedPotentials(plugins_)),
      potential_ptrs_(pointersTo(checked_)),
      original_(buildTrajectory(s)),
      window_sibling_(s.metrics.window_from.empty() ? std::nullopt
                                                    : std::optional(loadWindowSibling(s))),
      log_(o.log_thread && !o.on_cycle, s, window_sibling_ ? &*window_sibling_ : nullptr, original_,
           o.write_trace, o.window_cache),
      plant_(makeRunPlant(s)),
      current_(original_),
      control_(controlSettings(s, potential_ptrs_)),
      sensors_(s.imperfections, s.seed, s.dt()),
      compensate_(s.friction_compensation == FrictionCompensation::kModel),
      friction_(model_.description.joints, FrictionCompensator::bandFor(sensors_.speedNoiseStd())),
      actuator_(s.robot.torqueLimits(), s.imperfections.control_delay_cycles) {
  const auto& strategy = plugins_.strategy.record;
  result_.plugins.push_back({"strategy", strategy.name, strategy.version, strategy.file});
  for (auto& p : plugins_.potentials)
    result_.plugins.push_back({"potential", p.record.name, p.record.version, p.record.file});
  result_.config_hash = hashText(canonicalText(s, window_sibling_ ? &*window_sibling_ : nullptr));
  plugins_.strategy->reset();
  for (auto& p : plugins_.potentials) p->reset();
  cycle_us_.reserve(static_cast<std::size_t>(s.cycles()));
  spdlog::debug(
      "opspace: run {}: strategy {} {} ({}), {} potential(s), plant {}, {} cycles of {} s", s.name,
      strategy.name, strategy.version, strategy.file, plugins_.potentials.size(), s.plant.engine,
      s.cycles(), s.dt());
}

/// The true state from the plant, the measured one through the sensors, and the controller's
/// model at the measured state (timed and allocation-counted with the compute).
void ClosedLoop::readSensors() {
  q_true_ = plant_->q();
  qd_true_ = plant_->qd();
  sensors_.read(q_true_, qd_true_, q_meas_, qd_meas_);
  cycle_ = ControlCycle{};
  const std::uint64_t a0 = counting_ ? allocationCount() : 0;
  for (auto& c : checked_) c.startCycle();
  const auto c0 = Clock::now();
  computeAll(model_, data_, q_meas_, qd_meas_);
  model_us_ = microsecondsSince(c0);
  if (counting_) allocs_ += allocationCount() - a0;
}

/// The strategy decides; the host re-anchors the reference if asked (paper Section 8) and
/// evaluates the desired motion on the reference in use. In the safe hold: only the latter.
void ClosedLoop::reAnchor() {
  if (safe_mode_) {
    cycle_.desired = current_.evaluate(t_);
    return;
  }
  decideAndReanchor(*plugins_.strategy, model_, data_, control_, t_, counting_, current_, cycle_);
  if (cycle_.reanchored) ++m_.restarts;
}

/// The strategy's torque (and the controller-side friction compensation), then the checks of the
/// cycle: a throw, a potential's failure, a non-finite torque, the compute budget.
void ClosedLoop::computeGuarded() {
  const std::string& strategy = plugins_.strategy.record.name;
  if (!safe_mode_) {
    if (!cycle_.threw)
      computeTorque(*plugins_.strategy, model_, data_, control_, t_, counting_, cycle_);
    if (cycle_.threw) {
      fail(m_, kRunFailed, strategy, std::string(cycle_.threw) + " threw: " + cycle_.what);
    } else if (compensate_) {
      const auto f0 = Clock::now();
      cycle_.out.tau += friction_.torque(cycle_.out.tau, data_, qd_meas_);
      cycle_.us += microsecondsSince(f0);
    }
  }
  if (counting_) allocs_ += cycle_.allocs;
  const double us = model_us_ + cycle_.us;
  cycle_us_.push_back(us);
  for (const auto& c : checked_)
    if (c.failed()) fail(m_, c.status(), c.name(), c.what());
  if (!safe_mode_ && !stopped(m_) && !cycle_.out.tau.allFinite())
    fail(m_, kRunDiverged, strategy, "compute returned a non-finite torque");
  if (!safe_mode_ && s_.safety.compute_budget_us > 0 && us > s_.safety.compute_budget_us)
    overBudget(m_, strategy, checked_, us, s_.safety.compute_budget_us);
}

/// Once a plugin failed or diverged, the safe hold b + g - A kd q' for the rest of the run.
void ClosedLoop::holdIfFailed() {
  safe_mode_ = safe_mode_ || stopped(m_);
  if (!safe_mode_) return;
  cycle_.out = StrategyOutput{};
  cycle_.out.mode = "safe_hold";
  cycle_.out.tau = computeSafeHoldTorque(data_, s_.safety.fallback_kd_per_s);
}

void ClosedLoop::actuate() {
  tau_applied_ = actuator_.apply(cycle_.out.tau);
}

/// The true state at t against the original path, the reference in use and the goal; then the
/// per-cycle observer, if any.
void ClosedLoop::record() {
  const LoggedCycle c{t_,
                      q_true_,
                      qd_true_,
                      cycle_.desired,
                      cycle_.out,
                      tau_applied_,
                      actuator_.saturated(),
                      cycle_.reanchored};
  if (o_.on_cycle)
    observe(log_.addNow(c));
  else
    log_.add(c);
}

void ClosedLoop::observe(const HostReading& host) const {
  const StrategyOutput& out = cycle_.out;
  CycleView v;
  v.t = t_;
  v.q = q_true_;
  v.actual = log_.log().truthData().T_0c;
  v.desired = cycle_.desired.pose;
  v.mode = out.mode;
  v.strategy_active = out.singular.active;
  v.host_active = host.flags;
  v.host_singular = host.singular;
  computeDegenerateDirections(log_.log().truth(), log_.log().truthData(), v.directions);
  if (out.singular.active & kHeadLock) v.directions.head_dir = out.singular.head_dir;
  if (out.singular.active & kElbowLock) v.directions.elbow_dir = out.singular.elbow_dir;
  if (out.singular.active & kWristLock) v.directions.wrist_dir = out.singular.wrist_dir;
  v.directions.active = v.strategy_active | v.host_active;
  o_.on_cycle(v);
}

/// The plant integrates one control period under the applied torque. False (the run ends,
/// diverged) if it failed or left the plausible state.
bool ClosedLoop::step() {
  try {
    const auto p0 = Clock::now();
    plant_->step(tau_applied_);
    plant_s_ += std::chrono::duration<double>(Clock::now() - p0).count();
  } catch (const std::exception& e) {
    fail(m_, kRunDiverged, "plant", std::string("simulation failed: ") + e.what());
    return false;
  }
  if (!plant_->q().allFinite() || plant_->qd().cwiseAbs().maxCoeff() > 1e3) {
    fail(m_, kRunDiverged, "plant", "joint speed above 1000 rad/s or non-finite state");
    return false;
  }
  return true;
}

void ClosedLoop::finish() {
  log_.finish();
  log_.log().finish(m_, current_.endTime());
  m_.status = runStatus(m_.flags);
  RunTiming& timing = result_.timing;
  timing.cycle_us_median = percentile(cycle_us_, 0.5);
  timing.cycle_us_p99 = percentile(cycle_us_, 0.99);
  timing.heap_allocs_per_cycle =
      counting_ ? static_cast<double>(allocs_) / static_cast<double>(std::max<long>(m_.cycles, 1))
                : -1.0;
  timing.wall_s = std::chrono::duration<double>(Clock::now() - wall0_).count();
  timing.plant_s = plant_s_;
  timing.plant_steps = plant_->integratorSteps();
  timing.plant_rejected_steps = plant_->rejectedSteps();
  spdlog::debug("opspace: run {}: {} after {} cycles, {:.3f} s wall, {} plant steps ({} rejected)",
                s_.name, statusText(m_.status), m_.cycles, timing.wall_s, timing.plant_steps,
                timing.plant_rejected_steps);
  if (!o_.out_dir.empty())
    writeRunFiles(s_, result_, o_.write_trace ? &log_.log().traceText() : nullptr, o_.out_dir);
}

}  // namespace

RunResult runScenario(const Scenario& s, const RunOptions& o) {
  RunResult result;
  ClosedLoop loop(s, o, result);
  loop.run();
  loop.finish();
  return result;
}

}  // namespace opspace
