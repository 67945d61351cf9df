// URDF robot descriptions (docs/robots.md): a serial chain of 6 revolute joints read with
// urdfdom, fixed joints folded into their links, and an optional sidecar YAML (X.urdf ->
// X.sidecar.yaml) for what URDF has no place for: reflected motor inertia and gear ratio,
// friction, torque limits when absent, named poses, gravity. Gives a RobotDescription exactly as
// the YAML loader (opspace/config/robot_file.hpp) does, which dispatches here on ".urdf".
#pragma once

#include <string>

#include "opspace/math/robot_description.hpp"

namespace opspace {

class YamlNode;

/// The sidecar of a URDF: the same path with ".urdf" replaced by ".sidecar.yaml".
std::string urdfSidecarPath(const std::string& urdf_path);

/// Loads `urdf_path` and, when it exists, its sidecar. Throws ConfigError naming the file (and
/// line) and the element or key at fault: "ur5e.urdf:40: joint 'slider': expected type
/// revolute, continuous or fixed, got prismatic".
RobotDescription loadUrdfDescription(const std::string& urdf_path);

/// The same from text: `urdf_file` names it in messages; `sidecar` is null when there is none.
RobotDescription parseUrdfDescription(const std::string& urdf_text, const std::string& urdf_file,
                                      const YamlNode* sidecar);

}  // namespace opspace
