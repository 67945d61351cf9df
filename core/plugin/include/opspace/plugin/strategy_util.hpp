// What the strategy plugins share on top of the maths: the potentials' sum, the OSC fallback and
// the detector's parameters (declared once), the end of an OSC cycle and the collapsed cycle.
#pragma once

#include "opspace/math/collapse.hpp"
#include "opspace/math/osc.hpp"
#include "opspace/plugin/param_table.hpp"
#include "opspace/plugin/strategy.hpp"
#include "opspace/puma/singularity_detector.hpp"

namespace opspace {

/// Sum of the potentials' Gamma0 (N m, 6).
Vec6 computePotentialsTorque(const StrategyInput& in, const Vec6& task_accel,
                             const SingularitySet& singular);

/// What every task-solving strategy does when Lambda^-1 cannot be factored (parameters
/// rcond_min and fallback_kd, declared once by addOscFallbackParams).
struct OscFallback {
  double rcond_min = 1e-12;   ///< Reciprocal condition of Lambda^-1 below which it is 'singular'.
  double fallback_kd = 20.0;  ///< 1/s: damping of the safe hold b + g - A kd q'.
};
const ParamTable<OscFallback>& oscFallbackParams();
void addOscFallbackParams(ParamSchema& schema);
OscFallback oscFallbackFromParams(const Params& params);

/// The end of a strategy's cycle on a solved workspace (J, F*, J'q' set, `status` from
/// computeTaskInertia): kOk gives the potentials through N^T and the OSC torque; otherwise the
/// safe hold with mode "singular_hold". Sets out.tau, out.status (and out.mode on fallback).
void finishOscCycle(const StrategyInput& in, const OscWorkspace& ws, SolveStatus status,
                    const Vec6& task_accel, const OscFallback& fallback, StrategyOutput& out);

/// One control cycle on the collapsed task: F* (eq. 3) from in, collapseTask, the task inertia,
/// the potentials' Gamma0 (they read out.singular, to be filled before) through N^T of the
/// collapsed J, and computeOscTorque. Sets out.tau, status, rows_removed, damping (largest
/// w mu) and mode: "osc", "collapsed" (rows dropped), "blending" (a row with 0 < w < 1) or
/// "singular_hold" (solve failed: b + g - A k_d q').
void computeCollapsedControl(const StrategyInput& in, const CollapseSpec& spec,
                             CollapseWorkspace& ws, const OscFallback& fallback,
                             StrategyOutput& out);

/// The detector's parameters, for a plugin's table (include(&Config::detector, ...)):
/// detect_head, detect_elbow, detect_wrist (bool), head_enter_m, head_exit_m, elbow_enter_m,
/// elbow_exit_m (m), wrist_enter, wrist_exit (|S5|), with the defaults of
/// SingularityDetectorConfig; the check 0 < enter < exit (ConfigError).
const ParamTable<SingularityDetectorConfig>& singularityDetectorParams();
/// The same added to a schema, and read back.
void addSingularityDetectorParams(ParamSchema& schema);
SingularityDetectorConfig singularityDetectorConfig(const Params& params);

}  // namespace opspace
