// libFuzzer target: the bytes as a URDF robot description (opspace/config/urdf_file.hpp, no
// sidecar), parsed from memory under the name fuzz_robot.urdf. ConfigError naming that file on one
// line is the loader's only answer to bad input; anything else (another exception, a sanitizer
// report, a hang) is a finding. What the loader accepts must also pass the checks of a description
// built in code and give the controller model finite quantities at rest and at each named pose.
#include <cstddef>
#include <cstdint>
#include <string>
#include <typeinfo>

#include "fuzz_check.hpp"
#include "fuzz_description.hpp"
#include "opspace/config/urdf_file.hpp"
#include "opspace/math/error.hpp"

using namespace opspace;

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

  fuzz::checkAcceptedDescription(d);
  return 0;
}
