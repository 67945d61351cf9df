// Robot description files (YAML): the loader of a RobotDescription (opspace/math/
// robot_description.hpp) with its one-line errors at the line of the key.
#include "opspace/config/robot_file.hpp"

#include <cmath>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <vector>

#include "opspace/config/input_file.hpp"
#include "opspace/config/urdf_file.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/math/error.hpp"
#include "robot_keys.hpp"

namespace opspace {

namespace {

constexpr double kDeg = M_PI / 180.0;
using namespace description_limits;

JointDescription readJoint(const YamlNode& n) {
  n.requireOnlyKeys(
      {"name", "alpha_deg", "a_m", "d_m", "range_deg", "torque_limit_Nm", "motor", "friction"});
  JointDescription j;
  j.name = n.at("name").asString();
  j.alpha_rad = n.at("alpha_deg").asDouble() * kDeg;
  j.a_m = n.at("a_m").asDoubleIn(-kMaxLength_m, kMaxLength_m);
  j.d_m = n.at("d_m").asDoubleIn(-kMaxLength_m, kMaxLength_m);
  robot_keys::readRange(n.at("range_deg"), j);
  robot_keys::readTorqueLimit(n.at("torque_limit_Nm"), j);
  robot_keys::readMotor(n.at("motor"), j);
  robot_keys::readFriction(n.at("friction"), j);
  return j;
}

LinkDescription readLink(const YamlNode& n) {
  n.requireOnlyKeys({"name", "mass_kg", "com_m", "inertia_kgm2"});
  LinkDescription l;
  l.name = n.at("name").asString();
  const YamlNode m = n.at("mass_kg");
  l.mass_kg = m.asDouble();
  if (l.mass_kg < 0.0) m.fail("a mass >= 0", m.describe());
  if (l.mass_kg > kMaxMass_kg) m.fail("a mass <= " + robot_keys::number(kMaxMass_kg), m.describe());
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
  // Required here (a URDF sidecar may omit them), then read by the reader both share.
  static_cast<void>(root.at("gravity_mps2"));
  static_cast<void>(root.at("reflected_motor_inertia"));
  robot_keys::readCommon(root, d);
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
  // The physical checks, reported at the line of the key they concern.
  checkRobotDescription(d, [&](const std::string& key, const std::string& message) {
    nodeAtPath(root, key).failMessage(message);
  });
  return d;
}

namespace {

// The bench's workers (`opspace run-batch`) and a sweep's shards load one robot file for each
// of their runs, and parsing it was most of a scenario's load (9 M of 13 M instructions, the
// YAML scanner): the last descriptions parsed are kept with the exact text they came from, so
// a file that changed is parsed again, and a file that fails (or is over 1 MiB) is never kept.
struct ParsedRobot {
  std::string path, text;
  RobotDescription description;
};
constexpr std::size_t kParsedKept = 4, kKeptMaxBytes = std::size_t{1} << 20;
std::mutex g_parsed_mutex;
std::vector<ParsedRobot> g_parsed;  // the most recent last

}  // namespace

RobotDescription loadRobotDescription(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".urdf") return loadUrdfDescription(path);
  std::string text = readInputFile(path);
  {
    const std::lock_guard<std::mutex> lock(g_parsed_mutex);
    for (const ParsedRobot& p : g_parsed)
      if (p.path == path && p.text == text) return p.description;
  }
  RobotDescription d = parseRobotDescription(YamlNode::loadString(text, inputName(path)));
  if (text.size() > kKeptMaxBytes) return d;
  const std::lock_guard<std::mutex> lock(g_parsed_mutex);
  if (g_parsed.size() == kParsedKept) g_parsed.erase(g_parsed.begin());
  g_parsed.push_back({path, std::move(text), d});
  return d;
}

}  // namespace opspace
