// Maths shared by the null-space potentials (plugins wrist_escape, head_escape, elbow_escape,
// posture, joint_limits): smooth activations and the escape drives of paper Section 7.
// Pure functions of their arguments: no allocation, no state.
#pragma once

#include <string>

#include "opspace/plugin/parameters.hpp"
#include "opspace/types.hpp"

namespace opspace {

/// C1 smoothstep: 0 for x <= e0, 1 for x >= e1, t^2 (3 - 2 t) with t = (x - e0) / (e1 - e0).
/// Needs e0 < e1.
double smoothStep(double x, double e0, double e1);

/// Where an escape potential reads "how singular": kMeasure = its own ramp on the eq. 6 measure,
/// kWeight = the strategy's SingularitySet weight, kMax = the larger of the two.
enum class ActivationSource { kMeasure, kWeight, kMax };
/// "measure", "weight", "max"; throws ConfigError otherwise.
ActivationSource activationSourceFromString(const std::string& name);
/// Singular activation in [0, 1]; measure_weight = singularityWeight(|m|; full, off).
double singularActivation(ActivationSource source, double strategy_weight, double measure_weight);

/// Drive of a type-2 escape (paper Section 7.2, Fig. 4), dimensionless, |drive| <= 1 + |beta|.
/// d: degenerate axis in {0}; d_q = dd/dq_j (the axis turns about z_j: d_q = z_j x d);
/// need: the motion the task needs (in {0}). With a = need.d, b = need.d_q, the potential
/// V = a^2 / 2 (need along the degenerate axis) has dV/dq_j = a b, and
///   drive = sigma_n * a (beta a - b) / (a^2 + b^2),  sigma_n = smoothStep(|a|, need_min, need_full)
/// = sigma_n cos(phi) (beta cos(phi) - sin(phi)), phi the angle of need in the (d, d_q) plane:
/// gradient descent on V (stable where need is orthogonal to d) plus the tie-break beta cos^2 phi,
/// which turns q_j in the sign of beta when need lies exactly along d (there -grad V = 0). Cost:
/// for 0 < phi < atan(beta) (beta > 0) it turns the long way round; the unstable rest point moves
/// from phi = 0 to phi = atan(beta). Zero unless |a| > need_min (> 0).
double typeTwoEscapeDrive(const Vec3& need, const Vec3& d, const Vec3& d_q, double need_min,
                          double need_full, double beta);

/// Drive of the type-1 (elbow) escape (paper Section 7.1), dimensionless. s = q3 - atan2(d4, a3)
/// is the elbow bend; the wrist-centre distance rho from the base origin obeys
///   rho^2 = a2^2 + a3^2 + d4^2 + 2 a2 (a3 C3 + d4 S3) + (d2 + d3)^2,
///   d rho / d q3 = a2 (d4 C3 - a3 S3) / rho = -a2 R sin(s) / rho,  R = sqrt(a3^2 + d4^2),
/// so rho is largest stretched (s = 0) and smallest folded (s = pi). With nu in [-1, 1] the
/// requested radial sense (sign of need.p_hat, ramped in by smoothStep(|.|, need_min, need_full)):
///   drive = -nu sin(s) + beta max(-nu cos(s), 0)
/// -nu sin(s) is the gradient of nu rho (up to a positive factor); the tie-break bends the elbow
/// in the sign of beta when the gradient is zero and the request leaves the extremum (inward at
/// the stretch, outward at the fold), where either bend moves rho the requested way (2nd order).
double elbowEscapeDrive(double nu, double sin_s, double cos_s, double beta);

/// Signed, ramped radial request nu = sign(x) smoothStep(|x|, need_min, need_full) in [-1, 1].
double rampedSign(double x, double need_min, double need_full);

/// Joint-limit barrier profile of the penetration s = depth into the band / band width:
/// 0 (s <= 0), s^2 (0 < s <= 1, inside the band), 2 s - 1 (s > 1, past the limit). C1.
double jointLimitProfile(double s);

/// The parameters every escape potential shares (schema defaults differ per potential).
struct EscapeSchemaDefaults {
  const char* measure_unit;   ///< Unit of the eq. 6 measure ("m" or "").
  const char* measure_text;   ///< Its formula, for the descriptions.
  double measure_full, measure_off;
  const char* need_unit;      ///< "rad/s^2" or "m/s^2".
  double need_min, need_full;
  double kp, kv;              ///< N m, N m s/rad.
  const char* direction_key;  ///< "turn_direction" or "bend_direction" (int in [-1, 1]).
  long direction_default;
  const char* direction_text;
};

/// Adds: activation, measure_full, measure_off, need_min, need_full, velocity_gain, kp, kv,
/// <direction_key>, tie_break_deg.
void addEscapeParams(ParamSchema& schema, const EscapeSchemaDefaults& defaults);

/// The shared escape parameters, resolved. beta = direction * tan(tie_break_deg).
struct EscapeConfig {
  ActivationSource source = ActivationSource::kMax;
  double measure_full = 0.0, measure_off = 0.0;
  double need_min = 0.0, need_full = 0.0;
  double velocity_gain = 0.0;  ///< 1/s: need = F*_part + velocity_gain * desired twist part.
  double kp = 0.0, kv = 0.0;
  long direction = 0;
  double tie_break = 0.0;      ///< tan(tie_break_deg) >= 0.
};

/// Reads them and checks the pairs (measure_full < measure_off, need_min < need_full); throws
/// ConfigError naming `plugin` and the keys.
EscapeConfig escapeConfigFromParams(const Params& params, const EscapeSchemaDefaults& defaults,
                                    const std::string& plugin);

/// The torque of a type-2 escape on its joint (wrist_escape on joint 4, head_escape on joint 1):
///   sigma_s (kp drive(need; d, d_q) - kv q'),
/// sigma_s = singularActivation(source, strategy_weight, smoothstep on |measure|), drive =
/// typeTwoEscapeDrive with beta = direction * tie_break. d: degenerate direction, d_q = dd/dq of
/// the joint (unit vectors in {0}); need: the needed motion (F* part + velocity_gain x_d').
double typeTwoEscapeTorque(const EscapeConfig& c, double measure, double strategy_weight,
                           const Vec3& need, const Vec3& d, const Vec3& d_q, double qd);

}  // namespace opspace
