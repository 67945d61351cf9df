// Robot description files (YAML): the loader of a RobotDescription (opspace/math/
// robot_description.hpp) with its one-line errors at the line of the key.
#include "opspace/config/robot_file.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "opspace/config/yaml_node.hpp"
#include "opspace/math/error.hpp"

namespace opspace {

namespace {

constexpr double kDeg = M_PI / 180.0;
using namespace description_limits;

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

JointDescription readJoint(const YamlNode& n) {
  n.requireOnlyKeys(
      {"name", "alpha_deg", "a_m", "d_m", "range_deg", "torque_limit_Nm", "motor", "friction"});
  JointDescription j;
  j.name = n.at("name").asString();
  j.alpha_rad = n.at("alpha_deg").asDouble() * kDeg;
  j.a_m = n.at("a_m").asDoubleIn(-kMaxLength_m, kMaxLength_m);
  j.d_m = n.at("d_m").asDoubleIn(-kMaxLength_m, kMaxLength_m);
  const YamlNode range = n.at("range_deg");
  const auto r = range.asDoubles(2);
  if (!(r[0] < r[1])) range.fail("[min, max] with min < max", range.describe());
  j.q_min_rad = r[0] * kDeg;
  j.q_max_rad = r[1] * kDeg;
  const YamlNode tau = n.at("torque_limit_Nm");
  j.torque_limit_Nm = tau.asDouble();
  if (!(j.torque_limit_Nm > 0.0)) tau.fail("a number > 0", tau.describe());
  if (j.torque_limit_Nm < kMinTorqueLimit_Nm || j.torque_limit_Nm > kMaxTorqueLimit_Nm)
    tau.fail(
        "a torque limit in [" + num(kMinTorqueLimit_Nm) + ", " + num(kMaxTorqueLimit_Nm) + "] Nm",
        tau.describe());
  const YamlNode motor = n.at("motor");
  motor.requireOnlyKeys({"inertia_kgm2", "gear_ratio"});
  j.motor_inertia_kgm2 = motor.at("inertia_kgm2").asDoubleIn(0.0, 1e3);
  const YamlNode g = motor.at("gear_ratio");
  j.gear_ratio = g.asDoubleIn(-kMaxGearRatio, kMaxGearRatio);
  if (!(std::abs(j.gear_ratio) >= kMinGearRatio))
    g.fail("a gear ratio of magnitude " + num(kMinGearRatio) + " to " + num(kMaxGearRatio) +
               " (either sign)",
           g.describe());
  const YamlNode f = n.at("friction");
  f.requireOnlyKeys({"viscous_Nms_per_rad", "coulomb_pos_Nm", "coulomb_neg_Nm"});
  j.viscous_Nms_per_rad = f.at("viscous_Nms_per_rad").asDoubleIn(0.0, 1e6);
  j.coulomb_pos_Nm = f.at("coulomb_pos_Nm").asDoubleIn(0.0, 1e6);
  j.coulomb_neg_Nm = f.at("coulomb_neg_Nm").asDoubleIn(0.0, 1e6);
  return j;
}

LinkDescription readLink(const YamlNode& n) {
  n.requireOnlyKeys({"name", "mass_kg", "com_m", "inertia_kgm2"});
  LinkDescription l;
  l.name = n.at("name").asString();
  const YamlNode m = n.at("mass_kg");
  l.mass_kg = m.asDouble();
  if (l.mass_kg < 0.0) m.fail("a mass >= 0", m.describe());
  if (l.mass_kg > kMaxMass_kg) m.fail("a mass <= " + num(kMaxMass_kg), m.describe());
  l.com_m = n.at("com_m").asVec3In(-kMaxLength_m, kMaxLength_m);
  const YamlNode in = n.at("inertia_kgm2");
  std::vector<double> v = in.asDoubles(6);  // Ixx Iyy Izz Ixy Iyz Ixz
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = in.at(i).asDoubleIn(-kMaxInertia_kgm2, kMaxInertia_kgm2);
  l.inertia_com_kgm2 << v[0], v[3], v[5],  //
      v[3], v[1], v[4],                    //
      v[5], v[4], v[2];
  return l;
}

/// The node at a key path of the checks ("links[2].inertia_kgm2", "gravity_mps2").
YamlNode nodeAtPath(const YamlNode& root, const std::string& key) {
  YamlNode n = root;
  std::size_t p = 0;
  while (p < key.size()) {
    const std::size_t end = key.find_first_of(".[", p);
    const std::string name = key.substr(p, end == std::string::npos ? std::string::npos : end - p);
    if (!name.empty()) n = n.at(name);
    if (end == std::string::npos) break;
    if (key[end] == '[') {
      const std::size_t close = key.find(']', end);
      n = n.at(static_cast<std::size_t>(std::stoul(key.substr(end + 1, close - end - 1))));
      p = close + 1;
      if (p < key.size() && key[p] == '.') ++p;
    } else {
      p = end + 1;
    }
  }
  return n;
}

}  // namespace

RobotDescription parseRobotDescription(const YamlNode& root) {
  root.requireOnlyKeys({"name", "gravity_mps2", "reflected_motor_inertia", "joints", "links",
                        "poses_deg", "visual"});
  RobotDescription d;
  d.file = root.file();
  d.name = root.at("name").asString();
  d.gravity_mps2 = root.at("gravity_mps2").asVec3In(-kMaxGravity_mps2, kMaxGravity_mps2);
  d.reflected_motor_inertia = root.at("reflected_motor_inertia").asBool();
  const YamlNode joints = root.at("joints");
  if (!joints.isSequence() || joints.size() != kDof)
    joints.fail("a sequence of " + std::to_string(kDof) + " joints", joints.describe());
  const YamlNode links = root.at("links");
  if (!links.isSequence() || links.size() != kDof)
    links.fail("a sequence of " + std::to_string(kDof) + " links", links.describe());
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    d.joints[i] = readJoint(joints.at(i));
    d.links[i] = readLink(links.at(i));
  }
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
  // The physical checks, reported at the line of the key they concern.
  checkRobotDescription(d, [&](const std::string& key, const std::string& message) {
    nodeAtPath(root, key).failMessage(message);
  });
  return d;
}

RobotDescription loadRobotDescription(const std::string& path) {
  return parseRobotDescription(YamlNode::loadFile(path));
}

}  // namespace opspace
