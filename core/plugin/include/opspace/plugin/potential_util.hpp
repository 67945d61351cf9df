// Maths shared by the null-space potentials (plugins wrist_escape, head_escape, elbow_escape,
// posture, joint_limits): smooth activations and the escape drives of paper Section 7.
// No allocation; the only state is the EscapeLatch an escape potential owns.
#pragma once

#include <string>

#include "opspace/math/robot_model.hpp"
#include "opspace/math/types.hpp"
#include "opspace/plugin/param_table.hpp"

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

/// Joint-limit barrier profile of the penetration s = depth into the band / band width:
/// 0 (s <= 0), s^2 (0 < s <= 1, inside the band), 2 s - 1 (s > 1, past the limit). C1.
double jointLimitProfile(double s);

/// The shared escape parameters, resolved.
struct EscapeConfig {
  ActivationSource source = ActivationSource::kMax;
  double measure_full = 0.0, measure_off = 0.0;
  double need_min = 0.0, need_full = 0.0;
  double velocity_gain = 0.0;  ///< 1/s: need = F*_part + velocity_gain * desired twist part.
  double kp = 0.0, kv = 0.0;
  double friction_factor = 0.0;  ///< Magnitude >= this x the friction along the null motion.
  long direction = 0;
  double tie_band = 0.0;  ///< tie_break_deg in rad: below it the configured sense is taken.
};

/// The schema defaults of the shared escape parameters, which differ per potential.
struct EscapeDefaults {
  std::string plugin;        ///< The potential's name, for the messages of the checks.
  std::string measure_unit;  ///< Unit of the eq. 6 measure ("m" or "").
  std::string measure_text;  ///< Its formula, for the descriptions.
  double measure_full = 0.0, measure_off = 0.0;
  std::string need_unit;  ///< "rad/s^2" or "m/s^2".
  double need_min = 0.0, need_full = 0.0;
  double kp = 0.0, kv = 0.0;  ///< N m, N m s/rad.
  std::string direction_key;  ///< "turn_direction" or "bend_direction" (int in [-1, 1]).
  long direction = 0;
  std::string direction_text;
  double tie_break_deg = 0.0;  ///< Default of the tie band.
};

/// The escape potentials' table: activation, measure_full, measure_off, need_min, need_full,
/// velocity_gain, kp, kv, friction_factor, <direction_key>, tie_break_deg (read in rad), and the
/// checks measure_full < measure_off, need_min < need_full (ConfigError naming the plugin).
ParamTable<EscapeConfig> escapeParams(const EscapeDefaults& defaults);

/// An escape's state between cycles (reset() of the potential clears it).
/// Latched when the singular activation sigma_s > 0 and the path needs the lost direction
/// (|path . d| > need_min); held until sigma_s or sigma_n = smoothStep(|need . d|, need_min,
/// need_full) is 0, i.e. until the region is left or the need along d is gone.
struct EscapeLatch {
  double sign = 0.0;       ///< Turn sense of the driven joint: +-1 while latched, 0 otherwise.
  double hold = 0.0;       ///< Largest smoothStep(|path . d|, need_min, need_full) since the latch.
  double magnitude = 0.0;  ///< M (N m), sized at the latch (escapeMagnitude).
  double kv = 0.0;         ///< kv M / kp: the same speed request kp / kv at the larger force.
};

/// One cycle of the latch: returns the drive weight w = sigma_n * hold in [0, 1] (0 when not
/// latched); `latched_now` is set on the cycle it latches (the caller then sets sign and
/// magnitude, or clears the latch when it has no sense to take). `feasible`: false when the need
/// points where no null-space motion can go (then nothing latches and a latch is released).
double updateEscapeLatch(const EscapeConfig& c, EscapeLatch& latch, double sigma_s, double need_d,
                         double path_d, bool feasible, bool& latched_now);

/// The escape torque on its joint: sigma_s (w sign M - kv_w q'), kv_w = kv + w (kv_M - kv).
/// Continuous in time: w ramps from 0 at the latch and is 0 when the latch is released.
double escapeTorque(const EscapeConfig& c, const EscapeLatch& latch, double sigma_s, double w,
                    double qd);

/// Coulomb friction of the controller's model along the null-space motion of a lock, per unit
/// speed of `joint` moving in sense `sign`: with u the null vector of (I - e e^T) J_0 (e the
/// degenerate direction, 6-vector [v; w] in {0}), scaled to u_joint = 1,
///   F = sum_i |u_i| c_i(sense of sign u_i),  c_i the model's Coulomb level in that sense.
/// A torque tau on `joint`, projected by N^T, does work tau per unit of that motion (J u = 0 up
/// to e, and u^T J^T = 0 on the kept rows), so it moves the arm only if tau > F. At the wrist
/// lock u = e4 - e6: F = c4 + c6. Returns 0 when |u_joint| < 1e-6 |u| (the joint takes no part).
double nullMotionFriction(const Model& model, const Data& data, const Vec6& degenerate, int joint,
                          double sign);

/// M = min(max(kp, friction_factor F), torque limit of `joint`) (docs in escapeParams).
double escapeMagnitude(const EscapeConfig& c, const Model& model, int joint, double friction);

/// Sets the latch's sign, magnitude and damping for a latch taken this cycle (sign 0: clears it).
void setEscapeLatch(const EscapeConfig& c, const Model& model, const Data& data,
                    const Vec6& degenerate, int joint, double sign, EscapeLatch& latch);

/// The senses in which a lock can be left along its lost direction (paper Section 7.2; one
/// definition for the escapes and the host's `unreachable_mm`). Head lock is an inner boundary:
/// the wrist centre is at (head_m, d2 + d3, z) in {1}, never nearer than |d2 + d3| to z0, so
/// only a motion along sign(d2 + d3) y1 (outward) can be met: returns that sign (0: no offset).
double headReachableSense(const Model& model);
/// Elbow lock along p_hat = p_04 / |p_04| (x_B at the lock): the wrist-centre distance from the
/// base origin is largest stretched and smallest folded (elbow_escape.cpp), so only inward at the
/// stretch, only outward at the fold: returns -sign(cos s), cos s = (a3 C3 + d4 S3) / R.
double elbowReachableSense(const Model& model, const Data& data);
/// The part of the wrist-centre velocity v (m/s, in {0}) along the lost direction of each lock
/// of `locks` (SingularityFlag bits; head and elbow, the wrist's is a rotation that both senses
/// leave) in its unreachable sense, summed: sum max(0, -sense v . d). data: forward kinematics.
double unreachableSpeed(const Model& model, const Data& data, const Vec3& v, unsigned locks);

/// A type-2 escape (wrist_escape on joint 4, head_escape on joint 1), one cycle.
/// d: degenerate axis in {0}; d_q = dd/dq of the joint (the axis turns about z_j: d_q = z_j x d);
/// need: the motion the task needs (F* part + velocity_gain x_d'); path: the path's part of it
/// (x_d'' + velocity_gain x_d'). With a = need.d, b = need.d_q, phi = atan(b / a) is the angle of
/// the need from d in the (d, d_q) plane and turning q_j by dq changes it by -dq; the latched
/// sense is the one that increases |phi|, -sign(a b), or `direction` when |phi| < tie band
/// (direction 0: none there). It is held until the latch is released (|phi| has then reached
/// 90 deg less the need ramp), so the drive is full at phi = 0 where the gradient of (need.d)^2
/// vanishes. `sense`: 0, or +-1 when only a need with sign(a) = sense can be met (head lock).
struct TypeTwoEscapeInput {
  double measure, strategy_weight;
  Vec3 need, path, d, d_q;
  Vec6 degenerate;  ///< [d; 0] for a translation, [0; d] for a rotation.
  int joint;
  double sense;
};
double typeTwoEscapeTorque(const EscapeConfig& c, EscapeLatch& latch, const Model& model,
                           const Data& data, const TypeTwoEscapeInput& in);

}  // namespace opspace
