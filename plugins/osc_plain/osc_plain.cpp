// osc_plain: Khatib's operational space formulation with no singularity handling (the control
// case of every benchmark). Gamma = J^T Lambda (F* - J'q') + b + g + N^T Gamma0.
#include "opspace/osc.hpp"
#include "opspace/plugin/register.hpp"

namespace {

class OscPlain final : public opspace::Strategy {
 public:
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addDouble("rcond_min", 1e-12, "", 0.0, 1e-2,
                "Reciprocal condition of J A^-1 J^T below which the solve reports 'singular' "
                "and the torque falls back to b + g - A kd q'");
    s.addDouble("fallback_kd", 20.0, "1/s", 0.0, 1e3,
                "Joint damping of the fallback torque when the solve is singular");
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    rcond_min_ = p.getDouble("rcond_min");
    fallback_kd_ = p.getDouble("fallback_kd");
    ws_.resize(6);
  }

  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    const opspace::Vec6 f_star = opspace::computeTaskAccel(in.gains, in.data, in.desired);
    ws_.J = in.data.J_0;
    ws_.F_star = f_star;
    ws_.Jdot_qdot = in.data.Jdot_qdot_0;
    out.mode = "osc";
    out.rows_removed = 0;
    out.singularity_type = 0;
    out.restart_trajectory = false;
    out.status = opspace::computeTaskInertia(in.data, ws_, 0.0, rcond_min_);
    if (out.status != opspace::SolveStatus::kOk) {
      out.mode = "singular_hold";
      out.tau = opspace::computeSafeHoldTorque(in.data, fallback_kd_);
      return;
    }
    const opspace::Vec6 gamma0 = opspace::computePotentialsTorque(in, f_star, out.singular);
    out.tau = opspace::computeOscTorque(in.data, ws_, gamma0, in.compensation);
  }

 private:
  opspace::OscWorkspace ws_;
  double rcond_min_ = 1e-12;
  double fallback_kd_ = 20.0;
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(OscPlain, "osc_plain", "1.0.0",
                          "Operational space control, no singularity handling (control case); "
                          "control point: wrist centre")
