#include "scenario_read.hpp"

#include <climits>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "opspace/config/names.hpp"
#include "opspace/config/plugin_params.hpp"
#include "opspace/config/robot_file.hpp"
#include "opspace/config/scenario_keys.hpp"
#include "opspace/math/error.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/puma/puma_geometry.hpp"

namespace opspace::scenario_read {

namespace {

// Bounds far beyond any arm's motion, so that an accepted scenario gives finite targets and model
// terms: finite but huge displacements and speeds overflow them (fuzz_scenario).
constexpr double kMaxDistance_m = 100.0;
constexpr double kMaxRotation_deg = 1e4;
constexpr double kMaxSpeed_deg_s = 1e4;
// Shortest segment of a trajectory (a waypoint's or a restart's): the targets' accelerations go
// as 1 / T^2, which is 0 / 0 at t = 0 once T^2 underflows (duration_s: 1e-300).
constexpr double kMinSegment_s = 1e-3;
// Finest encoder resolution: q / quantum must stay finite (5e-324 made it infinite); 1e-9 rad is
// finer than a 32-bit absolute encoder (2 pi / 2^32 = 1.5e-9 rad).
constexpr double kMinQuantum_rad = 1e-9;

}  // namespace

std::string resolvePath(const std::string& dir, const std::string& p) {
  if (p.empty() || p[0] == '/') return p;
  return (std::filesystem::path(dir) / p).lexically_normal().string();
}

double positive(const YamlNode& n, double max) {
  const double v = n.asDouble();
  if (!(v > 0.0) || v > max) {
    std::ostringstream os;
    os << "a number in (0, " << max << "]";
    n.fail(os.str(), n.describe());
  }
  return v;
}

double segmentDuration(const YamlNode& n, double max) {
  const double v = positive(n, max);
  if (v < kMinSegment_s) {
    std::ostringstream os;
    os << "a duration of at least " << kMinSegment_s << " s";
    n.fail(os.str(), n.describe());
  }
  return v;
}

void checkQuantum(const YamlNode& block, const Scenario& s) {
  const double q = s.imperfections.q_quantum_rad;
  if (!block.has("q_quantum_rad") || q == 0.0 || q >= kMinQuantum_rad) return;
  const YamlNode n = block.at("q_quantum_rad");
  std::ostringstream os;
  os << "0 (no quantisation) or a resolution in [" << kMinQuantum_rad << ", 0.1]";
  n.fail(os.str(), n.describe());
}

// MuJoCo has no rotor body on the parent link (docs/mujoco-plant.md): refused at the key of this
// block that makes the pair, wherever the other was set.
void checkRotorMount(const YamlNode& p, const Scenario& s) {
  if (s.plant.engine != "mujoco" || s.plant.rotor_mount != "parent") return;
  const YamlNode k = p.at(p.has("rotor_mount") ? "rotor_mount" : "engine");
  k.fail("rotor_mount 'ground' with engine 'mujoco' (MuJoCo has no parent-mounted rotor)",
         "engine 'mujoco' with rotor_mount 'parent'");
}

namespace {

// A path in `name:` is relative to the file's folder `dir`, as every other path of the file.
PluginConfig readPlugin(const YamlNode& n, const std::string& dir, const char* block) {
  n.requireOnlyKeys(childKeys(block));
  PluginConfig p;
  p.location = n.at("name").location();
  p.name = n.at("name").asString();
  if (p.name.empty()) n.at("name").fail("a plugin name or path", "an empty string");
  p.name = resolvePluginName(p.name, dir);
  if (n.has("params")) {
    const YamlNode params = n.at("params");
    if (!params.isMap() && !params.raw().IsNull())
      params.fail("a map of parameters", params.describe());
    p.params = readParamBlock(params);
  }
  return p;
}

// `max_deg`: the largest magnitude of an element (in rad: max_deg * kDeg).
Vec6 readJoints(const YamlNode& parent, const char* deg_key, const char* rad_key,
                double max_deg = HUGE_VAL) {
  if (parent.has(deg_key) && parent.has(rad_key))
    parent.at(rad_key).failMessage(std::string("give either '") + deg_key + "' or '" + rad_key +
                                   "', not both");
  if (parent.has(deg_key)) return parent.at(deg_key).asVec6In(-max_deg, max_deg) * kDeg;
  if (!parent.has(rad_key))
    parent.failMessage(std::string("expected '") + deg_key + "' or '" + rad_key + "', got neither");
  return parent.at(rad_key).asVec6In(-max_deg * kDeg, max_deg * kDeg);
}

WaypointSpec readWaypoint(const YamlNode& n) {
  n.requireOnlyKeys(childKeys("trajectory.waypoints[]"));
  WaypointSpec w;
  w.duration_s = segmentDuration(n.at("duration_s"), 1e4);
  if (n.has("q_deg") || n.has("q_rad")) {
    if (n.has("position_m") || n.has("delta_position_m") || n.has("delta_rotation_deg"))
      n.failMessage(
          "a waypoint is either a joint configuration (q_deg) or a pose change, not both");
    w.q_rad = readJoints(n, "q_deg", "q_rad");
    return w;
  }
  if (n.has("position_m"))
    w.position_m = n.at("position_m").asVec3In(-kMaxDistance_m, kMaxDistance_m);
  if (n.has("delta_position_m"))
    w.delta_position_m = n.at("delta_position_m").asVec3In(-kMaxDistance_m, kMaxDistance_m);
  if (n.has("delta_rotation_deg"))
    w.delta_rotation_deg = n.at("delta_rotation_deg").asVec3In(-kMaxRotation_deg, kMaxRotation_deg);
  if (n.has("frame")) {
    const YamlNode f = n.at("frame");
    w.frame = f.asString();
    if (w.frame != "0" && w.frame != "1" && w.frame != "B" && w.frame != "4" && w.frame != "6")
      f.fail("one of \"0\", \"1\", \"B\", \"4\", \"6\"", f.describe());
  }
  return w;
}

// The pose `name` of the scenario's robot file (the last of that name).
Vec6 namedPose(const YamlNode& pose, const Scenario& s) {
  const std::string name = pose.asString();
  const NamedPose* found = nullptr;
  std::string known;
  for (const NamedPose& p : s.robot.poses) {
    known += (known.empty() ? "" : ", ") + p.name;
    if (p.name == name) found = &p;
  }
  if (!found)
    pose.fail("a pose of " + (s.robot_file.empty() ? std::string("the robot") : s.robot_file) +
                  " (" + (known.empty() ? std::string("it has none") : known) + ")",
              pose.describe());
  return found->q_rad;
}

}  // namespace

void readName(const YamlNode& n, const std::string&, Scenario& s) {
  s.name = checkedName(n);  // a path component
}

void readRobot(const YamlNode& robot, const std::string& dir, Scenario& s) {
  s.robot_file = resolvePath(dir, robot.asString());
  try {
    s.robot = loadRobotDescription(s.robot_file);
  } catch (const ConfigError& e) {
    robot.failMessage(std::string("bad robot description: ") + e.what());
  }
}

void readInitial(const YamlNode& initial, const std::string&, Scenario& s) {
  initial.requireOnlyKeys(childKeys("initial"));
  if (initial.has("pose")) {
    if (initial.has("q_deg") || initial.has("q_rad"))
      initial.failMessage("give either 'pose' or 'q_deg'/'q_rad', not both");
    s.q0 = namedPose(initial.at("pose"), s);
  } else {
    s.q0 = readJoints(initial, "q_deg", "q_rad");
  }
  s.qd0 = Vec6::Zero();
  if (initial.has("qd_deg_s") || initial.has("qd_rad_s"))
    s.qd0 = readJoints(initial, "qd_deg_s", "qd_rad_s", kMaxSpeed_deg_s);
}

void readTrajectory(const YamlNode& traj, const std::string&, Scenario& s) {
  traj.requireOnlyKeys(childKeys("trajectory"));
  if (traj.has("restart_min_duration_s"))
    s.restart_min_duration_s = segmentDuration(traj.at("restart_min_duration_s"), 100.0);
  const YamlNode wps = traj.at("waypoints");
  if (!wps.isSequence() || wps.size() == 0)
    wps.fail("a non-empty sequence of waypoints", wps.describe());
  s.waypoints.clear();
  for (std::size_t i = 0; i < wps.size(); ++i) {
    s.waypoints.push_back(readWaypoint(wps.at(i)));
    // {B} is defined by the PUMA's lengths (paper eq. 11); {1}, {4}, {6} are any arm's frames.
    if (s.waypoints.back().frame != "B") continue;
    const std::string not_puma = pumaGeometryMismatch(Model(s.robot));
    if (!not_puma.empty())
      wps.at(i).at("frame").failMessage(
          "frame \"B\" is the PUMA's elbow-lock frame (paper eq. 11) and needs puma_geometry, "
          "which robot '" +
          s.robot.name + "' does not meet (" + not_puma + ")");
  }
}

void readStrategy(const YamlNode& n, const std::string& dir, Scenario& s) {
  s.strategy = readPlugin(n, dir, "strategy");
}

void readPotentials(const YamlNode& pots, const std::string& dir, Scenario& s) {
  if (!pots.isSequence()) pots.fail("a sequence of plugins", pots.describe());
  s.potentials.clear();
  for (std::size_t i = 0; i < pots.size(); ++i)
    s.potentials.push_back(readPlugin(pots.at(i), dir, "potentials[]"));
}

void readPluginDirs(const YamlNode& dirs, const std::string& dir, Scenario& s) {
  if (!dirs.isSequence()) dirs.fail("a sequence of folders", dirs.describe());
  s.plugin_dirs.clear();
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    s.plugin_dirs.push_back(resolvePath(dir, dirs.at(i).asString()));
    // Refused, not skipped: a misspelt folder would otherwise surface as "plugin not found".
    std::error_code ec;
    if (!std::filesystem::is_directory(s.plugin_dirs.back(), ec))
      dirs.at(i).fail("an existing folder", "'" + s.plugin_dirs.back() +
                                                (std::filesystem::exists(s.plugin_dirs.back(), ec)
                                                     ? "', which is not a folder"
                                                     : "', which does not exist"));
  }
}

void readWindowFrom(const YamlNode& w, const std::string& dir, Scenario& s) {
  const std::string given = w.asString();
  s.metrics.window_from = resolvePath(dir, given);
  s.metrics.window_from_given = given;
  s.metrics.window_from_at = w.location();
  if (given.empty() || !std::filesystem::is_regular_file(s.metrics.window_from))
    w.fail("a scenario file (relative to this file)",
           "'" + given + "'" + (given.empty() ? "" : ", not a file: " + s.metrics.window_from));
}

}  // namespace opspace::scenario_read
