// URDF descriptions: urdfdom parses, urdf_chain.cpp extracts the chain, this file turns it into
// a RobotDescription with the sidecar's keys and the description's physical checks.
#include "opspace/config/urdf_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "opspace/config/input_file.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/math/error.hpp"
#include "robot_keys.hpp"
#include "urdf_chain.hpp"
#include "utf8.hpp"

namespace opspace {

namespace {

constexpr double kDhTol = 1e-12;  // a placement is modified DH when it matches to this

/// The line of the element `<kind ... name="name"` in the URDF text (0: not found).
int lineOf(const std::string& text, const char* kind, const std::string& name) {
  const std::string open = std::string("<") + kind;
  for (std::size_t p = text.find(open); p != std::string::npos; p = text.find(open, p + 1)) {
    const std::size_t end = text.find('>', p);
    const std::string tag = text.substr(p, end == std::string::npos ? end : end - p);
    if (tag.find("name=\"" + name + "\"") != std::string::npos ||
        tag.find("name='" + name + "'") != std::string::npos)
      return 1 + static_cast<int>(std::count(text.begin(), text.begin() + p, '\n'));
  }
  return 0;
}

/// Collects urdfdom's messages (console_bridge) instead of printing them.
class Capture : public console_bridge::OutputHandler {
 public:
  Capture() { console_bridge::useOutputHandler(this); }
  ~Capture() override { console_bridge::restorePreviousOutputHandler(); }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty())
      first_error = text;
  }
  std::string first_error;
};

struct Dh {
  double alpha, a, d;
};

/// (alpha, a, d) when P = Rx(alpha) Tx(a) Tz(d) to kDhTol, else nothing.
std::optional<Dh> dhOf(const Iso3& P) {
  const Mat3& R = P.linear();
  const double alpha = std::atan2(R(2, 1), R(1, 1));
  const Mat3 Rx = Eigen::AngleAxisd(alpha, Vec3::UnitX()).toRotationMatrix();
  if (!((R - Rx).cwiseAbs().maxCoeff() <= kDhTol)) return std::nullopt;
  const Vec3& p = P.translation();
  const double d = -p.y() * std::sin(alpha) + p.z() * std::cos(alpha);
  if (!(std::abs(p.y() + d * std::sin(alpha)) <= kDhTol &&
        std::abs(p.z() - d * std::cos(alpha)) <= kDhTol))
    return std::nullopt;
  return Dh{alpha, p.x(), d};
}

class Builder {
 public:
  Builder(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  [[noreturn]] void fail(const char* kind, const std::string& name, const std::string& msg) const {
    std::string where = inputName(file_);
    const int line = *kind ? lineOf(text_, kind, name) : 0;
    if (line > 0) where += ":" + std::to_string(line);
    throw ConfigError(where + ": " + (*kind ? std::string(kind) + " '" + name + "': " : "") + msg);
  }

  /// Refuses text that is not UTF-8 without NUL bytes before TinyXML sees it: TinyXML skips a
  /// UTF-8 lead byte's whole length, so a lead byte at the end made it read past the text
  /// (found by fuzz_urdf: a heap-buffer-overflow in TiXmlBase::ReadName).
  void checkText() const {
    for (std::size_t p = 0, line = 1, column = 1; p < text_.size(); ++column) {
      bool valid = true;
      const std::size_t n = utf8Length(text_, p, valid);
      if (!valid || text_[p] == '\0') {
        char byte[8];
        std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text_[p]));
        throw ConfigError(inputName(file_) + ":" + std::to_string(line) +
                          ": expected UTF-8 text, got byte " + byte + " at column " +
                          std::to_string(column));
      }
      if (text_[p] == '\n') {
        ++line;
        column = 0;
      }
      p += n;
    }
  }

  /// Refuses a joint tree with a loop or a link with two parents before urdfdom sees it: urdfdom
  /// links a child to its parent by shared pointers, so a loop leaks its links (found by
  /// fuzz_urdf: a joint whose parent is its child). Other faults are left to urdfdom.
  void checkTree() const {
    TiXmlDocument doc;
    doc.Parse(text_.c_str());
    const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
    if (!robot) return;
    std::map<std::string, std::pair<std::string, std::string>> parent;  // child: parent, joint
    for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint")) {
      const TiXmlElement* p = j->FirstChildElement("parent");
      const TiXmlElement* c = j->FirstChildElement("child");
      const char* name = j->Attribute("name");
      const char* pl = p ? p->Attribute("link") : nullptr;
      const char* cl = c ? c->Attribute("link") : nullptr;
      if (!name || !pl || !cl) continue;
      if (!parent.emplace(cl, std::make_pair(std::string(pl), std::string(name))).second)
        fail("joint", name, std::string("expected a tree: link '") + cl + "' has another parent");
    }
    // Walk up from each link, each link once (0 new, 1 on this walk, 2 done): linear in joints.
    std::map<std::string, int> state;
    for (const auto& start : parent) {
      std::vector<std::string> walk;
      for (std::string l = start.first;;) {
        int& st = state[l];
        if (st == 2) break;
        if (st == 1)
          fail("joint", parent.at(l).second, "expected a tree: this joint closes a loop");
        st = 1;
        walk.push_back(l);
        const auto up = parent.find(l);
        if (up == parent.end()) break;
        l = up->second.first;
      }
      for (const auto& l : walk) state[l] = 2;
    }
  }

  urdf::ModelInterfaceSharedPtr parse() const {
    checkText();
    checkTree();
    urdf::ModelInterfaceSharedPtr model;
    {
      Capture capture;
      model = urdf::parseURDF(text_);
      if (!model)
        fail("", "",
             "expected a URDF robot, got " +
                 (capture.first_error.empty() ? std::string("none") : capture.first_error));
    }
    return model;
  }

  JointDescription joint(const urdf_chain::Joint& cj) const {
    const urdf::Joint& u = *cj.urdf;
    JointDescription j;
    j.name = u.name;
    if (const std::optional<Dh> dh = dhOf(cj.placement)) {
      j.alpha_rad = dh->alpha;
      j.a_m = dh->a;
      j.d_m = dh->d;
    } else {
      j.origin = cj.placement;
    }
    j.q_min_rad = -2.0 * M_PI;  // continuous: a full turn either way
    j.q_max_rad = 2.0 * M_PI;
    if (u.type == urdf::Joint::REVOLUTE && u.limits) {
      if (!(u.limits->lower < u.limits->upper))
        fail("joint", u.name,
             "expected <limit> with lower < upper, got lower " + std::to_string(u.limits->lower) +
                 ", upper " + std::to_string(u.limits->upper));
      j.q_min_rad = u.limits->lower;
      j.q_max_rad = u.limits->upper;
    }
    if (u.limits && u.limits->effort > 0.0) j.torque_limit_Nm = u.limits->effort;
    if (u.dynamics) {
      j.viscous_Nms_per_rad = u.dynamics->damping;
      j.coulomb_pos_Nm = j.coulomb_neg_Nm = u.dynamics->friction;
    }
    return j;
  }

 private:
  const std::string& text_;
  const std::string& file_;
};

/// The sidecar's per-joint keys, by URDF joint name.
void applySidecarJoints(const YamlNode& joints, RobotDescription& d) {
  if (!joints.isMap()) joints.fail("a map of joint name to keys", joints.describe());
  std::string names;
  for (const auto& j : d.joints) names += (names.empty() ? "" : ", ") + j.name;
  for (const auto& name : joints.keys()) {
    JointDescription* j = nullptr;
    for (auto& c : d.joints)
      if (c.name == name) j = &c;
    const YamlNode n = joints.at(name);
    if (!j)
      n.failMessage("expected a moving joint of the chain (" + names + "), got '" + name + "'");
    n.requireOnlyKeys({"range_deg", "torque_limit_Nm", "motor", "friction"});
    if (n.has("range_deg")) robot_keys::readRange(n.at("range_deg"), *j);
    if (n.has("torque_limit_Nm")) robot_keys::readTorqueLimit(n.at("torque_limit_Nm"), *j);
    if (n.has("motor")) robot_keys::readMotor(n.at("motor"), *j);
    if (n.has("friction")) robot_keys::readFriction(n.at("friction"), *j);
  }
}

std::string stringKey(const YamlNode* root, const char* block, const char* key) {
  if (!root || !root->has(block)) return "";
  const YamlNode b = root->at(block);
  b.requireOnlyKeys({"base_link", "tip_link"});
  return b.has(key) ? b.at(key).asString() : "";
}

}  // namespace

std::string urdfSidecarPath(const std::string& urdf_path) {
  std::filesystem::path p(urdf_path);
  p.replace_extension(".sidecar.yaml");
  return p.string();
}

RobotDescription parseUrdfDescription(const std::string& text, const std::string& file,
                                      const YamlNode* sidecar) {
  const Builder b(text, file);
  if (sidecar)
    sidecar->requireOnlyKeys({"name", "chain", "gravity_mps2", "reflected_motor_inertia", "joints",
                              "poses_deg", "visual"});
  const urdf::ModelInterfaceSharedPtr model = b.parse();
  const urdf_chain::Chain chain = urdf_chain::extractChain(
      *model, stringKey(sidecar, "chain", "base_link"), stringKey(sidecar, "chain", "tip_link"),
      [&](const char* kind, const std::string& name, const std::string& msg) {
        b.fail(kind, name, msg);
      });
  RobotDescription d;
  d.file = file;
  d.name = model->getName();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    d.joints[i] = b.joint(chain.joints[i]);
    const urdf_chain::Body& body = chain.bodies[i];
    d.links[i] = {body.name, body.mass_kg, body.com_m, body.inertia_com_kgm2};
  }
  if (sidecar) {
    d.sidecar_file = sidecar->file();
    if (sidecar->has("name")) d.name = sidecar->at("name").asString();
    if (sidecar->has("joints")) applySidecarJoints(sidecar->at("joints"), d);
    robot_keys::readCommon(*sidecar, d);
  }
  for (const auto& j : d.joints)
    if (!(j.torque_limit_Nm > 0.0))
      b.fail("joint", j.name,
             "expected a torque limit: <limit effort> > 0 or joints." + j.name +
                 ".torque_limit_Nm in " + urdfSidecarPath(file) + ", got none");
  checkRobotDescription(d, [&](const std::string& key, const std::string& message) {
    const bool is_joint = key.rfind("joints[", 0) == 0, is_link = key.rfind("links[", 0) == 0;
    if (!is_joint && !is_link) b.fail("", "", key + ": " + message);
    const std::size_t i = std::stoul(key.substr(key.find('[') + 1));
    b.fail(is_joint ? "joint" : "link", is_joint ? d.joints[i].name : d.links[i].name,
           key + ": " + message);
  });
  return d;
}

RobotDescription loadUrdfDescription(const std::string& path) {
  const std::string text = readInputFile(path);
  const std::string sidecar_path = urdfSidecarPath(path);
  if (!std::filesystem::exists(sidecar_path)) return parseUrdfDescription(text, path, nullptr);
  const YamlNode sidecar = YamlNode::loadFile(sidecar_path);
  return parseUrdfDescription(text, path, &sidecar);
}

}  // namespace opspace
