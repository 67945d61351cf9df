#include "opspace/math/robot_description.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include <Eigen/Eigenvalues>

#include "opspace/math/error.hpp"

namespace opspace {

namespace {

constexpr double kDeg = M_PI / 180.0;
using namespace description_limits;

std::string where(const RobotDescription& d, const std::string& key) {
  return (d.file.empty() ? std::string("robot description") : d.file) + ": key '" + key + "'";
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

const Vec6& RobotDescription::pose(const std::string& pose_name) const {
  for (const auto& p : poses)
    if (p.name == pose_name) return p.q_rad;
  std::string known;
  for (const auto& p : poses) known += (known.empty() ? "" : ", ") + p.name;
  throw ConfigError(where(*this, "poses_deg." + pose_name) +
                    ": unknown pose, expected one of: " + known);
}

Vec6 RobotDescription::torqueLimits() const {
  Vec6 t;
  for (int i = 0; i < kDof; ++i) t[i] = joints[static_cast<std::size_t>(i)].torque_limit_Nm;
  return t;
}

namespace {

std::string vec3Text(const Vec3& v) {
  return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
}

std::string inertiaText(const Mat3& I) {
  // As written in the file: Ixx Iyy Izz Ixy Iyz Ixz.
  return "[" + num(I(0, 0)) + ", " + num(I(1, 1)) + ", " + num(I(2, 2)) + ", " + num(I(0, 1)) +
         ", " + num(I(1, 2)) + ", " + num(I(0, 2)) + "]";
}

/// A generic joint placement: finite, a rotation (orthonormal to 1e-9, det +1), within reach.
void checkOrigin(const Iso3& t, const std::string& key, const CheckFailure& fail) {
  using description_limits::kMaxLength_m;
  const Mat3 R = t.linear();
  if (!t.matrix().allFinite() || !(t.translation().cwiseAbs().maxCoeff() <= kMaxLength_m))
    fail(key, "expected a finite offset within " + num(kMaxLength_m) + " m, got " +
                  vec3Text(t.translation()));
  const double err = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(err <= 1e-9) || !(R.determinant() > 0.0))
    fail(key, "expected a rotation (orthonormal, det +1), got orthonormality error " + num(err) +
                  ", det " + num(R.determinant()));
}

}  // namespace

void checkRobotDescription(const RobotDescription& d, const CheckFailure& fail) {
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    const LinkDescription& l = d.links[i];
    const std::string key = "links[" + std::to_string(i) + "]";
    // The bounds of the YAML loader, here too for descriptions read from URDF or built in code:
    // a centre of mass at 1e308 m is finite but overflows A(q) (fuzz_urdf).
    if (!(l.mass_kg >= 0.0 && l.mass_kg <= kMaxMass_kg))
      fail(key + ".mass_kg",
           "expected a mass in [0, " + num(kMaxMass_kg) + "] kg, got " + num(l.mass_kg));
    // allFinite first: Eigen's maxCoeff may pass over a NaN.
    if (!l.com_m.allFinite() || !(l.com_m.cwiseAbs().maxCoeff() <= kMaxLength_m))
      fail(key + ".com_m",
           "expected finite numbers within " + num(kMaxLength_m) + " m, got " + vec3Text(l.com_m));
    const Mat3& I = l.inertia_com_kgm2;
    if (!I.allFinite() || !(I.cwiseAbs().maxCoeff() <= kMaxInertia_kgm2) ||
        (I - I.transpose()).norm() > 1e-12 * (1.0 + I.norm()))
      fail(key + ".inertia_kgm2", "expected a finite symmetric inertia, entries within " +
                                      num(kMaxInertia_kgm2) + " kg m^2, got " + inertiaText(I));
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues();
    const double tol = 1e-12 * (1.0 + ev.cwiseAbs().maxCoeff());
    if (ev.minCoeff() < -tol)
      fail(key + ".inertia_kgm2",
           "expected a positive semi-definite inertia, got principal moment " + num(ev.minCoeff()) +
               " (non-physical)");
    // Principal moments of a physical body satisfy the triangle inequality I1 + I2 >= I3.
    if (ev[0] + ev[1] < ev[2] - tol)
      fail(key + ".inertia_kgm2",
           "expected principal moments with I1 + I2 >= I3 (triangle inequality), got " +
               num(ev[0]) + " + " + num(ev[1]) + " < " + num(ev[2]) + " (non-physical)");
  }
  for (std::size_t i = 0; i < d.joints.size(); ++i) {
    const JointDescription& j = d.joints[i];
    const std::string key = "joints[" + std::to_string(i) + "]";
    if (!(j.torque_limit_Nm >= kMinTorqueLimit_Nm && j.torque_limit_Nm <= kMaxTorqueLimit_Nm))
      fail(key + ".torque_limit_Nm", "expected a torque limit in [" + num(kMinTorqueLimit_Nm) +
                                         ", " + num(kMaxTorqueLimit_Nm) + "] Nm, got " +
                                         num(j.torque_limit_Nm));
    if (!(j.q_min_rad < j.q_max_rad) || !std::isfinite(j.q_min_rad) || !std::isfinite(j.q_max_rad))
      fail(key + ".range_deg", "expected [min, max] with min < max, got [" +
                                   num(j.q_min_rad / kDeg) + ", " + num(j.q_max_rad / kDeg) + "]");
    if (!(std::abs(j.gear_ratio) >= kMinGearRatio) || !(std::abs(j.gear_ratio) <= kMaxGearRatio) ||
        !(j.motor_inertia_kgm2 >= 0.0) || !std::isfinite(j.motor_inertia_kgm2))
      fail(key + ".motor", "expected a gear ratio of magnitude " + num(kMinGearRatio) + " to " +
                               num(kMaxGearRatio) + " and an inertia >= 0, got gear ratio " +
                               num(j.gear_ratio) + ", inertia " + num(j.motor_inertia_kgm2));
    if (!std::isfinite(j.alpha_rad) || !(std::abs(j.a_m) <= description_limits::kMaxLength_m) ||
        !(std::abs(j.d_m) <= description_limits::kMaxLength_m))
      fail(key, "expected finite alpha_deg, and a_m and d_m within " +
                    num(description_limits::kMaxLength_m) + " m, got " + num(j.alpha_rad / kDeg) +
                    ", " + num(j.a_m) + ", " + num(j.d_m));
    if (j.origin) checkOrigin(*j.origin, key + ".origin", fail);
  }
  if (!d.gravity_mps2.allFinite() || !(d.gravity_mps2.cwiseAbs().maxCoeff() <= kMaxGravity_mps2))
    fail("gravity_mps2", "expected finite numbers within " + num(kMaxGravity_mps2) +
                             " m/s^2, got " + vec3Text(d.gravity_mps2));
}

Iso3 JointDescription::placementAtZero() const {
  if (origin) return *origin;
  Iso3 t = Iso3::Identity();
  t.linear() = Eigen::AngleAxisd(alpha_rad, Vec3::UnitX()).toRotationMatrix();
  t.translation() = Vec3(a_m, -std::sin(alpha_rad) * d_m, std::cos(alpha_rad) * d_m);
  return t;
}

void validateRobotDescription(const RobotDescription& d) {
  checkRobotDescription(d, [&](const std::string& key, const std::string& message) {
    throw ConfigError(where(d, key) + ": " + message);
  });
}

}  // namespace opspace
