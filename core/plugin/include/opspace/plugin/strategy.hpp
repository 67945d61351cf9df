// Singularity-handling strategy plugins: each cycle a decision from the measured state (what is
// treated as singular, whether the reference must be re-anchored), then from the model workspace
// and the desired task motion to joint torques, plus diagnostics the host records.
#pragma once

#include <cstddef>

#include "opspace/math/osc.hpp"
#include "opspace/plugin/parameters.hpp"
#include "opspace/plugin/potential.hpp"
#include "opspace/plugin/task.hpp"

namespace opspace {

struct StrategyInput {
  const Model& model;
  const Data& data;  ///< computeAll done at the measured state.
  const TaskTarget& desired;
  const TaskGains& gains;
  NullSpaceCompensation compensation;
  NullSpacePotential* const* potentials;  ///< The configured potentials, in config order.
  std::size_t num_potentials;
  double t;   ///< Time since the start of the run (s).
  double dt;  ///< Control period (s).
  /// k_d (1/s) of the safe hold b + g - A k_d q' (computeSafeHoldTorque) for a strategy that
  /// cannot solve its task: the scenario's safety.fallback_kd_per_s, the gain of the host's own
  /// hold after a plugin failure, so there is one safe-hold gain.
  double safe_hold_kd;
};

struct StrategyOutput {
  Vec6 tau = Vec6::Zero();   ///< Commanded joint torques (N m), before host saturation.
  const char* mode = "osc";  ///< Static string naming the control mode this cycle.
  SingularitySet singular;   ///< What the strategy treats as singular (its own detector).
  int rows_removed = 0;
  int singularity_type = 0;  ///< 0 none, 1 or 2 (Khatib's types; 2 if any type 2 is active).
  double sigma_min = 0.0;    ///< Smallest singular value of the (homogeneous) J it used.
  double damping = 0.0;      ///< lambda^2 used (damped strategies).
  SolveStatus status = SolveStatus::kOk;
};

/// What decide() sees: the measured state only (the desired motion is not evaluated yet).
struct DecisionInput {
  const Model& model;
  const Data& data;  ///< computeAll done at the measured state.
  double t;          ///< Time since the start of the run (s).
  double dt;         ///< Control period (s).
};

/// What a strategy decides before the host evaluates the desired motion.
struct StrategyDecision {
  /// Paper Section 8: restart the reference at t from the pose and twist of data (with the
  /// outgoing desired acceleration) before compute(). Set it on every change of the active set:
  /// the cycle a removed task row starts to regain weight (a full or partial exit, or a blended
  /// row's weight leaving 1) and the cycle a row is removed (an entry). The host re-anchors
  /// first, so the PD error of every row that keeps or regains weight is zero on that cycle.
  bool reanchor = false;
};

/// Lifecycle: configure (the only place that may allocate), reset (before each run), then every
/// cycle decide (updates the strategy's own state: active set, weights) and compute (the torque
/// from that state and the desired motion; the host may re-anchor the reference in between).
/// decide and compute must not allocate. Each run is its own process with its own instances.
class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual void configure(const Params& params, const Model& model) = 0;
  virtual void reset() {}
  virtual void decide(const DecisionInput& in, StrategyDecision& decision) = 0;
  virtual void compute(const StrategyInput& in, StrategyOutput& out) = 0;
};

/// One cycle for callers with no reference to re-anchor (tests, benchmarks): decide at in's
/// measured state, then compute with in.desired as given. Returns the decision's re-anchor.
inline bool decideAndCompute(Strategy& s, const StrategyInput& in, StrategyOutput& out) {
  StrategyDecision d;
  s.decide(DecisionInput{in.model, in.data, in.t, in.dt}, d);
  s.compute(in, out);
  return d.reanchor;
}

}  // namespace opspace
