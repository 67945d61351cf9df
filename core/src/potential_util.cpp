#include "opspace/potential_util.hpp"

#include <algorithm>
#include <cmath>

#include "opspace/error.hpp"
#include "opspace/singularity_detector.hpp"

namespace opspace {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}  // namespace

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
    case ActivationSource::kMeasure: return measure_weight;
    case ActivationSource::kWeight: return w;
    case ActivationSource::kMax: break;
  }
  return std::max(w, measure_weight);
}

double typeTwoEscapeDrive(const Vec3& need, const Vec3& d, const Vec3& d_q, double need_min,
                          double need_full, double beta) {
  const double a = need.dot(d);
  const double sigma = smoothStep(std::abs(a), need_min, need_full);
  if (sigma == 0.0) return 0.0;  // |a| > need_min > 0 below: no division by zero
  const double b = need.dot(d_q);
  return sigma * a * (beta * a - b) / (a * a + b * b);
}

double typeTwoEscapeTorque(const EscapeConfig& c, double measure, double strategy_weight,
                           const Vec3& need, const Vec3& d, const Vec3& d_q, double qd) {
  const double measure_w =
      singularityWeight(measure, SingularityThresholds{c.measure_full, c.measure_off});
  const double sigma = singularActivation(c.source, strategy_weight, measure_w);
  if (sigma == 0.0) return 0.0;
  const double beta = static_cast<double>(c.direction) * c.tie_break;
  return sigma * (c.kp * typeTwoEscapeDrive(need, d, d_q, c.need_min, c.need_full, beta) - c.kv * qd);
}

double elbowEscapeDrive(double nu, double sin_s, double cos_s, double beta) {
  return -nu * sin_s + beta * std::max(-nu * cos_s, 0.0);
}

double rampedSign(double x, double need_min, double need_full) {
  const double m = smoothStep(std::abs(x), need_min, need_full);
  return x < 0.0 ? -m : m;
}

double jointLimitProfile(double s) {
  if (s <= 0.0) return 0.0;
  return s <= 1.0 ? s * s : 2.0 * s - 1.0;
}

void addEscapeParams(ParamSchema& s, const EscapeSchemaDefaults& d) {
  const std::string m = d.measure_text;
  s.addChoice("activation", "max", {"measure", "weight", "max"},
              "Singular activation: measure = own smoothstep on |" + m +
                  "| (1 below measure_full, 0 above measure_off); weight = the strategy's "
                  "SingularitySet weight; max = the larger");
  s.addDouble("measure_full", d.measure_full, d.measure_unit, 0.0, 1.0,
              "Fully active below this |" + m + "|");
  s.addDouble("measure_off", d.measure_off, d.measure_unit, 0.0, 1.0,
              "Inactive above this |" + m + "|");
  s.addDouble("need_min", d.need_min, d.need_unit, 1e-9, 1e6,
              "Needed motion along the degenerate direction below which the drive is zero");
  s.addDouble("need_full", d.need_full, d.need_unit, 1e-9, 1e6,
              "Needed motion along the degenerate direction from which the drive is full");
  s.addDouble("velocity_gain", 10.0, "1/s", 0.0, 1e4,
              "need = F* part + velocity_gain * desired velocity part (in {0})");
  s.addDouble("kp", d.kp, "N m", 0.0, 1e4, "Drive gain: joint torque at |drive| = 1");
  s.addDouble("kv", d.kv, "N m s/rad", 0.0, 1e4, "Joint damping while singular");
  s.addInt(d.direction_key, d.direction_default, -1, 1, d.direction_text);
  s.addDouble("tie_break_deg", 10.0, "deg", 0.0, 45.0,
              "Tie-break beta = direction * tan(tie_break_deg): drive when the need lies exactly "
              "along the degenerate direction");
}

EscapeConfig escapeConfigFromParams(const Params& p, const EscapeSchemaDefaults& d,
                                    const std::string& plugin) {
  EscapeConfig c;
  c.source = activationSourceFromString(p.getString("activation"));
  c.measure_full = p.getDouble("measure_full");
  c.measure_off = p.getDouble("measure_off");
  c.need_min = p.getDouble("need_min");
  c.need_full = p.getDouble("need_full");
  c.velocity_gain = p.getDouble("velocity_gain");
  c.kp = p.getDouble("kp");
  c.kv = p.getDouble("kv");
  c.direction = p.getInt(d.direction_key);
  c.tie_break = std::tan(p.getDouble("tie_break_deg") * kDegToRad);
  if (!(c.measure_full < c.measure_off))
    throw ConfigError("plugin '" + plugin + "': need measure_full < measure_off, got " +
                      std::to_string(c.measure_full) + " and " + std::to_string(c.measure_off));
  if (!(c.need_min < c.need_full))
    throw ConfigError("plugin '" + plugin + "': need need_min < need_full, got " +
                      std::to_string(c.need_min) + " and " + std::to_string(c.need_full));
  return c;
}

}  // namespace opspace
