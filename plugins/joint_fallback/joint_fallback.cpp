// joint_fallback: the paper's "simple approach of switching into joint space control" (Section 1),
// as a baseline. Outside the singular region: osc_plain. Inside (SingularityDetector on the eq. 6
// measures with hysteresis, or sigma_min(diag(I/L, I) J_0) below a threshold with hysteresis):
// computed-torque control toward the IK solution of the desired pose,
//   tau = A (qdd_d - kv (q' - qd_d) - kp (q - q_t)) + b + g,
// q_t = IK(desired pose at t) nearest (weighted, 2 pi wrapped) to the previous target (the
// measured q on entry), qd_d = (q_t - q_t,prev) / dt (0 on entry and while the pose is
// unreachable, when the last target is held), qdd_d = 0. The switch is decided before the torque
// (decide); on either switch the host is asked to re-anchor the reference at the current pose
// and twist first (paper Section 8), so OSC resumes with zero task error and the joint target
// starts from the pose the arm is at.
// Its torque peaks at the wrist lock are this law's, not the switch's and not a metric's: at
// q5 ~ 0 a rotation about x of {4} needs q4, q6 turned by about 90 deg at once (the IK of the
// first desired poses) and the two wrist branches are then nearly equidistant, so q_t jumps
// between cycles and qd_d = jump / dt is thousands of rad/s (ideal wrist_escape: tau2 = 2.5e5
// N m, 1345 x its limit, at t = 4 ms in joint mode). The host clips it; the arm is thrown through
// the elbow region (q3' = -10 rad/s), where joint mode already commands 7.8 x on joint 2, and the
// switch back to OSC there (zero PD error after the re-anchor) commands 14 x from the speed
// terms alone (b, J^T Lambda J'q' with sigma_min 0.02 just past elbow_exit).
#include <cmath>

#include "opspace/error.hpp"
#include "opspace/osc.hpp"
#include "opspace/plugin/register.hpp"
#include "opspace/puma_ik.hpp"
#include "opspace/singularity_detector.hpp"

namespace {

class JointFallback final : public opspace::Strategy {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addChoice("detector", "measures", {"measures", "sigma_min"},
                "Singular region: measures = eq. 6 detector (head/elbow/wrist thresholds); "
                "sigma_min = sigma_min of diag(I/L, I) J_0 below sigma_enter");
    opspace::addSingularityDetectorParams(s);
    s.addDouble("sigma_enter", 0.04, "", 0.0, 10.0,
                "detector = sigma_min: joint mode below this sigma_min (unitless)");
    s.addDouble("sigma_exit", 0.06, "", 0.0, 10.0,
                "detector = sigma_min: back to OSC above this sigma_min");
    s.addDouble("length_m", 0.5, "m", 1e-3, 10.0,
                "Characteristic length L of sigma_min: linear rows of J_0 divided by L");
    s.addDouble("kp", 400.0, "1/s^2", 0.0, 1e6, "Joint-space stiffness gain (joint mode)");
    s.addDouble("kv", 40.0, "1/s", 0.0, 1e4, "Joint-space damping gain (joint mode)");
    s.addVector("ik_weights", {1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, 6, "", 0.0, 1e6,
                "Weights of the joint distance sum w_i dq_i^2 choosing the IK solution");
    opspace::addOscFallbackParams(s);  // OSC mode
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& model) override {
    if (!opspace::pumaIkApplies(model))
      throw opspace::PluginError("joint_fallback: the robot '" + model.description().name +
                                 "' does not have the AKB PUMA 560 geometry its IK assumes");
    use_sigma_ = p.getString("detector") == "sigma_min";
    detector_ = opspace::SingularityDetector(opspace::singularityDetectorConfig(p));
    sigma_enter_ = p.getDouble("sigma_enter");
    sigma_exit_ = p.getDouble("sigma_exit");
    if (use_sigma_ && !(sigma_exit_ > sigma_enter_))
      throw opspace::ConfigError("joint_fallback: need sigma_enter < sigma_exit");
    length_m_ = p.getDouble("length_m");
    kp_ = p.getDouble("kp");
    kv_ = p.getDouble("kv");
    weights_ = p.getVec6("ik_weights");
    fallback_ = opspace::oscFallbackFromParams(p);
    ws_.resize(6);
    reset();
  }

  void reset() override {
    detector_.reset();
    singular_ = opspace::SingularitySet{};
    joint_ = entry_ = false;
    sigma_ = 0.0;
    q_target_.setZero();
  }

  void decide(const opspace::DecisionInput& in, opspace::StrategyDecision& decision) override {
    detector_.update(in.model, in.data, singular_);
    sigma_ = opspace::computeJacobianSigmaMin(in.data, length_m_);
    const bool was_joint = joint_;
    joint_ = use_sigma_ ? sigma_ < (was_joint ? sigma_exit_ : sigma_enter_)
                        : detector_.active() != opspace::kNoSingularity;
    entry_ = joint_ && !was_joint;
    // Every change of mode (Section 8): back to OSC every task row returns against a reference
    // that starts at the measured pose; into joint mode the IK target starts there too.
    decision.reanchor = was_joint != joint_;
  }

  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    out.singular = singular_;
    out.sigma_min = sigma_;
    out.damping = 0.0;
    out.rows_removed = 0;
    out.singularity_type = opspace::singularityType(out.singular.active);
    out.status = opspace::SolveStatus::kOk;
    if (joint_) {
      jointSpace(in, out, entry_);
    } else {
      operationalSpace(in, out);
    }
  }

 private:
  void jointSpace(const opspace::StrategyInput& in, opspace::StrategyOutput& out, bool entry) {
    const opspace::Data& data = in.data;
    if (entry) q_target_ = data.q;
    opspace::Vec6 qd_d = opspace::Vec6::Zero(), q_new;
    if (opspace::solvePumaIkNearest(in.model, in.desired.pose, q_target_, weights_, q_new)) {
      if (!entry && in.dt > 0.0) qd_d = (q_new - q_target_) / in.dt;
      q_target_ = q_new;
    }
    opspace::Vec6 e;  // q - q_t, each to (-pi, pi]
    for (int i = 0; i < opspace::kDof; ++i)
      e[i] = std::remainder(data.q[i] - q_target_[i], 2 * M_PI);
    const opspace::Vec6 qdd = -kv_ * (data.qd - qd_d) - kp_ * e;  // qdd_d = 0
    out.tau = data.A * qdd + data.b + data.g;
    out.mode = "joint";
  }

  void operationalSpace(const opspace::StrategyInput& in, opspace::StrategyOutput& out) {
    const opspace::Vec6 f_star = opspace::computeTaskAccel(in.gains, in.data, in.desired);
    ws_.J = in.data.J_0;
    ws_.F_star = f_star;
    ws_.Jdot_qdot = in.data.Jdot_qdot_0;
    out.mode = "osc";
    const opspace::SolveStatus status =
        opspace::computeTaskInertia(in.data, ws_, 0.0, fallback_.rcond_min);
    opspace::finishOscCycle(in, ws_, status, f_star, fallback_, out);
  }

  opspace::OscWorkspace ws_;
  opspace::SingularityDetector detector_;
  opspace::SingularitySet singular_;  // decide's detector state, used by compute
  bool use_sigma_ = false, joint_ = false, entry_ = false;
  double sigma_enter_ = 0.04, sigma_exit_ = 0.06, length_m_ = 0.5, sigma_ = 0.0;
  double kp_ = 400.0, kv_ = 40.0;
  opspace::OscFallback fallback_;
  opspace::Vec6 weights_ = opspace::Vec6::Ones(), q_target_ = opspace::Vec6::Zero();
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(JointFallback, "joint_fallback", "1.0.0",
                          "OSC away from singularities, joint-space computed torque toward the "
                          "closed-form IK of the desired pose inside the singular region")
