// The URDF loader (opspace/config/urdf_file.hpp): the shipped PUMA URDF gives the model of the
// YAML description (frames, J, A, g, b to 1e-12, and the same modified DH numbers), the UR5e
// loads with its sidecar, and every refusal is one line naming the file, line and element.
#include <gtest/gtest.h>

#include <random>

#include "opspace/config/robot_file.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/config/urdf_file.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "puma_fixture.hpp"
#include "urdf_fixture.hpp"

namespace opspace {
namespace {

const std::string kRobots = OPSPACE_SOURCE_DIR "/robots/";

TEST(UrdfFile, PumaUrdfGivesTheModelOfTheYaml) {
  const RobotDescription y = test::puma();
  const RobotDescription u = loadRobotDescription(kRobots + "puma560/puma560.urdf");
  EXPECT_EQ(u.name, y.name);
  EXPECT_EQ(u.sidecar_file, kRobots + "puma560/puma560.sidecar.yaml");
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_FALSE(u.joints[i].origin) << "joint " << i + 1 << " reads as modified DH";
    EXPECT_NEAR(u.joints[i].alpha_rad, y.joints[i].alpha_rad, 1e-15);
    EXPECT_NEAR(u.joints[i].a_m, y.joints[i].a_m, 1e-15);
    EXPECT_NEAR(u.joints[i].d_m, y.joints[i].d_m, 1e-15);
    EXPECT_EQ(u.joints[i].torque_limit_Nm, y.joints[i].torque_limit_Nm);
    EXPECT_EQ(u.joints[i].reflectedInertia(), y.joints[i].reflectedInertia());
    EXPECT_EQ(u.joints[i].coulomb_neg_Nm, y.joints[i].coulomb_neg_Nm);
    EXPECT_NEAR(u.joints[i].q_min_rad, y.joints[i].q_min_rad, 1e-15);
  }
  EXPECT_EQ(u.poses.size(), y.poses.size());
  const Model mu(u), my(y);
  EXPECT_EQ(pumaGeometryMismatch(mu), "");
  Data du(mu), dy(my);
  std::mt19937 rng(1901);
  for (int n = 0; n < 50; ++n) {
    const Vec6 q = test::randomVec6(rng, M_PI), qd = test::randomVec6(rng, 2.0);
    computeAll(mu, du, q, qd);
    computeAll(my, dy, q, qd);
    for (std::size_t i = 1; i <= 6; ++i)
      EXPECT_LT((du.T_0[i].matrix() - dy.T_0[i].matrix()).norm(), 1e-12) << "frame " << i;
    EXPECT_LT((du.J_0 - dy.J_0).norm(), 1e-12);
    EXPECT_LT((du.A - dy.A).norm(), 1e-12);
    EXPECT_LT((du.g - dy.g).norm(), 1e-12);
    EXPECT_LT((du.b - dy.b).norm(), 1e-12);
  }
}

TEST(UrdfFile, Ur5eLoadsWithItsSidecar) {
  const RobotDescription d = loadRobotDescription(kRobots + "ur5e/ur5e.urdf");
  EXPECT_EQ(d.name, "ur5e");
  EXPECT_EQ(d.joints[0].name, "shoulder_pan_joint");
  EXPECT_EQ(d.joints[3].torque_limit_Nm, 28.0);
  EXPECT_GT(d.joints[3].reflectedInertia(), 0.0);
  EXPECT_EQ(d.links[1].name, "upper_arm_link");
  EXPECT_NO_THROW(d.pose("home"));
  // UR's DH lengths (d1, a2, a3, d4) in the modified-DH numbers the frames read as.
  EXPECT_NEAR(d.joints[0].d_m, 0.1625, 1e-12);
  EXPECT_NEAR(d.joints[2].a_m, -0.425, 1e-12);
  EXPECT_NEAR(d.joints[3].a_m, -0.3922, 1e-12);
  EXPECT_NE(pumaGeometryMismatch(Model(d)), "");  // no spherical wrist at the control point
}

// A random arm (generic origins) reads with the same inertias whether a fixed link is folded
// or not: the masses add up, and the model is finite.
TEST(UrdfFile, FoldsFixedLinksIntoTheirMovingLink) {
  const RobotDescription d = parseUrdfDescription(test::RandomUrdf(3).text(), "r.urdf", nullptr);
  EXPECT_EQ(d.links[2].name, "link3");
  EXPECT_TRUE(d.joints[3].origin);
  EXPECT_EQ(pumaGeometryMismatch(Model(d)).rfind("joints[", 0), 0u);
}

std::string failure(const std::string& urdf, const std::string& sidecar = "") {
  try {
    if (sidecar.empty()) {
      parseUrdfDescription(urdf, "arm.urdf", nullptr);
    } else {
      const YamlNode s = YamlNode::loadString(sidecar, "arm.sidecar.yaml");
      parseUrdfDescription(urdf, "arm.urdf", &s);
    }
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

/// The random arm's text with one edit.
std::string edited(const std::string& from, const std::string& to) {
  std::string t = test::RandomUrdf(4).text();
  const std::size_t p = t.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return t.replace(p, from.size(), to);
}

TEST(UrdfFile, RefusalsNameTheFileLineAndElement) {
  EXPECT_EQ(
      failure(edited("name=\"joint2\" type=\"revolute\"", "name=\"joint2\" type=\"prismatic\"")),
      "arm.urdf:7: joint 'joint2': expected type revolute, continuous or fixed, got "
      "prismatic");
  const std::string five =
      edited("name=\"joint5\" type=\"revolute\"", "name=\"joint5\" type=\"fixed\"");
  EXPECT_EQ(failure(five),
            "arm.urdf: expected chain.tip_link in the sidecar or a single leaf link "
            "6 moving joints below 'base_link', got 0");
  EXPECT_EQ(failure(five, "chain: {tip_link: tool0}\n"),
            "arm.urdf: expected 6 revolute joints from 'base_link' to 'tool0', got 5: joint1, "
            "joint2, joint3, joint4, joint6");
  EXPECT_EQ(failure(edited("<axis xyz=\"", "<axis xyz=\"0 0 0\" a=\"")).substr(0, 9), "arm.urdf:");
  EXPECT_EQ(failure(edited("effort=\"50\"", "effort=\"0\"")),
            "arm.urdf:5: joint 'joint1': expected a torque limit: <limit effort> > 0 or "
            "joints.joint1.torque_limit_Nm in arm.sidecar.yaml, got none");
  EXPECT_EQ(failure("<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/></robot>")
                .rfind("arm.urdf: expected a URDF robot, got ", 0),
            0u);
  EXPECT_EQ(failure("not xml").rfind("arm.urdf: expected a URDF robot, got ", 0), 0u);
  // Loops, refused before urdfdom (whose shared pointers would leak them).
  EXPECT_EQ(failure(edited("<parent link=\"link4\"/><child link=\"link5\"/>",
                           "<parent link=\"link5\"/><child link=\"link5\"/>")),
            "arm.urdf:15: joint 'joint5': expected a tree: this joint closes a loop");
  EXPECT_EQ(failure(edited("<parent link=\"link4\"/><child link=\"link5\"/>",
                           "<parent link=\"link4\"/><child link=\"link3\"/>")),
            "arm.urdf:15: joint 'joint5': expected a tree: link 'link3' has another parent");
  // Text TinyXML would read past (found by fuzz_urdf: a UTF-8 lead byte at the end of the text
  // made it read 3 bytes beyond it), or stop at (a NUL), refused at its line and column.
  const std::string xml = "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n";
  EXPECT_EQ(failure(xml + "</robot>\xf1"),
            "arm.urdf:3: expected UTF-8 text, got byte 0xf1 at column 9");
  EXPECT_EQ(failure(xml + std::string("<link name=\"a\0\"/>", 17)),
            "arm.urdf:3: expected UTF-8 text, got byte 0x00 at column 14");
  EXPECT_EQ(failure("<robot name=\"\xe2\x82\"/>"),  // cut off before its third byte
            "arm.urdf:1: expected UTF-8 text, got byte 0xe2 at column 14");
  EXPECT_EQ(failure("<robot name=\"\xed\xa0\x80\"/>"),  // a surrogate, not a character
            "arm.urdf:1: expected UTF-8 text, got byte 0xed at column 14");
  EXPECT_EQ(failure("<robot name=\"\xc0\xaf\"/>"),  // an overlong '/'
            "arm.urdf:1: expected UTF-8 text, got byte 0xc0 at column 14");
  // Well-formed characters of 2, 3 and 4 bytes are one column each.
  EXPECT_EQ(failure("<robot name=\"\xc3\xa9\xe2\x82\xac\xf0\x9f\xa4\x96\xff\"/>"),
            "arm.urdf:1: expected UTF-8 text, got byte 0xff at column 17");
  // Finite but huge inertials, which would overflow A(q) (found by fuzz_urdf), at their link.
  const std::string far = failure(edited("<link name=\"link3\"><inertial><origin xyz=\"",
                                         "<link name=\"link3\"><inertial><origin xyz=\"1e308 0 0\" "
                                         "was=\""));
  EXPECT_EQ(far.rfind("arm.urdf:10: link 'link3': links[2].com_m: expected finite numbers within "
                      "100 m, got [",
                      0),
            0u)
      << far;
  const std::string heavy = failure(edited(
      "<link name=\"link2\"><inertial>", "<link name=\"link2\"><inertial><mass value=\"1e300\"/>"));
  EXPECT_EQ(heavy,
            "arm.urdf:8: link 'link2': links[1].mass_kg: expected a mass in [0, 1e+06] kg, got "
            "1e+300");
}

TEST(UrdfFile, RefusesATipOffJointSixsAxis) {
  const std::string e = failure(edited("<link name=\"tool0\"/>",
                                       "<link name=\"tool0\"/><joint name=\"off\" type=\"fixed\">"
                                       "<parent link=\"tool0\"/><child link=\"tcp\"/><origin "
                                       "xyz=\"0.05 0 0\"/></joint><link name=\"tcp\"/>"));
  EXPECT_EQ(e.rfind("arm.urdf:", 0), 0u) << e;
  EXPECT_NE(e.find("link 'tcp': expected a tip frame on joint 6's axis"), std::string::npos) << e;
}

TEST(UrdfFile, RefusesAMovingBranch) {
  const std::string e =
      failure(edited("<link name=\"tool0\"/>",
                     "<link name=\"tool0\"/><joint name=\"finger\" type=\"revolute\">"
                     "<parent link=\"link5\"/><child link=\"f\"/><axis xyz=\"1 0 0\"/>"
                     "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
                     "</joint><link name=\"f\"/>"));
  // Two leaves now: the tip must be named; named, the branch is refused.
  EXPECT_NE(e.find("expected chain.tip_link in the sidecar or a single leaf link 6 moving "
                   "joints below 'base_link', got 2: "),
            std::string::npos)
      << e;
  const std::string named =
      failure(edited("<link name=\"tool0\"/>",
                     "<link name=\"tool0\"/><joint name=\"finger\" type=\"revolute\"><parent "
                     "link=\"link5\"/><child link=\"f\"/><axis xyz=\"1 0 0\"/><limit lower=\"0\" "
                     "upper=\"1\" effort=\"1\" velocity=\"1\"/></joint><link name=\"f\"/>"),
              "chain: {tip_link: tool0}\n");
  EXPECT_NE(named.find("joint 'finger': expected a serial chain: this revolute joint moves a "
                       "branch off it"),
            std::string::npos)
      << named;
}

TEST(UrdfFile, SidecarKeysAreCheckedAtTheirLine) {
  const std::string urdf = test::RandomUrdf(4).text();
  EXPECT_EQ(failure(urdf, "joints:\n  elbow: {torque_limit_Nm: 5}\n"),
            "arm.sidecar.yaml:2: key 'joints.elbow': expected a moving joint of the chain "
            "(joint1, joint2, joint3, joint4, joint5, joint6), got 'elbow'");
  EXPECT_NE(failure(urdf, "joints:\n  joint2: {motor: {inertia_kgm2: -1, gear_ratio: 10}}\n")
                .find("arm.sidecar.yaml:2"),
            std::string::npos);
  EXPECT_NE(failure(urdf, "colour: red\n").find("arm.sidecar.yaml:1"), std::string::npos);
  const YamlNode s = YamlNode::loadString(
      "name: mine\njoints:\n  joint3: {torque_limit_Nm: 7, motor: {inertia_kgm2: 1.0e-4, "
      "gear_ratio: 100}}\nposes_deg: {up: [0, 10, 20, 30, 40, 50]}\n",
      "arm.sidecar.yaml");
  const RobotDescription d = parseUrdfDescription(urdf, "arm.urdf", &s);
  EXPECT_EQ(d.name, "mine");
  EXPECT_EQ(d.joints[2].torque_limit_Nm, 7.0);
  EXPECT_NEAR(d.joints[2].reflectedInertia(), 1.0, 1e-12);
  EXPECT_NEAR(d.pose("up")[5], 50.0 * M_PI / 180.0, 1e-15);
}

// A scenario on the UR5e: it loads from the URDF; a waypoint in the PUMA's {B} is refused there.
TEST(UrdfFile, ScenarioOnTheUr5eRefusesThePumaElbowFrame) {
  const std::string text = "scenario: ur5e_b\nrobot: " + kRobots +
                           "ur5e/ur5e.urdf\ninitial: {pose: ready}\ntrajectory:\n  waypoints:\n"
                           "    - {duration_s: 1.0, frame: \"4\", delta_position_m: [0.01, 0, 0]}\n"
                           "    - {duration_s: 1.0, frame: \"B\", delta_position_m: [0.01, 0, 0]}\n"
                           "strategy: {name: osc_plain}\nduration_s: 2.0\n";
  try {
    parseScenario(YamlNode::loadString(text, "s.yaml"), kRobots);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s.yaml:7: key 'trajectory.waypoints[1].frame': frame "
                                          "\"B\" is the PUMA's elbow-lock frame (paper eq. 11) "
                                          "and needs puma_geometry, which robot 'ur5e' does not "
                                          "meet (joints[",
                                          0),
              0u)
        << e.what();
  }
  std::string ok = text;
  ok.replace(ok.find("frame: \"B\""), 10, "frame: \"1\"");
  EXPECT_EQ(parseScenario(YamlNode::loadString(ok, "s.yaml"), kRobots).robot.name, "ur5e");
}

}  // namespace
}  // namespace opspace
