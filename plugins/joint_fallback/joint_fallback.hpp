// joint_fallback: the paper's "simple approach of switching into joint space control" (Section 1),
// as a baseline. Outside the singular region: osc_plain. Inside (SingularityDetector on the eq. 6
// measures with hysteresis, or sigma_min(diag(I/L, I) J_0) below a threshold with hysteresis):
// computed-torque control toward the IK solution of the desired pose,
//   tau = A (qdd_d - kv (q' - qd_d) - kp (q - q_t)) + b + g,
// q_t = IK(desired pose at t) nearest (weighted, 2 pi wrapped) to the previous target (the
// measured q on entry; the PUMA's closed form, or on another arm damped Newton from the previous
// target, opspace/math/ik.hpp, with detector sigma_min: the measures are the PUMA's), qd_d = (q_t -
// q_t,prev) / dt (0 on entry and while the pose is unreachable, when the last target is held),
// qdd_d = 0. The switch is decided before the torque (decide); on either switch the host is asked
// to re-anchor the reference at the current pose and twist first (paper Section 8), so OSC resumes
// with zero task error and the joint target starts from the pose the arm is at. Its torque peaks at
// the wrist lock are this law's, not the switch's and not a metric's: at q5 ~ 0 a rotation about x
// of {4} needs q4, q6 turned by about 90 deg at once (the IK of the first desired poses) and the
// two wrist branches are then nearly equidistant, so q_t jumps between cycles and qd_d = jump / dt
// is thousands of rad/s (ideal wrist_escape: tau2 = 2.5e5 N m, 1345 x its limit, at t = 4 ms in
// joint mode). The host clips it; the arm is thrown through the elbow region (q3' = -10 rad/s),
// where joint mode already commands 7.8 x on joint 2, and the switch back to OSC there (zero PD
// error after the re-anchor) commands 14 x from the speed terms alone (b, J^T Lambda J'q' with
// sigma_min 0.02 just past elbow_exit).
#pragma once

#include <optional>

#include "opspace/math/ik.hpp"
#include "opspace/math/osc.hpp"
#include "opspace/math/sigma_min_tracker.hpp"
#include "opspace/plugin/detector_params.hpp"
#include "opspace/plugin/strategy_util.hpp"
#include "opspace/puma/singularity_detector.hpp"

namespace opspace::strategies {

class JointFallback final : public Strategy {
 public:
  struct Config {
    bool use_sigma = false;  ///< detector: sigma_min (true) or measures.
    SingularityDetectorConfig detector;
    double sigma_enter = 0.04, sigma_exit = 0.06, length_m = 0.5;
    double kp = 400.0, kv = 40.0;
    Vec6 ik_weights = Vec6::Ones();
    OscFallback fallback;  ///< OSC mode.
  };
  static const ParamTable<Config>& params();
  static ParamSchema schema() { return params().schema(); }

  void configure(const Params& p, const Model& model) override;
  void reset() override;
  void decide(const DecisionInput& in, StrategyDecision& decision) override;
  void compute(const StrategyInput& in, StrategyOutput& out) override;

 private:
  void jointSpace(const StrategyInput& in, StrategyOutput& out, bool entry);
  void operationalSpace(const StrategyInput& in, StrategyOutput& out);

  Config c_;
  OscWorkspace ws_;
  SingularityDetector detector_;
  SingularitySet singular_;  // decide's detector state, used by compute
  bool joint_ = false, entry_ = false;
  double sigma_ = 0.0;
  SigmaMinTracker sigma_tracker_;  ///< sigma_, followed from the last cycle.
  Vec6 q_target_ = Vec6::Zero();
  bool puma_ = true;             // the PUMA's geometry: its closed-form IK and eq. 6 detector
  std::optional<Data> ik_work_;  // damped Newton's workspace (other arms), sized at configure
};

}  // namespace opspace::strategies
