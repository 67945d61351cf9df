// singular_escape: a null-space escape for any 6R arm, from the SVD of the homogeneous task
// Jacobian J_h = H J_0 = U S V^T, H = diag(I/L, I) (svd_collapse's rows). Nothing of the PUMA.
//
// Lost directions. w_i = 1 - smoothstep(sigma_i; sigma_full, sigma_off) per singular value;
//   P_u = sum w_i u_i u_i^T (task), P_v = sum w_i v_i v_i^T (joints), activation s = max w_i.
// Both are spectral functions of J_h J_h^T and J_h^T J_h: the same for either sign of a singular
// vector and for any basis of a repeated singular value (a double zero at head + elbow lock).
//
// Need. n = H (F* + velocity_gain x_d'), path = H (x_d'' + velocity_gain x_d'); the lost need is
// P_u n, its size a = |P_u n| (rad/s^2) gates the drive (need_min .. need_full), and the path's
// |P_u path| latches it as the built-in escapes do (EscapeLatch: an arm at rest whose path needs
// nothing along the lost direction stays still).
//
// Scalar. With e = n / |n| held fixed in {0} for the cycle,
//   h(q) = sqrt(|J_h(q)^T e|^2 + smoothing^2),  |J_h^T e|^2 = sum_i sigma_i^2 (u_i . e)^2,
// how fast the arm can move along the motion it needs. No singular vector appears in h. It
// rises both when the null motion turns the lost direction away from e (type 2, wrist: with
// phi the angle of e from it, sigma_b^2 sin^2 phi) and when it lifts the small singular value
// (type 1, elbow: sigma_s^2). (e is the whole need, not its lost part P_u n / a: that part has
// J_h^T e = 0 at the singularity, a minimum of h in every direction, so no gradient at all.)
// The root keeps |grad h| of order one near the singular set (the gradient of sigma^2 vanishes
// there linearly). grad h is analytic: d J_0 / d q_k of a revolute chain from J_0's own
// columns (jacobianDerivative).
//
// Drive. D = kp g / max(|g|, gradient_band) + tie_bias P_v r / |P_v r|, g = P_v grad h,
// r_i = (q_mid,i - q_i) / half-range_i: kp along the gradient's direction (its ascent paths),
// linear in it near the tie, so that a need mostly met by the kept rows (a small angle between
// e and the kept directions, hence a small |g|) still gets the full drive.
// At an exact singularity h is even along the null motion by symmetry and grad h = 0 (the
// wrist at q5 = 0 with the need along x4, the elbow stretch): the bias, the gradient of a
// posture term toward the joint-range centres scaled to tie_bias, breaks the tie
// deterministically. It shifts the unstable equilibrium of h a little off the singular set
// (where kp |g| / gradient_band = tie_bias), so the singular state itself is never one.
//
// Type 1 against type 2 (Khatib's types, the paper's Section 4: the elbow lock is type 1, the
// wrist lock type 2). The task acceleration of a unit null motion d = D / |D| is
//   c = d/dt (J_h(q + t d) d) = H sum_k d_k (d J_0 / d q_k) d,
// quadratic in d, so both senses of d move the task the same way along the lost need at second
// order: kappa = c . P_u n / a. Type 2 (the null motion turns the lost direction: the wrist lock,
// an exact self-motion, c = 0): either sense escapes. Type 1 (the null motion moves the task along
// the lost direction: the elbow stretch moves the wrist centre inward whichever way it bends): only
// a need with kappa > 0 can be met; a need the other way (outward at the stretch, toward z0 at
// the head lock: past a workspace boundary) gets gate = smoothstep(kappa'; -2 boundary_tol,
// -boundary_tol) = 0. kappa' = kappa (1 - sigma_min / sigma_off)+: off the singular set the
// first-order motion sigma u goes both ways, and a type-2 null motion picks up a kappa growing
// with sigma (measured on the PUMA, unit null motion, L = 0.5 m: |kappa'| <= 0.027 over the
// wrist region, 0.072 at the head lock, 0.26 at the stretch; the default boundary_tol 0.025
// separates them, a threshold calibrated on that arm, not derived).
//
// Sense hold. While latched, D is flipped if it points against the last cycle's drive (as the
// paper's escapes hold their sense until released): near the tie the gradient changes sign
// across it, and noise and stiction there made the realistic head and elbow escapes chatter
// about the lock without the hold.
//
// Torque. Gamma0 = s (w gate D_f - kv P_v q'), w = need weight x path hold, D_f = D sized to at
// least friction_factor x the model's Coulomb friction along d (linear below |D| =
// max(tie_bias, kp / 10), so continuous through D = 0), scaled down to the joints' torque
// limits. The strategy projects it (N^T Gamma0); P_v keeps it in the lost joint directions.
#pragma once

#include <Eigen/SVD>

#include "opspace/plugin/potential.hpp"
#include "opspace/plugin/potential_util.hpp"

namespace opspace::potentials {

/// d J_0 / d q_k of the control point's geometric Jacobian (columns [z_i x (p - p_i); z_i]), from
/// J_0 alone: column i is [z_k x Jv_i; z_k x z_i] for k <= i and [z_i x Jv_k; 0] for k > i.
void jacobianDerivative(const Mat6& J, int k, Mat6& dJ);

/// The weighted lost subspaces of an SVD (see the file comment).
struct LostSubspace {
  Mat6 Pu = Mat6::Zero(), Pv = Mat6::Zero();
  double activation = 0.0;
  double sigma_min = 0.0;
};
void lostSubspace(const Vec6& sigma, const Mat6& U, const Mat6& V, double sigma_full,
                  double sigma_off, LostSubspace& out);

/// h = sqrt(|H J^T e|^2 + eps^2) (H: diag(I/L, I) as a 6x6) and its gradient in q.
double alignment(const Mat6& J, const Mat6& H, const Vec6& e, double eps);
Vec6 alignmentGradient(const Mat6& J, const Mat6& H, const Vec6& e, double eps);
/// c = H sum_k d_k (d J / d q_k) d: the task acceleration (homogeneous) of the joint speed d.
Vec6 nullAcceleration(const Mat6& J, const Mat6& H, const Vec6& d);

class SingularEscape final : public NullSpacePotential {
 public:
  struct Config {
    double length_m = 0.5;
    double sigma_full = 0.04, sigma_off = 0.06;
    EscapeConfig latch;  ///< need_min, need_full, velocity_gain (the shared latch's fields).
    double kp = 5.0, gradient_band = 0.1, kv = 2.0, smoothing = 0.01, tie_bias = 0.5;
    double friction_factor = 2.0, boundary_tol = 0.025;
  };
  static const ParamTable<Config>& params();
  static ParamSchema schema() { return params().schema(); }

  void configure(const Params& p, const Model& model) override;
  void reset() override {
    latch_ = EscapeLatch{};
    sense_.setZero();
  }
  void compute(const PotentialInput& in, Vec6& gamma0) override;
  /// compute() from a given SVD of H J_0 (any signs, any basis of a repeated value): for tests.
  void computeFrom(const PotentialInput& in, const Vec6& sigma, const Mat6& U, const Mat6& V,
                   Vec6& gamma0);

 private:
  Vec6 drive(const PotentialInput& in, const Vec6& e, const Vec6& e_lost);
  Vec6 sized(const Model& model, const Vec6& D) const;

  Config c_;
  Mat6 H_ = Mat6::Identity();
  Vec6 q_mid_ = Vec6::Zero(), half_range_ = Vec6::Ones();
  Eigen::JacobiSVD<Mat6> svd_;
  LostSubspace lost_;
  EscapeLatch latch_;
  Vec6 sense_ = Vec6::Zero();  ///< Unit drive of the last cycle: the held sense (0: none yet).
};

}  // namespace opspace::potentials
