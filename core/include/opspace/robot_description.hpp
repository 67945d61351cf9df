// The description of a 6R arm: kinematics (modified DH), inertias, actuators, friction, limits.
// Loaded from YAML (robots/puma560/puma560.yaml documents the format). Both the Simbody plant
// and the controller's own model are built from a RobotDescription, possibly two different ones
// (a perturbed copy models the controller's inertial error).
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "opspace/types.hpp"

namespace opspace {

class YamlNode;

/// One joint i (1..6). Link transform (Craig's modified DH):
///   ^{i-1}T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i).
struct JointDescription {
  std::string name;
  double alpha_rad = 0.0;  ///< alpha_{i-1}, twist about x_{i-1}.
  double a_m = 0.0;        ///< a_{i-1}, length along x_{i-1}.
  double d_m = 0.0;        ///< d_i, offset along z_i.
  double q_min_rad = 0.0;  ///< Joint range in the description's joint zeros.
  double q_max_rad = 0.0;
  double torque_limit_Nm = 0.0;      ///< Saturation of the applied joint torque (> 0).
  double motor_inertia_kgm2 = 0.0;   ///< Rotor inertia Jm on the motor side (>= 0).
  double gear_ratio = 1.0;           ///< G, motor angle = G * joint angle (sign kept).
  double viscous_Nms_per_rad = 0.0;  ///< Joint-side viscous friction (>= 0).
  double coulomb_pos_Nm = 0.0;       ///< Joint-side Coulomb friction for q' > 0 (>= 0).
  double coulomb_neg_Nm = 0.0;       ///< Joint-side Coulomb friction magnitude for q' < 0 (>= 0).

  /// Reflected motor inertia G^2 Jm (kg m^2).
  double reflectedInertia() const { return gear_ratio * gear_ratio * motor_inertia_kgm2; }
};

/// Rigid body of link i, expressed in frame {i}.
struct LinkDescription {
  std::string name;
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();             ///< Centre of mass in {i}.
  Mat3 inertia_com_kgm2 = Mat3::Zero();  ///< About the centre of mass, axes of {i}.
};

/// Drawing-only sizes, the optional `visual:` block (`opspace run --visualize`, `opspace
/// snapshot`). Nothing else reads them; the links, joints and wrist are drawn sized from the DH
/// lengths.
struct VisualDescription {
  double pedestal_height_m = 0.0;  ///< Base column from the floor up to frame {0} (0: none).
};

struct NamedPose {
  std::string name;
  Vec6 q_rad = Vec6::Zero();
};

struct RobotDescription {
  std::string name;
  std::string file;  ///< Where it was loaded from ("" when built in code); used in messages.
  std::array<JointDescription, kDof> joints;
  std::array<LinkDescription, kDof> links;
  Vec3 gravity_mps2 = Vec3(0.0, 0.0, -9.81);  ///< Gravity in frame {0}.
  /// When true, the model adds G^2 Jm to the diagonal of A(q) and the plant simulates rotors.
  bool reflected_motor_inertia = true;
  std::vector<NamedPose> poses;
  VisualDescription visual;

  /// The named pose, or throws ConfigError naming the pose and the file.
  const Vec6& pose(const std::string& pose_name) const;
  Vec6 torqueLimits() const;
};

/// Loads and validates a description. Throws ConfigError naming the file, the line and the key
/// ("puma560.yaml:12: key 'links[2].mass_kg': expected a number > 0, got -1").
RobotDescription loadRobotDescription(const std::string& path);
/// The same from an already parsed file (the fuzz target parses from memory). Errors name the
/// node's file and line, including those of the physical checks below.
RobotDescription parseRobotDescription(const YamlNode& root);

/// Physical checks (positive masses and limits, symmetric positive semi-definite inertias that
/// satisfy the triangle inequality, ordered ranges). Throws ConfigError naming the file and key
/// (no line: a description built in code has none; the loaders report the same checks with it).
void validateRobotDescription(const RobotDescription& description);

}  // namespace opspace
