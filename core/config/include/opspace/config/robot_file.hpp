// Robot description files (YAML, robots/puma560/puma560.yaml documents the format) read into a
// RobotDescription (opspace/math/robot_description.hpp).
#pragma once

#include <string>

#include "opspace/math/robot_description.hpp"

namespace opspace {

class YamlNode;

/// Loads and validates a description: YAML, or a URDF (".urdf", with its sidecar:
/// opspace/config/urdf_file.hpp). Throws ConfigError naming the file, the line and the key
/// ("puma560.yaml:12: key 'links[2].mass_kg': expected a number > 0, got -1").
RobotDescription loadRobotDescription(const std::string& path);
/// The same from an already parsed file (the fuzz target parses from memory). Errors name the
/// node's file and line, including those of
/// validateRobotDescription's physical checks.
RobotDescription parseRobotDescription(const YamlNode& root);

}  // namespace opspace
