#include "opspace/scenario.hpp"

#include <climits>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include <boost/filesystem.hpp>

#include "opspace/error.hpp"
#include "opspace/names.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/robot_model.hpp"

namespace opspace {

namespace {

constexpr double kDeg = M_PI / 180.0;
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

std::string resolvePath(const std::string& dir, const std::string& p) {
  if (p.empty() || p[0] == '/') return p;
  return (boost::filesystem::path(dir) / p).lexically_normal().string();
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

// A path in `name:` is relative to the file's folder `dir`, as every other path of the file.
PluginConfig readPlugin(const YamlNode& n, const std::string& dir) {
  n.requireOnlyKeys({"name", "params"});
  PluginConfig p;
  p.node = n;
  p.name = n.at("name").asString();
  if (p.name.empty()) n.at("name").fail("a plugin name or path", "an empty string");
  p.name = resolvePluginName(p.name, dir);
  if (n.has("params")) {
    const YamlNode params = n.at("params");
    if (!params.isMap() && !params.raw().IsNull()) params.fail("a map of parameters", params.describe());
    p.params = params;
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
  n.requireOnlyKeys({"duration_s", "q_deg", "q_rad", "position_m", "delta_position_m",
                     "delta_rotation_deg", "frame"});
  WaypointSpec w;
  w.duration_s = segmentDuration(n.at("duration_s"), 1e4);
  if (n.has("q_deg") || n.has("q_rad")) {
    if (n.has("position_m") || n.has("delta_position_m") || n.has("delta_rotation_deg"))
      n.failMessage("a waypoint is either a joint configuration (q_deg) or a pose change, not both");
    w.q_rad = readJoints(n, "q_deg", "q_rad");
    return w;
  }
  if (n.has("position_m"))
    w.position_m = n.at("position_m").asVec3In(-kMaxDistance_m, kMaxDistance_m);
  if (n.has("delta_position_m"))
    w.delta_position_m = n.at("delta_position_m").asVec3In(-kMaxDistance_m, kMaxDistance_m);
  if (n.has("delta_rotation_deg"))
    w.delta_rotation_rad =
        n.at("delta_rotation_deg").asVec3In(-kMaxRotation_deg, kMaxRotation_deg) * kDeg;
  if (n.has("frame")) {
    const YamlNode f = n.at("frame");
    w.frame = f.asString();
    if (w.frame != "0" && w.frame != "1" && w.frame != "B" && w.frame != "4" && w.frame != "6")
      f.fail("one of \"0\", \"1\", \"B\", \"4\", \"6\"", f.describe());
  }
  return w;
}

void readImperfections(const YamlNode& n, Imperfections& im) {
  n.requireOnlyKeys({"plant_friction", "model_mass_error_pct", "model_inertia_error_pct",
                     "q_noise_std_rad", "q_quantum_rad", "qd_noise_std_rad_s",
                     "control_delay_cycles", "model_friction_error_pct", "plant_stiction",
                     "qd_estimator", "qd_filter_hz"});
  if (n.has("plant_friction")) im.plant_friction = n.at("plant_friction").asBool();
  if (n.has("model_mass_error_pct"))
    im.model_mass_error_pct = n.at("model_mass_error_pct").asDoubleIn(0.0, 90.0);
  if (n.has("model_inertia_error_pct"))
    im.model_inertia_error_pct = n.at("model_inertia_error_pct").asDoubleIn(0.0, 90.0);
  if (n.has("q_noise_std_rad")) im.q_noise_std_rad = n.at("q_noise_std_rad").asDoubleIn(0.0, 0.1);
  if (n.has("q_quantum_rad")) {
    const YamlNode q = n.at("q_quantum_rad");
    im.q_quantum_rad = q.asDoubleIn(0.0, 0.1);
    if (im.q_quantum_rad != 0.0 && im.q_quantum_rad < kMinQuantum_rad) {
      std::ostringstream os;
      os << "0 (no quantisation) or a resolution in [" << kMinQuantum_rad << ", 0.1]";
      q.fail(os.str(), q.describe());
    }
  }
  if (n.has("qd_noise_std_rad_s"))
    im.qd_noise_std_rad_s = n.at("qd_noise_std_rad_s").asDoubleIn(0.0, 10.0);
  if (n.has("control_delay_cycles"))
    im.control_delay_cycles = static_cast<int>(n.at("control_delay_cycles").asIntIn(0, 100));
  if (n.has("model_friction_error_pct"))
    im.model_friction_error_pct = n.at("model_friction_error_pct").asDoubleIn(0.0, 90.0);
  if (n.has("plant_stiction")) im.plant_stiction = n.at("plant_stiction").asBool();
  if (n.has("qd_estimator")) {
    const YamlNode e = n.at("qd_estimator");
    im.qd_estimator = e.asString();
    if (im.qd_estimator != "noise" && im.qd_estimator != "encoder_difference")
      e.fail("'noise' or 'encoder_difference'", e.describe());
  }
  // Upper bound: the Nyquist frequency of the fastest control rate accepted (100 kHz).
  if (n.has("qd_filter_hz")) im.qd_filter_hz = positive(n.at("qd_filter_hz"), 5e4);
}

void readControl(const YamlNode& n, Scenario& s) {
  n.requireOnlyKeys({"rate_hz", "gains", "null_space_compensation", "friction_compensation"});
  if (n.has("rate_hz")) s.rate_hz = n.at("rate_hz").asDoubleIn(10.0, 100000.0);
  if (n.has("gains")) {
    const YamlNode g = n.at("gains");
    g.requireOnlyKeys({"kp_pos", "kv_pos", "kp_ori", "kv_ori"});
    if (g.has("kp_pos")) s.gains.kp_pos = g.at("kp_pos").asDoubleIn(0.0, 1e6);
    if (g.has("kv_pos")) s.gains.kv_pos = g.at("kv_pos").asDoubleIn(0.0, 1e4);
    if (g.has("kp_ori")) s.gains.kp_ori = g.at("kp_ori").asDoubleIn(0.0, 1e6);
    if (g.has("kv_ori")) s.gains.kv_ori = g.at("kv_ori").asDoubleIn(0.0, 1e4);
  }
  if (n.has("null_space_compensation")) {
    const YamlNode c = n.at("null_space_compensation");
    const std::string v = c.asString();
    if (v == "full") {
      s.compensation = NullSpaceCompensation::kFull;
    } else if (v == "task_only") {
      s.compensation = NullSpaceCompensation::kTaskOnly;
    } else {
      c.fail("'full' or 'task_only'", c.describe());
    }
  }
  if (n.has("friction_compensation")) {
    const YamlNode c = n.at("friction_compensation");
    const std::string v = c.asString();
    if (v == "none") {
      s.friction_compensation = FrictionCompensation::kNone;
    } else if (v == "model") {
      s.friction_compensation = FrictionCompensation::kModel;
    } else {
      c.fail("'none' or 'model'", c.describe());
    }
  }
}

void readGoal(const YamlNode& n, GoalConfig& g) {
  n.requireOnlyKeys({"pos_floor_mm", "ori_floor_deg", "settle_s"});
  if (n.has("pos_floor_mm")) g.pos_floor_mm = positive(n.at("pos_floor_mm"), 1e5);
  if (n.has("ori_floor_deg")) g.ori_floor_deg = positive(n.at("ori_floor_deg"), 180.0);
  if (n.has("settle_s")) g.settle_s = n.at("settle_s").asDoubleIn(0.0, 1e4);
}

void readMetrics(const YamlNode& n, const std::string& dir, MetricsConfig& m) {
  n.requireOnlyKeys({"window_from"});
  if (!n.has("window_from")) return;
  const YamlNode w = n.at("window_from");
  const std::string given = w.asString();
  m.window_from = resolvePath(dir, given);
  m.node = w;
  if (given.empty() || !boost::filesystem::is_regular_file(m.window_from))
    w.fail("a scenario file (relative to this file)",
           "'" + given + "'" + (given.empty() ? "" : ", not a file: " + m.window_from));
}

}  // namespace

long Scenario::cycles() const { return std::lround(duration_s * rate_hz); }

namespace {

const std::initializer_list<const char*> kScenarioKeys = {
    "base",     "scenario",   "description", "robot",       "initial",       "trajectory",
    "control",  "strategy",   "potentials",  "plugin_dirs", "duration_s",    "seed",
    "imperfections", "plant", "safety", "goal", "metrics"};

// Control periods of one run at most: the run keeps one trace row (~1 kB) per period in memory.
constexpr double kMaxCycles = 1e6;

}  // namespace

void applyScenarioKeys(const YamlNode& root, const std::string& dir, Scenario& s) {
  root.requireOnlyKeys(kScenarioKeys);
  if (root.has("scenario")) s.name = checkedName(root.at("scenario"));  // a path component
  if (root.has("description")) s.description = root.at("description").asString();
  if (root.has("robot")) {
    const YamlNode robot = root.at("robot");
    s.robot_file = resolvePath(dir, robot.asString());
    try {
      s.robot = loadRobotDescription(s.robot_file);
    } catch (const ConfigError& e) {
      robot.failMessage(std::string("bad robot description: ") + e.what());
    }
  }
  if (root.has("initial")) {
    const YamlNode initial = root.at("initial");
    initial.requireOnlyKeys({"q_deg", "q_rad", "pose", "qd_deg_s", "qd_rad_s"});
    if (initial.has("pose")) {
      if (initial.has("q_deg") || initial.has("q_rad"))
        initial.failMessage("give either 'pose' or 'q_deg'/'q_rad', not both");
      const YamlNode pose = initial.at("pose");
      const std::string name = pose.asString();
      bool found = false;
      std::string known;
      for (const NamedPose& p : s.robot.poses) {
        known += (known.empty() ? "" : ", ") + p.name;
        if (p.name == name) {
          s.q0 = p.q_rad;
          found = true;
        }
      }
      if (!found)
        pose.fail("a pose of " + (s.robot_file.empty() ? std::string("the robot") : s.robot_file) +
                      " (" + (known.empty() ? std::string("it has none") : known) + ")",
                  pose.describe());
    } else {
      s.q0 = readJoints(initial, "q_deg", "q_rad");
    }
    s.qd0 = Vec6::Zero();
    if (initial.has("qd_deg_s") || initial.has("qd_rad_s"))
      s.qd0 = readJoints(initial, "qd_deg_s", "qd_rad_s", kMaxSpeed_deg_s);
  }
  if (root.has("trajectory")) {
    const YamlNode traj = root.at("trajectory");
    traj.requireOnlyKeys({"waypoints", "restart_min_duration_s"});
    if (traj.has("restart_min_duration_s"))
      s.restart_min_duration_s = segmentDuration(traj.at("restart_min_duration_s"), 100.0);
    const YamlNode wps = traj.at("waypoints");
    if (!wps.isSequence() || wps.size() == 0)
      wps.fail("a non-empty sequence of waypoints", wps.describe());
    s.waypoints.clear();
    for (std::size_t i = 0; i < wps.size(); ++i) s.waypoints.push_back(readWaypoint(wps.at(i)));
  }
  if (root.has("control")) {
    const Scenario defaults;  // a block replaces the base's block whole (as imperfections does):
    s.rate_hz = defaults.rate_hz;  // an ideal variant's control block must not inherit the
    s.gains = defaults.gains;      // realistic base's friction compensation
    s.compensation = defaults.compensation;
    s.friction_compensation = defaults.friction_compensation;
    readControl(root.at("control"), s);
  }
  if (root.has("strategy")) s.strategy = readPlugin(root.at("strategy"), dir);
  if (root.has("potentials")) {
    const YamlNode pots = root.at("potentials");
    if (!pots.isSequence()) pots.fail("a sequence of plugins", pots.describe());
    s.potentials.clear();
    for (std::size_t i = 0; i < pots.size(); ++i)
      s.potentials.push_back(readPlugin(pots.at(i), dir));
  }
  if (root.has("plugin_dirs")) {
    const YamlNode dirs = root.at("plugin_dirs");
    if (!dirs.isSequence()) dirs.fail("a sequence of folders", dirs.describe());
    s.plugin_dirs.clear();
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      s.plugin_dirs.push_back(resolvePath(dir, dirs.at(i).asString()));
      // Refused, not skipped: a misspelt folder would otherwise surface as "plugin not found".
      boost::system::error_code ec;
      if (!boost::filesystem::is_directory(s.plugin_dirs.back(), ec))
        dirs.at(i).fail(
            "an existing folder",
            "'" + s.plugin_dirs.back() +
                (boost::filesystem::exists(s.plugin_dirs.back(), ec) ? "', which is not a folder"
                                                                     : "', which does not exist"));
    }
  }
  if (root.has("duration_s")) s.duration_s = positive(root.at("duration_s"), 1e4);
  if (root.has("seed")) s.seed = static_cast<unsigned long>(root.at("seed").asIntIn(0, LONG_MAX));
  if (root.has("imperfections")) {
    s.imperfections = Imperfections{};  // a block replaces the base's block whole
    readImperfections(root.at("imperfections"), s.imperfections);
  }
  if (root.has("plant")) {
    const YamlNode p = root.at("plant");
    p.requireOnlyKeys({"engine", "rotor_mount", "integrator_accuracy"});
    if (p.has("engine")) {
      const YamlNode e = p.at("engine");
      s.plant.engine = e.asString();
      if (s.plant.engine != "simbody" && s.plant.engine != "mujoco")
        e.fail("'simbody' or 'mujoco'", e.describe());
    }
    if (p.has("rotor_mount")) {
      const YamlNode m = p.at("rotor_mount");
      s.plant.rotor_mount = m.asString();
      if (s.plant.rotor_mount != "ground" && s.plant.rotor_mount != "parent")
        m.fail("'ground' or 'parent'", m.describe());
    }
    // MuJoCo has no rotor body on the parent link (docs/mujoco-plant.md): refused at the key
    // of this block that makes the pair, wherever the other was set.
    if (s.plant.engine == "mujoco" && s.plant.rotor_mount == "parent") {
      const YamlNode k = p.at(p.has("rotor_mount") ? "rotor_mount" : "engine");
      k.fail("rotor_mount 'ground' with engine 'mujoco' (MuJoCo has no parent-mounted rotor)",
             "engine 'mujoco' with rotor_mount 'parent'");
    }
    if (p.has("integrator_accuracy"))
      s.plant.integrator_accuracy = p.at("integrator_accuracy").asDoubleIn(1e-10, 1e-2);
  }
  if (root.has("safety")) {
    const YamlNode p = root.at("safety");
    p.requireOnlyKeys({"fallback_kd_per_s", "compute_budget_us"});
    if (p.has("fallback_kd_per_s"))
      s.safety.fallback_kd_per_s = p.at("fallback_kd_per_s").asDoubleIn(0.0, 1e3);
    if (p.has("compute_budget_us"))
      s.safety.compute_budget_us = p.at("compute_budget_us").asDoubleIn(0.0, 1e6);
  }
  if (root.has("goal")) {
    s.goal = GoalConfig{};  // a block replaces the base's block whole
    readGoal(root.at("goal"), s.goal);
  }
  if (root.has("metrics")) {
    s.metrics = MetricsConfig{};
    readMetrics(root.at("metrics"), dir, s.metrics);
  }
}

namespace {

std::string canonicalFile(const std::string& path) {
  boost::system::error_code ec;
  const boost::filesystem::path p = boost::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

// `chain`: the files of the scenarios that include this one through `base:`, outermost first.
Scenario parseWithBase(const YamlNode& root, const std::string& dir,
                       std::vector<std::string>& chain) {
  root.requireOnlyKeys(kScenarioKeys);  // an unknown key first: it may be a misspelt 'base'
  Scenario s;
  if (root.has("base")) {
    const YamlNode base = root.at("base");
    const std::string path = resolvePath(dir, base.asString());
    const std::string canonical = canonicalFile(path);
    std::string cycle;
    for (const auto& f : chain) cycle += f + " -> ";
    for (const auto& f : chain)
      if (f == canonical)
        base.fail("a base scenario that does not include this file", "a cycle: " + cycle + canonical);
    if (chain.size() >= 16) base.fail("at most 16 nested base scenarios", "more");
    chain.push_back(canonical);
    try {
      const YamlNode base_root = YamlNode::loadFile(path);
      s = parseWithBase(base_root, boost::filesystem::path(path).parent_path().string(), chain);
    } catch (const ConfigError& e) {
      base.failMessage(std::string("in base scenario: ") + e.what());
    }
    chain.pop_back();
  } else {
    for (const char* key : {"scenario", "robot", "initial", "trajectory", "strategy", "duration_s"})
      if (!root.has(key))
        root.failMessage(std::string("missing key '") + key +
                         "' (required in a scenario without 'base')");
  }
  applyScenarioKeys(root, dir, s);
  s.file = root.file();
  return s;
}

}  // namespace

void checkMergedScenario(const Scenario& s, const YamlNode& root) {
  const double cycles = s.duration_s * s.rate_hz;
  if (s.cycles() >= 1 && cycles <= kMaxCycles) return;
  std::ostringstream os;
  os << "a duration_s x rate_hz of 1 to " << kMaxCycles << " control periods";
  std::ostringstream got;
  got << s.duration_s << " s x " << s.rate_hz << " Hz = " << cycles;
  if (root.has("duration_s")) root.at("duration_s").fail(os.str(), got.str());
  if (root.has("control") && root.at("control").has("rate_hz"))
    root.at("control").at("rate_hz").fail(os.str(), got.str());
  root.fail(os.str(), got.str());
}

Scenario parseScenario(const YamlNode& root, const std::string& dir) {
  std::vector<std::string> chain;
  if (!root.file().empty()) chain.push_back(canonicalFile(root.file()));
  Scenario s = parseWithBase(root, dir, chain);
  checkMergedScenario(s, root);
  return s;
}

Scenario loadScenario(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  return parseScenario(root, boost::filesystem::path(path).parent_path().string());
}

namespace {
// Friction error: one factor per joint (viscous and both Coulomb levels scale together, as a
// mis-identified joint would), a stream of its own (seed, "frict") so the others do not shift.
void perturbFriction(RobotDescription& d, double ef, unsigned long seed) {
  if (ef == 0.0) return;
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 0x6672696374ull);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& j : d.joints) {
    const double f = 1.0 + ef * u(rng);
    j.viscous_Nms_per_rad *= f;
    j.coulomb_pos_Nm *= f;
    j.coulomb_neg_Nm *= f;
  }
}
}  // namespace

RobotDescription perturbedModel(const Scenario& s, unsigned long seed) {
  RobotDescription d = s.robot;
  perturbFriction(d, s.imperfections.model_friction_error_pct / 100.0, seed);
  const double em = s.imperfections.model_mass_error_pct / 100.0;
  const double ei = s.imperfections.model_inertia_error_pct / 100.0;
  if (em == 0.0 && ei == 0.0) return d;
  // A stream of its own (seed, "model"), so that the noise stream does not shift it.
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 0x6d6f64656cull);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& l : d.links) {
    const double sm = 1.0 + em * u(rng);
    const double si = 1.0 + ei * u(rng);
    l.mass_kg *= sm;
    l.inertia_com_kgm2 *= si;
  }
  return d;
}

namespace {
Iso3 frameAt(const Model& model, const Data& data, const std::string& f) {
  Iso3 t = Iso3::Identity();
  if (f == "1") t = data.T_0[1];
  if (f == "4") t = data.T_0[4];
  if (f == "6") t = data.T_0[6];
  if (f == "B") {
    SingularitySet set;
    computeDegenerateDirections(model, data, set);
    const Vec3 y = data.T_0[2].linear().col(1);
    t.linear().col(0) = set.elbow_dir;
    t.linear().col(1) = y;
    t.linear().col(2) = set.elbow_dir.cross(y);
  }
  return t;
}
}  // namespace

Trajectory buildTrajectory(const Scenario& s) {
  const Model model(s.robot);
  Data data(model);
  computeForwardKinematics(model, data, s.q0);
  const Iso3 start = data.T_0c;
  Data init = data;
  Iso3 prev = start;
  std::vector<Waypoint> wps;
  for (const WaypointSpec& w : s.waypoints) {
    Iso3 pose = prev;
    if (w.q_rad) {
      computeForwardKinematics(model, data, *w.q_rad);
      pose = data.T_0c;
    } else {
      const Mat3 R_f = frameAt(model, init, w.frame).linear();
      if (w.position_m) pose.translation() = *w.position_m;
      pose.translation() += R_f * w.delta_position_m;
      pose.linear() = rotationExp(R_f * w.delta_rotation_rad) * pose.linear();
    }
    wps.push_back({pose, w.duration_s});
    prev = pose;
  }
  return Trajectory(start, wps, 0.0);
}

std::string canonicalText(const Scenario& s) {
  std::ostringstream os;
  os.precision(17);
  auto vec = [&](const auto& v) {
    for (int i = 0; i < v.size(); ++i) os << (i ? "," : "") << v[i];
    os << "\n";
  };
  os << "scenario=" << s.name << "\nrobot=" << s.robot.name << "\nq0=";
  vec(s.q0);
  os << "qd0=";
  vec(s.qd0);
  for (const auto& w : s.waypoints) {
    os << "waypoint duration=" << w.duration_s << " frame=" << w.frame << " q=";
    if (w.q_rad) vec(*w.q_rad); else os << "-\n";
    os << " position=";
    if (w.position_m) vec(*w.position_m); else os << "-\n";
    os << " dp=";
    vec(w.delta_position_m);
    os << " dr=";
    vec(w.delta_rotation_rad);
  }
  os << "rate=" << s.rate_hz << " duration=" << s.duration_s << " seed=" << s.seed << "\n";
  os << "gains=" << s.gains.kp_pos << "," << s.gains.kv_pos << "," << s.gains.kp_ori << ","
     << s.gains.kv_ori << " compensation=" << static_cast<int>(s.compensation)
     << " restart_min=" << s.restart_min_duration_s << "\n";
  auto plugin = [&](const PluginConfig& p) {
    os << "plugin=" << p.name << " params=";
    if (p.params) {
      YAML::Emitter e;
      e << YAML::Flow << p.params->raw();
      os << e.c_str();
    }
    os << "\n";
  };
  plugin(s.strategy);
  for (const auto& p : s.potentials) plugin(p);
  const Imperfections& im = s.imperfections;
  os << "friction=" << im.plant_friction << " mass_err=" << im.model_mass_error_pct
     << " inertia_err=" << im.model_inertia_error_pct << " q_noise=" << im.q_noise_std_rad
     << " q_quantum=" << im.q_quantum_rad << " qd_noise=" << im.qd_noise_std_rad_s
     << " delay=" << im.control_delay_cycles << "\n";
  // Printed only when set, so that the hash of a scenario without the keys stays as it was.
  if (im.model_friction_error_pct != 0.0 || im.plant_stiction || im.qd_estimator != "noise" ||
      s.friction_compensation != FrictionCompensation::kNone)
    os << "friction_err=" << im.model_friction_error_pct << " stiction=" << im.plant_stiction
       << " qd_estimator=" << im.qd_estimator << " qd_filter_hz=" << im.qd_filter_hz
       << " friction_compensation=" << static_cast<int>(s.friction_compensation) << "\n";
  os << "rotor=" << s.plant.rotor_mount << " accuracy=" << s.plant.integrator_accuracy
     << " kd=" << s.safety.fallback_kd_per_s << " budget=" << s.safety.compute_budget_us << "\n";
  if (s.plant.engine != "simbody") os << "engine=" << s.plant.engine << "\n";  // as above
  os << "goal=" << s.goal.pos_floor_mm << "," << s.goal.ori_floor_deg << ",";
  if (s.goal.settle_s)
    os << *s.goal.settle_s;
  else
    os << "derived";
  os << " window_from=" << s.metrics.window_from << "\n";
  return os.str();
}

std::string hashText(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace opspace
