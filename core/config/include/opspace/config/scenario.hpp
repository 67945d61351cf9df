// A scenario: robot, start, trajectory, controller (strategy + potentials + gains), duration,
// seed and the imperfections of the run. Loaded from YAML and validated key by key; the format
// is documented in docs/scenario-config.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "opspace/config/goal.hpp"
#include "opspace/config/param_block.hpp"
#include "opspace/math/robot_description.hpp"
#include "opspace/math/trajectory.hpp"
#include "opspace/plugin/strategy.hpp"

namespace opspace {

/// A plugin named in a config: by name (looked up in the search path) or by path, and its
/// parameters as written (validated against the plugin's schema when the plugin is created).
struct PluginConfig {
  std::string name;  ///< A name as written, or a path made absolute against the file's folder.
  std::optional<ParamBlock> params;  ///< Absent: all defaults.
  std::string location;  ///< Its name's file, line and key, for messages ("": built in code).
};

/// A waypoint as written: a joint configuration or a pose change, resolved against the
/// previous pose (and the frames of the initial configuration).
struct WaypointSpec {
  double duration_s = 1.0;
  std::optional<Vec6> q_rad;               ///< Pose = FK(q).
  std::optional<Vec3> position_m;          ///< Absolute wrist-centre position in {0}.
  Vec3 delta_position_m = Vec3::Zero();    ///< In `frame`.
  Vec3 delta_rotation_deg = Vec3::Zero();  ///< Rotation vector in `frame`, pre-multiplied.
  std::string frame = "0";                 ///< "0", "1", "B", "4" or "6", at the initial q.
};

struct Imperfections {
  bool plant_friction = false;
  double model_mass_error_pct = 0.0;     ///< Controller model: link masses scaled by U[1-e, 1+e].
  double model_inertia_error_pct = 0.0;  ///< ... and link inertias, drawn per seed.
  double q_noise_std_rad = 0.0;          ///< Gaussian noise on measured q (seeded).
  double q_quantum_rad = 0.0;            ///< Encoder resolution (0: none).
  double qd_noise_std_rad_s = 0.0;       ///< Gaussian noise on measured q'.
  int control_delay_cycles = 0;          ///< Torque applied this many cycles late.
  /// Controller model: each joint's viscous and Coulomb friction x U[1-e, 1+e] (seeded).
  double model_friction_error_pct = 0.0;
  bool plant_stiction = false;  ///< Plant: breakaway (Stribeck) term on top of Coulomb.
  /// "noise": true q' plus Gaussian noise; "encoder_difference": differenced measured q,
  /// first-order low-pass at qd_filter_hz (docs/scenario-config.md).
  std::string qd_estimator = "noise";
  double qd_filter_hz = 50.0;  ///< Cutoff of the encoder_difference low-pass (Hz).
};

/// Controller-side friction compensation
/// (apps/runner/include/opspace/runner/friction_compensation.hpp).
enum class FrictionCompensation { kNone, kModel };

struct PlantConfig {
  std::string engine = "simbody";      ///< "simbody" or "mujoco" (docs/mujoco-plant.md).
  std::string rotor_mount = "ground";  ///< "ground" or "parent" (docs/plant.md).
  double integrator_accuracy = 1e-6;
};

struct SafetyConfig {
  double fallback_kd_per_s = 20.0;  ///< Damping of the safe hold: b + g - A kd q'.
  double compute_budget_us = 0.0;   ///< 0: no budget check.
};

/// How the run's metrics are taken (docs/scenario-config.md, "Outputs").
struct MetricsConfig {
  /// A scenario whose singular window this run uses (a nonsingular twin names its singular
  /// sibling), resolved against the file; "": the run's own window.
  std::string window_from;
  std::string window_from_given;  ///< As written (relative to its file); "": the run's own window.
  std::string window_from_at;     ///< Its file, line and key, for messages.
};

struct Scenario {
  std::string file;  ///< The config file ("" when built in code).
  std::string name;
  std::string description;
  std::string robot_file;  ///< Resolved path.
  RobotDescription robot;
  Vec6 q0 = Vec6::Zero();
  Vec6 qd0 = Vec6::Zero();
  std::vector<WaypointSpec> waypoints;
  double rate_hz = 1000.0;
  double duration_s = 1.0;
  unsigned long seed = 1;
  TaskGains gains;
  NullSpaceCompensation compensation = NullSpaceCompensation::kFull;
  FrictionCompensation friction_compensation = FrictionCompensation::kNone;
  double restart_min_duration_s = 0.5;
  PluginConfig strategy;
  std::vector<PluginConfig> potentials;
  std::vector<std::string> plugin_dirs;  ///< Extra plugin folders (relative to the file).
  Imperfections imperfections;
  PlantConfig plant;
  SafetyConfig safety;
  GoalConfig goal;
  MetricsConfig metrics;

  double dt() const { return 1.0 / rate_hz; }
  long cycles() const;
};

/// Loads and validates a scenario file: unknown keys, wrong types, out-of-range values and a
/// missing or bad robot file throw ConfigError naming the file, line and key. Plugin parameters
/// are validated later against the plugin's schema (PluginHost). The parsing of a node, and the
/// YAML writer of a scenario: opspace/config/scenario_yaml.hpp.
Scenario loadScenario(const std::string& path);
/// The robot of the scenario with the controller's model errors applied: per link, mass and
/// inertia scaled by factors drawn (seeded) from U[1 - e, 1 + e]; per joint, viscous and both
/// Coulomb levels by one factor from U[1 - e_f, 1 + e_f] (a stream of its own).
RobotDescription perturbedModel(const Scenario& scenario, unsigned long seed);

/// The trajectory of the scenario, from the pose at q0.
Trajectory buildTrajectory(const Scenario& scenario);

/// The scenario of metrics.window_from (which must be set), loaded. Throws ConfigError
/// "<its key's file:line: key>: in the window_from scenario: <why>".
Scenario loadWindowSibling(const Scenario& scenario);

/// A canonical text of the resolved scenario (every value, defaults included), for hashing; a
/// metrics.window_from scenario enters by its content, not its path (no location in the text).
/// `window_sibling`: that scenario already loaded (loadWindowSibling); nullptr: loaded here.
std::string canonicalText(const Scenario& scenario, const Scenario* window_sibling = nullptr);
/// FNV-1a 64-bit hash, as 16 hex digits.
std::string hashText(const std::string& text);

}  // namespace opspace
