#include "robot_keys.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace opspace::robot_keys {

namespace {

constexpr double kDeg = M_PI / 180.0;
using namespace description_limits;

}  // namespace

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void readRange(const YamlNode& range, JointDescription& j) {
  const auto r = range.asDoubles(2);
  if (!(r[0] < r[1])) range.fail("[min, max] with min < max", range.describe());
  j.q_min_rad = r[0] * kDeg;
  j.q_max_rad = r[1] * kDeg;
}

void readTorqueLimit(const YamlNode& tau, JointDescription& j) {
  j.torque_limit_Nm = tau.asDouble();
  if (!(j.torque_limit_Nm > 0.0)) tau.fail("a number > 0", tau.describe());
  if (j.torque_limit_Nm < kMinTorqueLimit_Nm || j.torque_limit_Nm > kMaxTorqueLimit_Nm)
    tau.fail("a torque limit in [" + number(kMinTorqueLimit_Nm) + ", " +
                 number(kMaxTorqueLimit_Nm) + "] Nm",
             tau.describe());
}

void readMotor(const YamlNode& motor, JointDescription& j) {
  motor.requireOnlyKeys({"inertia_kgm2", "gear_ratio"});
  j.motor_inertia_kgm2 = motor.at("inertia_kgm2").asDoubleIn(0.0, 1e3);
  const YamlNode g = motor.at("gear_ratio");
  j.gear_ratio = g.asDoubleIn(-kMaxGearRatio, kMaxGearRatio);
  if (!(std::abs(j.gear_ratio) >= kMinGearRatio))
    g.fail("a gear ratio of magnitude " + number(kMinGearRatio) + " to " + number(kMaxGearRatio) +
               " (either sign)",
           g.describe());
}

void readFriction(const YamlNode& f, JointDescription& j) {
  f.requireOnlyKeys({"viscous_Nms_per_rad", "coulomb_pos_Nm", "coulomb_neg_Nm"});
  j.viscous_Nms_per_rad = f.at("viscous_Nms_per_rad").asDoubleIn(0.0, 1e6);
  j.coulomb_pos_Nm = f.at("coulomb_pos_Nm").asDoubleIn(0.0, 1e6);
  j.coulomb_neg_Nm = f.at("coulomb_neg_Nm").asDoubleIn(0.0, 1e6);
}

void readCommon(const YamlNode& root, RobotDescription& d) {
  if (root.has("gravity_mps2"))
    d.gravity_mps2 = root.at("gravity_mps2").asVec3In(-kMaxGravity_mps2, kMaxGravity_mps2);
  if (root.has("reflected_motor_inertia"))
    d.reflected_motor_inertia = root.at("reflected_motor_inertia").asBool();
  if (root.has("poses_deg")) {
    const YamlNode poses = root.at("poses_deg");
    if (!poses.isMap()) poses.fail("a map of pose name to 6 angles", poses.describe());
    for (const auto& name : poses.keys()) {
      for (const auto& p : d.poses)
        if (p.name == name) poses.at(name).failMessage("duplicate pose name");
      d.poses.push_back({name, poses.at(name).asVec6() * kDeg});
    }
  }
  if (root.has("visual")) {  // drawing-only sizes (VisualDescription)
    const YamlNode visual = root.at("visual");
    visual.requireOnlyKeys({"pedestal_height_m"});
    if (visual.has("pedestal_height_m"))
      d.visual.pedestal_height_m = visual.at("pedestal_height_m").asDoubleIn(0.0, 100.0);
  }
}

}  // namespace opspace::robot_keys
