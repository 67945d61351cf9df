// The robot-description loader: the shipped file loads; bad files give one clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "opspace/config/robot_file.hpp"
#include "opspace/math/error.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

std::string shippedText() {
  std::ifstream in(test::pumaPath());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to a temporary file and returns the loader's error message ("" if it loaded).
std::string loadError(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/robot_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                           ".yaml";
  std::ofstream(path) << text;
  try {
    loadRobotDescription(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = shippedText();
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

TEST(RobotDescription, ShippedPumaLoads) {
  const RobotDescription& d = test::puma();
  EXPECT_EQ(d.name, "puma560");
  EXPECT_NEAR(d.joints[2].a_m, 0.4318, 0);
  EXPECT_NEAR(d.joints[1].alpha_rad, -M_PI / 2, 1e-15);
  EXPECT_NEAR(d.links[1].mass_kg, 17.4, 0);
  EXPECT_NEAR(d.joints[1].reflectedInertia(), 4.7542, 1e-4);
  EXPECT_NEAR(d.pose("qr")[1], -M_PI / 2, 1e-15);
  EXPECT_EQ(d.torqueLimits()[0], 97.6);
}

// The loader keeps the descriptions it parsed with their text (for the bench's workers, which
// load one file per run): a file rewritten between loads is read as it is now, and a bad one
// fails even right after a good one.
TEST(RobotDescription, ARewrittenFileIsReadAgain) {
  const std::string path = ::testing::TempDir() + "/robot_rewritten.yaml";
  std::ofstream(path) << shippedText();
  EXPECT_EQ(loadRobotDescription(path).links[1].mass_kg, 17.4);
  EXPECT_EQ(loadRobotDescription(path).links[1].mass_kg, 17.4);
  std::ofstream(path) << replaced("mass_kg: 17.4", "mass_kg: 17.5");
  EXPECT_EQ(loadRobotDescription(path).links[1].mass_kg, 17.5);
  std::ofstream(path) << replaced("mass_kg: 17.4", "mass_kg: -1");
  EXPECT_THROW(loadRobotDescription(path), ConfigError);
  std::ofstream(path) << shippedText();
  EXPECT_EQ(loadRobotDescription(path).links[1].mass_kg, 17.4);
  std::remove(path.c_str());
}

TEST(RobotDescription, MissingKeyNamesKeyAndFile) {
  const std::string e = loadError(replaced("    d_m: 0.2435\n", ""));
  EXPECT_NE(e.find("missing key 'joints[1].d_m'"), std::string::npos) << e;
  EXPECT_NE(e.find(".yaml:"), std::string::npos) << e;
}

TEST(RobotDescription, WrongTypeSaysExpectedAndGot) {
  const std::string e = loadError(replaced("d_m: 0.2435", "d_m: [1, 2]"));
  EXPECT_NE(e.find("key 'joints[1].d_m': expected a number, got a sequence of 2"),
            std::string::npos)
      << e;
}

TEST(RobotDescription, NegativeMassRejected) {
  const std::string e = loadError(replaced("mass_kg: 17.4", "mass_kg: -1"));
  EXPECT_NE(e.find("links[1].mass_kg': expected a mass >= 0, got '-1'"), std::string::npos) << e;
}

TEST(RobotDescription, NonPhysicalInertiaRejected) {
  // Izz > Ixx + Iyy violates the triangle inequality.
  const std::string e = loadError(replaced("[0.13, 0.524, 0.539", "[0.01, 0.02, 0.539"));
  EXPECT_NE(e.find("links[1].inertia_kgm2': expected principal moments"), std::string::npos) << e;
  const std::string e2 = loadError(replaced("[0.13, 0.524, 0.539", "[-0.13, 0.524, 0.539"));
  EXPECT_NE(e2.find("positive semi-definite"), std::string::npos) << e2;
}

TEST(RobotDescription, OtherBadInputs) {
  EXPECT_NE(loadError("").find("empty document"), std::string::npos);
  EXPECT_NE(loadError("a: [1, 2").find("YAML syntax error"), std::string::npos);
  EXPECT_NE(loadError(replaced("name: puma560", "name: puma560\ncolour: red"))
                .find("key 'colour': unknown key"),
            std::string::npos);
  EXPECT_NE(loadError(replaced("torque_limit_Nm: 97.6", "torque_limit_Nm: 0"))
                .find("expected a number > 0"),
            std::string::npos);
  EXPECT_NE(loadError(replaced("d_m: 0.2435", "d_m: .nan")).find("expected a finite number"),
            std::string::npos);
  EXPECT_NE(loadError(replaced("qz: [0, 0, 0, 0, 0, 0]", "qz: [0, 0, 0]"))
                .find("poses_deg.qz': expected a sequence of 6 numbers"),
            std::string::npos);
  try {
    loadRobotDescription("/nonexistent/robot.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.yaml: cannot open file");
  }
  EXPECT_THROW(test::puma().pose("nope"), ConfigError);
}

// Found by fuzz_robot_description: finite but huge values passed and overflowed the model (A, g
// infinite; the plant refused the inertia) after `opspace validate` had accepted the file.
TEST(RobotDescription, HugeValuesThatOverflowTheModelRejected) {
  const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cases = {
      {{"gear_ratio: -62.6111", "gear_ratio: -1e200"},
       "key 'joints[0].motor.gear_ratio': expected a number in [-100000, 100000], got '-1e200'"},
      {{"d_m: 0.2435", "d_m: 1e200"},
       "key 'joints[1].d_m': expected a number in [-100, 100], got '1e200'"},
      {{"com_m: [0.068, 0.006, -0.016]", "com_m: [1e200, 0.006, -0.016]"},
       "key 'links[1].com_m[0]': expected a number in [-100, 100], got '1e200'"},
      {{"mass_kg: 17.4", "mass_kg: 1e300"},
       "key 'links[1].mass_kg': expected a mass <= 1e+06, got '1e300'"},
      {{"[0.13, 0.524, 0.539", "[1e300, 1e300, 0.539"},
       "key 'links[1].inertia_kgm2[0]': expected a number in [-1e+06, 1e+06], got '1e300'"},
      {{"gravity_mps2: [0.0, 0.0, -9.81]", "gravity_mps2: [0.0, 0.0, -1e308]"},
       "key 'gravity_mps2[2]': expected a number in [-1000, 1000], got '-1e308'"},
  };
  for (const auto& [edit, expected] : cases) {
    const std::string e = loadError(replaced(edit.first, edit.second));
    EXPECT_NE(e.find(expected), std::string::npos) << edit.second << ": " << e;
  }
}

// The same bounds hold for a description built in code or read from URDF, which do not pass
// the YAML loader's reads (fuzz_urdf: an inertial origin at 1e308 m overflowed A).
TEST(RobotDescription, HugeValuesRejectedWithoutTheYamlLoader) {
  const std::vector<std::pair<std::function<void(RobotDescription&)>, std::string>> cases = {
      {[](RobotDescription& d) { d.links[1].com_m.x() = 1e308; },
       "key 'links[1].com_m': expected finite numbers within 100 m, got [1e+308, "},
      {[](RobotDescription& d) { d.links[2].mass_kg = 1e300; },
       "key 'links[2].mass_kg': expected a mass in [0, 1e+06] kg, got 1e+300"},
      {[](RobotDescription& d) { d.links[3].inertia_com_kgm2(2, 2) = 1e300; },
       "key 'links[3].inertia_kgm2': expected a finite symmetric inertia, entries within 1e+06 "
       "kg m^2, got "},
      {[](RobotDescription& d) { d.links[4].com_m.y() = std::nan(""); },
       "key 'links[4].com_m': expected finite numbers within 100 m, got [0, nan, "},
      {[](RobotDescription& d) { d.links[5].inertia_com_kgm2(0, 0) = std::nan(""); },
       "key 'links[5].inertia_kgm2': expected a finite symmetric inertia"},
      {[](RobotDescription& d) { d.gravity_mps2.x() = std::nan(""); },
       "key 'gravity_mps2': expected finite numbers within 1000 m/s^2, got [nan, 0, -9.81]"},
      {[](RobotDescription& d) { d.gravity_mps2.z() = -1e308; },
       "key 'gravity_mps2': expected finite numbers within 1000 m/s^2, got [0, 0, -1e+308]"},
  };
  for (const auto& [edit, expected] : cases) {
    RobotDescription d = test::puma();
    edit(d);
    try {
      validateRobotDescription(d);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

// Found by fuzz_robot_description: a quoted key with a line break made a two-line message.
TEST(RobotDescription, MessagesStayOnOneLine) {
  const std::string e = loadError(replaced("name: puma560", "name: puma560\n\"col\\nour\": red"));
  EXPECT_NE(e.find("key 'col\\nour': unknown key"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  const std::string controls = std::string("a\tb") + '\x01' + "c\r\n";
  EXPECT_EQ(ConfigError(controls).what(), std::string("a\\tb\\x01c\\r\\n"));
}

}  // namespace
}  // namespace opspace
