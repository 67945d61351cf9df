// manipulability: a null-space potential that climbs the manipulability of the arm (an
// out-of-tree example potential, built only through the installed package).
//
//   w(q)    = det(D J_0(q)),  D = diag(I/L, I)   signed; |w| is Yoshikawa's measure for a square
//                                                J, the linear rows divided by a length L (m)
//   V(q)    = -(gain / 2) log(w^2 + eps^2)        a regularised log barrier on w = 0
//   Gamma0  = -dV/dq - kv q' = gain w grad(w) / (w^2 + eps^2) - kv q'
// grad(w) by central differences of the Jacobian (12 evaluations of the kinematics per cycle, on
// a workspace made in configure). Gamma0 is smooth in q, bounded by gain |grad w| / (2 eps), and
// largest near |w| = eps; with a full-rank 6-row task its null space is empty, so it acts where a
// strategy frees a degenerate direction (row_collapse, svd_collapse, task_priority's damped
// level): it then turns the arm towards larger |det J|, out of the singularity, for any 6R arm
// (no PUMA-specific directions). On the singular set itself (w = 0) the gradient term vanishes:
// a saddle the arm leaves once it is off it, unlike the paper's escapes (wrist_escape, ...),
// which use the direction the path needs.
// Frames and symbols: docs/notation.md.
#include <optional>

#include "opspace/math/robot_model.hpp"
#include "opspace/plugin/param_table.hpp"
#include "opspace/plugin/register.hpp"

namespace {

class Manipulability final : public opspace::NullSpacePotential {
 public:
  struct Config {
    double gain = 5.0, eps = 0.05, inv_l3 = 8.0, kv = 0.5;  // inv_l3 = 1 / L^3
  };
  // Each parameter once: its schema line and where its value goes (length_m through a setter).
  static const opspace::ParamTable<Config>& params() {
    static const auto t =
        opspace::ParamTable<Config>()
            .real("gain", 5.0, "N m", 0.0, 1e3, "Scale of the log-manipulability gradient",
                  &Config::gain)
            .real("epsilon", 0.05, "", 1e-6, 10.0,
                  "Regularisation eps of log(w^2 + eps^2); the torque is largest near |w| = eps",
                  &Config::eps)
            .real("length_m", 0.5, "m", 1e-3, 10.0,
                  "Characteristic length L: the linear rows of J_0 divided by L",
                  [](Config& c, double l) {
                    c.inv_l3 = 1.0 / (l * l * l);
                  })  // det(D J) = det(J) / L^3
            .real("kv", 0.5, "N m s/rad", 0.0, 1e3, "Joint damping of the null-space motion",
                  &Config::kv);
    return t;
  }
  static opspace::ParamSchema schema() { return params().schema(); }

  void configure(const opspace::Params& p, const opspace::Model& model) override {
    c_ = params().read(p);
    scratch_.emplace(model);  // the kinematics workspace: built here, reused every cycle
  }

  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override {
    constexpr double kStep = 1e-6;  // rad
    opspace::Data& d = *scratch_;
    const double w = measure(in.model, d, in.data.q);
    opspace::Vec6 grad;
    for (int i = 0; i < 6; ++i) {
      opspace::Vec6 q = in.data.q;
      q[i] += kStep;
      const double up = measure(in.model, d, q);
      q[i] -= 2.0 * kStep;
      const double down = measure(in.model, d, q);
      grad[i] = (up - down) / (2.0 * kStep);
    }
    gamma0 = c_.gain * w / (w * w + c_.eps * c_.eps) * grad - c_.kv * in.data.qd;
  }

 private:
  double measure(const opspace::Model& model, opspace::Data& d, const opspace::Vec6& q) const {
    opspace::computeForwardKinematics(model, d, q);
    opspace::computeJacobian(model, d);
    return d.J_0.determinant() * c_.inv_l3;
  }

  std::optional<opspace::Data> scratch_;
  Config c_;
};

}  // namespace

OPSPACE_REGISTER_POTENTIAL(Manipulability, "manipulability", "1.0.0",
                           "Null-space torque up the gradient of log(det(J)^2 + eps^2): turns "
                           "the arm out of any singularity where the strategy frees a direction")
