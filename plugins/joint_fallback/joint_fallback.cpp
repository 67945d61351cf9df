#include "joint_fallback.hpp"

#include <cmath>

#include "opspace/math/error.hpp"
#include "opspace/math/joint_range.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/puma_ik.hpp"

namespace opspace::strategies {

const ParamTable<JointFallback::Config>& JointFallback::params() {
  using C = Config;
  static const auto t =
      ParamTable<C>()
          .choice<bool>("detector", "measures", {{"measures", false}, {"sigma_min", true}},
                        "Singular region: measures = eq. 6 detector (head/elbow/wrist "
                        "thresholds); sigma_min = sigma_min of diag(I/L, I) J_0 below sigma_enter",
                        &C::use_sigma)
          .include(&C::detector, singularityDetectorParams())
          .real("sigma_enter", 0.04, "", 0.0, 10.0,
                "detector = sigma_min: joint mode below this sigma_min (unitless)", &C::sigma_enter)
          .real("sigma_exit", 0.06, "", 0.0, 10.0,
                "detector = sigma_min: back to OSC above this sigma_min", &C::sigma_exit)
          .real("length_m", 0.5, "m", 1e-3, 10.0,
                "Characteristic length L of sigma_min: linear rows of J_0 divided by L",
                &C::length_m)
          .real("kp", 400.0, "1/s^2", 0.0, 1e6, "Joint-space stiffness gain (joint mode)", &C::kp)
          .real("kv", 40.0, "1/s", 0.0, 1e4, "Joint-space damping gain (joint mode)", &C::kv)
          .vec6("ik_weights", {1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, "", 0.0, 1e6,
                "Weights of the joint distance sum w_i dq_i^2 choosing the IK solution (the "
                "PUMA's closed form; damped Newton takes the solution nearest the last target)",
                &C::ik_weights)
          .include(&C::fallback, oscFallbackParams())
          .check([](const C& c) {
            if (c.use_sigma && !(c.sigma_exit > c.sigma_enter))
              throw ConfigError("joint_fallback: need sigma_enter < sigma_exit");
          });
  return t;
}

void JointFallback::configure(const Params& p, const Model& model) {
  c_ = params().read(p);
  const std::string not_puma = pumaGeometryMismatch(model);
  puma_ = not_puma.empty();
  if (!puma_ && !c_.use_sigma)
    throw ConfigError(
        "joint_fallback: detector 'measures' (the PUMA's eq. 6 measures) needs "
        "puma_geometry, which robot '" +
        model.description.name + "' does not meet (" + not_puma +
        "); expected detector: sigma_min");
  ik_work_.emplace(model);
  detector_ = SingularityDetector(c_.detector);
  ws_.resize(6);
  reset();
}

void JointFallback::reset() {
  detector_.reset();
  singular_ = SingularitySet{};
  joint_ = entry_ = false;
  sigma_ = 0.0;
  sigma_tracker_.reset();
  q_target_.setZero();
}

void JointFallback::decide(const DecisionInput& in, StrategyDecision& decision) {
  if (puma_) detector_.update(in.model, in.data, singular_);  // else nothing is flagged
  sigma_ = sigma_tracker_.computeSigmaMin(in.data, c_.length_m);
  const bool was_joint = joint_;
  joint_ = c_.use_sigma ? sigma_ < (was_joint ? c_.sigma_exit : c_.sigma_enter)
                        : detector_.active() != kNoSingularity;
  entry_ = joint_ && !was_joint;
  // Every change of mode (Section 8): back to OSC every task row returns against a reference
  // that starts at the measured pose; into joint mode the IK target starts there too.
  decision.reanchor = was_joint != joint_;
}

void JointFallback::compute(const StrategyInput& in, StrategyOutput& out) {
  out.singular = singular_;
  out.sigma_min = sigma_;
  out.damping = 0.0;
  out.rows_removed = 0;
  out.singularity_type = singularityType(out.singular.active);
  out.status = SolveStatus::kOk;
  if (joint_) {
    jointSpace(in, out, entry_);
  } else {
    operationalSpace(in, out);
  }
}

void JointFallback::jointSpace(const StrategyInput& in, StrategyOutput& out, bool entry) {
  const Data& data = in.data;
  if (entry) q_target_ = data.q;
  Vec6 qd_d = Vec6::Zero(), q_new;
  const bool solved =
      puma_ ? solvePumaIkNearest(in.model, in.desired.pose, q_target_, c_.ik_weights, q_new)
            : solveIkNewton(in.model, *ik_work_, in.desired.pose, q_target_, q_new) ==
                  IkStatus::kConverged;
  if (solved) {
    if (!entry && in.dt > 0.0) qd_d = (q_new - q_target_) / in.dt;
    q_target_ = q_new;
  }
  Vec6 e;  // q - q_t, each to (-pi, pi]
  for (int i = 0; i < kDof; ++i) e[i] = wrapAngle(data.q[i] - q_target_[i]);
  const Vec6 qdd = -c_.kv * (data.qd - qd_d) - c_.kp * e;  // qdd_d = 0
  out.tau = data.A * qdd + data.b + data.g;
  out.mode = "joint";
}

void JointFallback::operationalSpace(const StrategyInput& in, StrategyOutput& out) {
  const Vec6 f_star = computeTaskAccel(in.gains, in.data, in.desired);
  ws_.J = in.data.J_0;
  ws_.F_star = f_star;
  ws_.Jdot_qdot = in.data.Jdot_qdot_0;
  out.mode = "osc";
  const SolveStatus status = computeTaskInertia(in.data, ws_, 0.0, c_.fallback.rcond_min);
  finishOscCycle(in, ws_, status, f_star, out);
}

}  // namespace opspace::strategies
