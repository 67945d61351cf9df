// The robot requirements plugins may declare.
#include "opspace/plugin/requirements.hpp"

#include "opspace/puma/puma_geometry.hpp"

namespace opspace {

const std::vector<RobotRequirement>& robotRequirements() {
  static const std::vector<RobotRequirement> r{
      {"puma_geometry",
       "the PUMA 560's structure in Craig's modified DH: AKB twists, intersecting shoulder axes, "
       "a spherical wrist centred at the origin of {4}",
       pumaGeometryMismatch},
  };
  return r;
}

const RobotRequirement* findRobotRequirement(const std::string& name) {
  for (const RobotRequirement& r : robotRequirements())
    if (name == r.name) return &r;
  return nullptr;
}

std::vector<std::string> splitRequirements(const char* text) {
  std::vector<std::string> out;
  std::string cur;
  for (const char* c = text ? text : "";; ++c) {
    if (*c == ',' || *c == '\0') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      if (*c == '\0') break;
    } else if (*c != ' ') {
      cur += *c;
    }
  }
  return out;
}

}  // namespace opspace
