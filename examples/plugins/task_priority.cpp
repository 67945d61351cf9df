// task_priority: operational space control with the wrist-centre position as the primary task
// and the hand orientation as a secondary task in its dynamically consistent null space, each
// level damped only as it nears a singularity (an out-of-tree example strategy, built only
// through the installed package: examples/plugins/CMakeLists.txt). Khatib 1987; Sentis and
// Khatib 2005. Frames and symbols: docs/notation.md.
//
// With J_0 = [J_p; J_o] (linear rows, angular rows; {0}), F* = [F*_p; F*_o] (eq. 3):
//   Lambda_p = (J_p A^-1 J_p^T + l_p I)^-1,  Jbar_p = A^-1 J_p^T Lambda_p,  N_p = I - Jbar_p J_p
//   F_p      = Lambda_p (F*_p - J_p' q'),    tau_p = J_p^T F_p
//   J_o|p    = J_o N_p,                       Lambda_o = (J_o|p A^-1 J_o|p^T + l_o I)^-1
//   F_o      = Lambda_o (F*_o - J_o' q' - J_o A^-1 tau_p)  (what tau_p already does to w')
//   Gamma    = tau_p + J_o|p^T F_o + b + g + N_p^T (I - J_o|p^T Jbar_o^T) Gamma0
// The orientation cannot disturb the position (J_p A^-1 N_p^T = 0), so at a wrist lock, which
// only the orientation level sees, the wrist centre keeps its path while the rotation about the
// degenerate axis is given up smoothly. Damping of a level, from the eigenvalues mu of its
// undamped J A^-1 J^T (3x3): r = mu_min / mean(mu);
//   l = damping_max mean(mu) (1 - r / ratio_on)^2  for r < ratio_on, else 0   (C1 at ratio_on).
// null_space_compensation is always `full` here (b + g added in joint space).
#include <Eigen/Eigenvalues>

#include "opspace/math/osc.hpp"
#include "opspace/plugin/param_table.hpp"
#include "opspace/plugin/register.hpp"
#include "opspace/plugin/strategy_util.hpp"

namespace {

using Mat36 = Eigen::Matrix<double, 3, 6>;
using Mat63 = Eigen::Matrix<double, 6, 3>;

class TaskPriority final : public opspace::Strategy {
 public:
  struct Config {
    double ratio_on = 0.02, damping_max = 0.05;
  };
  // Each parameter once: its schema line and the Config field its value goes to.
  static const opspace::ParamTable<Config>& params() {
    static const auto t =
        opspace::ParamTable<Config>()
            .real("ratio_on", 0.02, "", 1e-6, 1.0,
                  "Smallest/mean eigenvalue of a level's J A^-1 J^T below which it is damped",
                  &Config::ratio_on)
            .real("damping_max", 0.05, "", 0.0, 10.0,
                  "Damping at a singular level, over the mean eigenvalue of its J A^-1 J^T",
                  &Config::damping_max);
    return t;
  }
  static opspace::ParamSchema schema() { return params().schema(); }

  // The only place that may allocate: read the parameters (this strategy keeps nothing else).
  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    c_ = params().read(p);
  }

  // Nothing is ever removed from the task: the reference is never re-anchored.
  void decide(const opspace::DecisionInput& /*in*/, opspace::StrategyDecision& /*d*/) override {}

  // Every cycle; fixed-size Eigen only: no allocation.
  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    const opspace::Data& d = in.data;
    const opspace::Vec6 f_star = opspace::computeTaskAccel(in.gains, d, in.desired);
    out.rows_removed = 0;
    out.singularity_type = 0;

    // Primary: wrist-centre position.
    const Mat36 Jp = d.J_0.topRows<3>();
    const Mat63 Ainv_JpT = d.A_llt.solve(Jp.transpose());
    const double lp = damping(Jp * Ainv_JpT);
    Eigen::LLT<opspace::Mat3> llt_p(Jp * Ainv_JpT + lp * opspace::Mat3::Identity());
    // Secondary: orientation, in the null space of the primary.
    opspace::Mat3 Lp = opspace::Mat3::Identity();
    if (llt_p.info() == Eigen::Success) llt_p.solveInPlace(Lp);
    const Mat63 Jbar_p = Ainv_JpT * Lp;
    const opspace::Mat6 Np = opspace::Mat6::Identity() - Jbar_p * Jp;
    const opspace::Vec3 Fp = Lp * (f_star.head<3>() - d.Jdot_qdot_0.head<3>());
    const opspace::Vec6 tau_p = Jp.transpose() * Fp;

    const Mat36 Jo = d.J_0.bottomRows<3>();
    const Mat36 Jop = Jo * Np;
    const Mat63 Ainv_JopT = d.A_llt.solve(Jop.transpose());
    const double lo = damping(Jop * Ainv_JopT);
    Eigen::LLT<opspace::Mat3> llt_o(Jop * Ainv_JopT + lo * opspace::Mat3::Identity());
    if (llt_p.info() != Eigen::Success || llt_o.info() != Eigen::Success) {
      out.status = opspace::SolveStatus::kSingular;
      out.mode = "singular_hold";
      out.tau = opspace::computeSafeHoldTorque(d, in.safe_hold_kd);
      return;
    }
    opspace::Mat3 Lo = opspace::Mat3::Identity();
    llt_o.solveInPlace(Lo);
    const opspace::Vec3 accel_from_p = Jo * d.A_llt.solve(tau_p);
    const opspace::Vec3 Fo = Lo * (f_star.tail<3>() - d.Jdot_qdot_0.tail<3>() - accel_from_p);

    // Potentials: through the null space of both levels.
    const opspace::Vec6 gamma0 = opspace::computePotentialsTorque(in, f_star, out.singular);
    const opspace::Vec3 JbarT_g0 = Lo * (Jop * d.A_llt.solve(gamma0));
    const opspace::Vec6 tau_null = Np.transpose() * (gamma0 - Jop.transpose() * JbarT_g0);

    out.tau = tau_p + Jop.transpose() * Fo + d.b + d.g + tau_null;
    out.status = opspace::SolveStatus::kOk;
    out.damping = lo > lp ? lo : lp;
    out.mode = (lp > 0.0 || lo > 0.0) ? "priority_damped" : "priority";
  }

 private:
  /// The damping of one level from its undamped 3x3 J A^-1 J^T (see the header).
  double damping(const opspace::Mat3& lambda_inv) const {
    const Eigen::SelfAdjointEigenSolver<opspace::Mat3> es(lambda_inv, Eigen::EigenvaluesOnly);
    const opspace::Vec3& mu = es.eigenvalues();  // ascending
    const double mean = mu.sum() / 3.0;
    if (!(mean > 0.0)) return 0.0;
    const double r = mu[0] / mean;
    if (r >= c_.ratio_on) return 0.0;
    const double x = 1.0 - r / c_.ratio_on;
    return c_.damping_max * mean * x * x;
  }

  Config c_;
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(TaskPriority, "task_priority", "1.0.0",
                          "Task-priority OSC: wrist-centre position first, orientation in its "
                          "null space, each level damped near its singularities")
