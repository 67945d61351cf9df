// The keys a robot description YAML and a URDF sidecar share (robots/puma560/puma560.yaml,
// docs/robots.md): each read once here, with its one-line error at the key's line.
#pragma once

#include <string>

#include "opspace/config/yaml_node.hpp"
#include "opspace/math/robot_description.hpp"

namespace opspace::robot_keys {

/// A limit as the messages print it (std::ostream's default: "1e+06").
std::string number(double v);

void readRange(const YamlNode& range_deg, JointDescription& j);       ///< [min, max] in deg
void readTorqueLimit(const YamlNode& limit_Nm, JointDescription& j);  ///< > 0, in bounds
void readMotor(const YamlNode& motor, JointDescription& j);           ///< inertia, gear ratio
void readFriction(const YamlNode& friction, JointDescription& j);     ///< viscous, Coulomb +/-
/// The description-wide optional keys: gravity_mps2, reflected_motor_inertia, poses_deg,
/// visual (each read when present).
void readCommon(const YamlNode& root, RobotDescription& d);

}  // namespace opspace::robot_keys
