// libFuzzer target: the bytes as a URDF robot description (opspace/config/urdf_file.hpp, no
// sidecar), parsed from memory under the name fuzz_robot.urdf. ConfigError naming that file on one
// line is the loader's only answer to bad input; anything else (another exception, a sanitizer
// report, a hang) is a finding. What the loader accepts must also pass the checks of a description
// built in code and give the controller model finite quantities at rest and at each named pose.
#include <cstddef>
#include <cstdint>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz_check.hpp"
#include "opspace/config/urdf_file.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"

using namespace opspace;
using fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = "fuzz_robot.urdf";
  const std::string text(reinterpret_cast<const char*>(data), size);
  RobotDescription d;
  try {
    d = parseUrdfDescription(text, file, nullptr);
  } catch (const ConfigError& e) {
    fuzz::checkMessage(e.what(), file);
    return 0;
  } catch (const std::exception& e) {
    fuzz::finding(std::string("loader threw ") + typeid(e).name() + ": " + e.what());
  }

  fuzz::expectNoThrow("validateRobotDescription of an accepted description",
                      [&] { validateRobotDescription(d); });
  fuzz::expectNoThrow("the model of an accepted description", [&] {
    const Model model(d);
    Data m(model);
    std::vector<Vec6> qs = {Vec6::Zero()};
    for (const NamedPose& p : d.poses) qs.push_back(p.q_rad);
    for (const Vec6& q : qs) {
      computeAll(model, m, q, Vec6::Zero());
      require(m.T_0c.matrix().allFinite() && m.J_0.allFinite(), "non-finite kinematics");
      require(m.A.allFinite() && m.g.allFinite() && m.b.allFinite(), "non-finite dynamics");
    }
  });
  return 0;
}
