// The description of a 6R arm: kinematics (modified DH), inertias, actuators, friction, limits.
// Plain data and its physical checks; loaded from YAML by opspace/config/robot_file.hpp
// (robots/puma560/puma560.yaml documents the format). Both the Simbody plant
// and the controller's own model are built from a RobotDescription, possibly two different ones
// (a perturbed copy models the controller's inertial error).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "opspace/math/types.hpp"

namespace opspace {

/// Limits shared by the loader (opspace/config/robot_file.hpp) and the physical checks.
namespace description_limits {
// Bounds far beyond any arm, so that an accepted description gives a finite model: finite but
// huge lengths, masses, inertias or gear ratios overflow A(q), b and g (fuzz_robot_description).
constexpr double kMaxLength_m = 100.0;
constexpr double kMaxMass_kg = 1e6;
constexpr double kMaxInertia_kgm2 = 1e6;
constexpr double kMaxGearRatio = 1e5;
// ... and tiny magnitudes that underflow: |G| at least 1 / kMaxGearRatio (the transmission
// symmetric to the largest one; G = 1e-300 gave a reflected inertia G^2 Jm of 0 and a rotor
// coupling of 1e-300). Torque limits from 1 mNm (a hobby servo) to 1e6 Nm.
constexpr double kMinGearRatio = 1.0 / kMaxGearRatio;
constexpr double kMinTorqueLimit_Nm = 1e-3;
constexpr double kMaxTorqueLimit_Nm = 1e6;
constexpr double kMaxGravity_mps2 = 1e3;
}  // namespace description_limits

/// One joint i (1..6). Link transform (Craig's modified DH):
///   ^{i-1}T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i),
/// or, for a joint modified DH cannot describe (a URDF joint, opspace/config/urdf_file.hpp),
///   ^{i-1}T_i = origin Rz(q_i)   (alpha_rad = a_m = d_m = 0).
struct JointDescription {
  std::string name;
  double alpha_rad = 0.0;  ///< alpha_{i-1}, twist about x_{i-1}.
  double a_m = 0.0;        ///< a_{i-1}, length along x_{i-1}.
  double d_m = 0.0;        ///< d_i, offset along z_i.
  /// Frame {i} at q_i = 0 in frame {i-1}, when set (then the three DH numbers are 0).
  std::optional<Iso3> origin;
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
  /// ^{i-1}T_i at q_i = 0: origin, or Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i).
  Iso3 placementAtZero() const;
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
  std::string sidecar_file;  ///< A URDF's sidecar YAML, when it has one (hashed with the file).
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

/// Physical checks (positive masses and limits, symmetric positive semi-definite inertias that
/// satisfy the triangle inequality, ordered ranges). Throws ConfigError naming the file and key
/// (no line: a description built in code has none; the loaders report the same checks with it).
void validateRobotDescription(const RobotDescription& description);

/// Reports a failed physical check: the key (a path such as "links[2].inertia_kgm2") and the
/// message ("expected ..., got ..."). Must throw.
using CheckFailure = std::function<void(const std::string& key, const std::string& message)>;
/// The physical checks of validateRobotDescription, each failure reported through `fail` (the
/// loader reports it at the line of the key).
void checkRobotDescription(const RobotDescription& description, const CheckFailure& fail);

}  // namespace opspace
