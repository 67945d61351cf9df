#include "opspace/plugin/potential_util.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "opspace/math/error.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/singularity_detector.hpp"

namespace opspace {

double smoothStep(double x, double e0, double e1) {
  if (x <= e0) return 0.0;
  if (x >= e1) return 1.0;
  const double t = (x - e0) / (e1 - e0);
  return t * t * (3.0 - 2.0 * t);
}

ActivationSource activationSourceFromString(const std::string& name) {
  if (name == "measure") return ActivationSource::kMeasure;
  if (name == "weight") return ActivationSource::kWeight;
  if (name == "max") return ActivationSource::kMax;
  throw ConfigError("activation: expected one of measure, weight, max, got '" + name + "'");
}

double singularActivation(ActivationSource source, double strategy_weight, double measure_weight) {
  const double w = std::clamp(strategy_weight, 0.0, 1.0);
  switch (source) {
    case ActivationSource::kMeasure:
      return measure_weight;
    case ActivationSource::kWeight:
      return w;
    case ActivationSource::kMax:
      break;
  }
  return std::max(w, measure_weight);
}

double updateEscapeLatch(const EscapeConfig& c, EscapeLatch& l, double sigma_s, double need_d,
                         double path_d, bool feasible, bool& latched_now) {
  latched_now = false;
  const double sigma_n = feasible ? smoothStep(std::abs(need_d), c.need_min, c.need_full) : 0.0;
  if (sigma_s == 0.0 || sigma_n == 0.0) {
    l = EscapeLatch{};
    return 0.0;
  }
  const double path_w = smoothStep(std::abs(path_d), c.need_min, c.need_full);
  if (l.sign == 0.0) {
    if (path_w == 0.0) return 0.0;  // the path does not need the lost direction: stay still
    latched_now = true;
  }
  l.hold = std::max(l.hold, path_w);
  return sigma_n * l.hold;
}

double escapeTorque(const EscapeConfig& c, const EscapeLatch& l, double sigma_s, double w,
                    double qd) {
  if (sigma_s == 0.0) return 0.0;
  const double kv = l.sign == 0.0 ? c.kv : c.kv + w * (l.kv - c.kv);
  return sigma_s * (w * l.sign * l.magnitude - kv * qd);
}

double nullMotionFriction(const Model& model, const Data& data, const Vec6& e, int joint,
                          double sign) {
  const Mat6 jr = (Mat6::Identity() - e * e.transpose()) * data.J_0;
  const Eigen::JacobiSVD<Mat6> svd(jr, Eigen::ComputeFullV);
  const Vec6 u = svd.matrixV().col(5);
  if (!(std::abs(u[joint]) > 1e-6 * u.norm())) return 0.0;
  const Vec6 v = u / u[joint] * sign;  // joint speeds per unit speed of `joint` in `sign`
  double f = 0.0;
  for (int i = 0; i < kDof; ++i) {
    const JointDescription& j = model.description.joints[static_cast<std::size_t>(i)];
    f += std::abs(v[i]) * (v[i] >= 0.0 ? j.coulomb_pos_Nm : j.coulomb_neg_Nm);
  }
  return f;
}

double escapeMagnitude(const EscapeConfig& c, const Model& model, int joint, double friction) {
  return std::min(std::max(c.kp, c.friction_factor * friction), model.torque_limits[joint]);
}

void setEscapeLatch(const EscapeConfig& c, const Model& model, const Data& data, const Vec6& e,
                    int joint, double sign, EscapeLatch& l) {
  if (sign == 0.0) {
    l = EscapeLatch{};
    return;
  }
  l.sign = sign;
  l.magnitude = escapeMagnitude(c, model, joint, nullMotionFriction(model, data, e, joint, sign));
  l.kv = c.kp > 0.0 ? c.kv * l.magnitude / c.kp : c.kv;
}

double typeTwoEscapeTorque(const EscapeConfig& c, EscapeLatch& l, const Model& model,
                           const Data& data, const TypeTwoEscapeInput& in) {
  const double measure_w =
      singularityWeight(in.measure, SingularityThresholds{c.measure_full, c.measure_off});
  const double sigma_s = singularActivation(c.source, in.strategy_weight, measure_w);
  const double a = in.need.dot(in.d);
  const bool feasible = in.sense == 0.0 || a * in.sense > 0.0;
  bool latched_now = false;
  double w = updateEscapeLatch(c, l, sigma_s, a, in.path.dot(in.d), feasible, latched_now);
  if (latched_now) {
    const double b = in.need.dot(in.d_q);
    const double phi = std::atan(b / a);  // |a| > need_min > 0 once sigma_n > 0
    double sign = 0.0;
    if (std::abs(phi) >= c.tie_band)
      sign = a * b > 0.0 ? -1.0 : 1.0;
    else
      sign = static_cast<double>(c.direction);  // 0: no sense to take in the tie band
    setEscapeLatch(c, model, data, in.degenerate, in.joint, sign, l);
    if (sign == 0.0) w = 0.0;
  }
  return escapeTorque(c, l, sigma_s, w, data.qd[in.joint]);
}

double headReachableSense(const Model& model) {
  const PumaLengths l = pumaLengths(model);
  const double offset = l.d2 + l.d3;
  return offset > 0.0 ? 1.0 : (offset < 0.0 ? -1.0 : 0.0);
}

double elbowReachableSense(const Model& model, const Data& data) {
  const double q3 = data.q[2];
  const PumaLengths l = pumaLengths(model);
  const double cos_s = l.a3 * std::cos(q3) + l.d4 * std::sin(q3);  // R cos s
  return cos_s > 0.0 ? -1.0 : (cos_s < 0.0 ? 1.0 : 0.0);
}

double unreachableSpeed(const Model& model, const Data& data, const Vec3& v, unsigned locks) {
  double out = 0.0;
  if (locks & kHeadLock) {
    const double sense = headReachableSense(model);
    if (sense != 0.0) out += std::max(0.0, -sense * v.dot(data.T_0[1].linear().col(1)));
  }
  const Vec3 p = data.T_0[4].translation();
  if ((locks & kElbowLock) && p.norm() > 1e-9) {
    const double sense = elbowReachableSense(model, data);
    if (sense != 0.0) out += std::max(0.0, -sense * v.dot(p / p.norm()));
  }
  return out;
}

double jointLimitProfile(double s) {
  if (s <= 0.0) return 0.0;
  return s <= 1.0 ? s * s : 2.0 * s - 1.0;
}

namespace {

void checkLess(const std::string& plugin, const char* lo_key, double lo, const char* hi_key,
               double hi) {
  if (!(lo < hi))
    throw ConfigError("plugin '" + plugin + "': need " + lo_key + " < " + hi_key + ", got " +
                      std::to_string(lo) + " and " + std::to_string(hi));
}

}  // namespace

ParamTable<EscapeConfig> escapeParams(const EscapeDefaults& d) {
  using C = EscapeConfig;
  const std::string m = d.measure_text;
  const std::string plugin = d.plugin;
  ParamTable<C> t;
  t.choice<ActivationSource>(
       "activation", "max",
       {{"measure", ActivationSource::kMeasure},
        {"weight", ActivationSource::kWeight},
        {"max", ActivationSource::kMax}},
       "Singular activation: measure = own smoothstep on |" + m +
           "| (1 below measure_full, 0 above measure_off); weight = the strategy's "
           "SingularitySet weight; max = the larger",
       &C::source)
      .real("measure_full", d.measure_full, d.measure_unit, 0.0, 1.0,
            "Fully active below this |" + m + "|", &C::measure_full)
      .real("measure_off", d.measure_off, d.measure_unit, 0.0, 1.0,
            "Inactive above this |" + m + "|", &C::measure_off)
      .real("need_min", d.need_min, d.need_unit, 1e-9, 1e6,
            "Needed motion along the degenerate direction below which the drive is zero",
            &C::need_min)
      .real("need_full", d.need_full, d.need_unit, 1e-9, 1e6,
            "Needed motion along the degenerate direction from which the drive is full",
            &C::need_full)
      .real("velocity_gain", 10.0, "1/s", 0.0, 1e4,
            "need = F* part + velocity_gain * desired velocity part (in {0})", &C::velocity_gain)
      .real("kp", d.kp, "N m", 0.0, 1e4,
            "Drive: joint torque of a full escape, raised to friction_factor x the model's "
            "friction along the null-space motion when larger (capped at the torque limit)",
            &C::kp)
      .real("kv", d.kv, "N m s/rad", 0.0, 1e4,
            "Joint damping while singular (scaled with the drive: speed request kp / kv)", &C::kv)
      .real("friction_factor", 2.0, "", 0.0, 10.0,
            "Escape drive >= this x the Coulomb friction along the null-space motion: the "
            "plant's breakaway up to 1.5 x Coulomb over a model level up to 20 % low is "
            "1.5 / 0.8 = 1.9 x the model's level (0: kp alone)",
            &C::friction_factor)
      .integer(d.direction_key, d.direction, -1, 1, d.direction_text, &C::direction)
      .real("tie_break_deg", d.tie_break_deg, "deg", 0.0, 45.0,
            "Tie band: when the need is within this angle of the degenerate direction at the "
            "latch, the configured direction is taken",
            degToRad(&C::tie_band))
      .check([plugin](const C& c) {
        checkLess(plugin, "measure_full", c.measure_full, "measure_off", c.measure_off);
      })
      .check([plugin](const C& c) {
        checkLess(plugin, "need_min", c.need_min, "need_full", c.need_full);
      });
  return t;
}

}  // namespace opspace
