// What the strategy plugins share on top of the maths: the potentials' sum, the OSC fallback
// (declared once), the end of an OSC cycle and the collapsed cycle.
#pragma once

#include "opspace/math/collapse.hpp"
#include "opspace/math/osc.hpp"
#include "opspace/plugin/param_table.hpp"
#include "opspace/plugin/strategy.hpp"
#include "opspace/puma/singularity_set.hpp"

namespace opspace {

/// Sum of the potentials' Gamma0 (N m, 6).
Vec6 computePotentialsTorque(const StrategyInput& in, const Vec6& task_accel,
                             const SingularitySet& singular);

/// When every task-solving strategy gives up on Lambda^-1 (parameter rcond_min, declared once by
/// addOscFallbackParams); it then holds with StrategyInput::safe_hold_kd.
struct OscFallback {
  double rcond_min = 1e-12;  ///< Reciprocal condition of Lambda^-1 below which it is 'singular'.
};
const ParamTable<OscFallback>& oscFallbackParams();
void addOscFallbackParams(ParamSchema& schema);
OscFallback oscFallbackFromParams(const Params& params);

/// The end of a strategy's cycle on a solved workspace (J, F*, J'q' set, `status` from
/// computeTaskInertia): kOk gives the potentials through N^T and the OSC torque; otherwise the
/// safe hold (kd = in.safe_hold_kd), mode "singular_hold". Sets out.tau, out.status (out.mode on
/// the hold).
void finishOscCycle(const StrategyInput& in, const OscWorkspace& ws, SolveStatus status,
                    const Vec6& task_accel, StrategyOutput& out);

/// One control cycle on the collapsed task: F* (eq. 3) from in, collapseTask, the task inertia,
/// the potentials' Gamma0 (they read out.singular, to be filled before) through N^T of the
/// collapsed J, and computeOscTorque. Sets out.tau, status, rows_removed, damping (largest
/// w mu) and mode: "osc", "collapsed" (rows dropped), "blending" (a row with 0 < w < 1) or
/// "singular_hold" (solve failed: b + g - A k_d q', k_d = in.safe_hold_kd).
void computeCollapsedControl(const StrategyInput& in, const CollapseSpec& spec,
                             CollapseWorkspace& ws, const OscFallback& fallback,
                             StrategyOutput& out);

}  // namespace opspace
