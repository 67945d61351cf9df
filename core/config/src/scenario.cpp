#include "opspace/config/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

#include "opspace/config/scenario_keys.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/math/so3.hpp"
#include "scenario_read.hpp"

namespace opspace {

namespace {

using scenario_read::resolvePath;

// Control periods of one run at most: the run keeps one trace row (~1 kB) per period in memory.
constexpr double kMaxCycles = 1e6;

}  // namespace

long Scenario::cycles() const {
  return std::lround(duration_s * rate_hz);
}

namespace {

std::string canonicalFile(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

// `chain`: the files of the scenarios that include this one through `base:`, outermost first.
Scenario parseWithBase(const YamlNode& root, const std::string& dir,
                       std::vector<std::string>& chain) {
  root.requireOnlyKeys(childKeys(""));  // an unknown key first: it may be a misspelt 'base'
  Scenario s;
  if (root.has("base")) {
    const YamlNode base = root.at("base");
    const std::string path = resolvePath(dir, base.asString());
    const std::string canonical = canonicalFile(path);
    std::string cycle;
    for (const auto& f : chain) cycle += f + " -> ";
    for (const auto& f : chain)
      if (f == canonical)
        base.fail("a base scenario that does not include this file",
                  "a cycle: " + cycle + canonical);
    if (chain.size() >= 16) base.fail("at most 16 nested base scenarios", "more");
    chain.push_back(canonical);
    try {
      const YamlNode base_root = YamlNode::loadFile(path);
      s = parseWithBase(base_root, std::filesystem::path(path).parent_path().string(), chain);
    } catch (const ConfigError& e) {
      base.failMessage(std::string("in base scenario: ") + e.what());
    }
    chain.pop_back();
  } else {
    for (const std::string& key : requiredKeys())
      if (!root.has(key))
        root.failMessage("missing key '" + key + "' (required in a scenario without 'base')");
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
  return parseScenario(root, std::filesystem::path(path).parent_path().string());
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
      const Vec3 rotation_rad = w.delta_rotation_deg * scenario_read::kDeg;
      pose.linear() = rotationExp(R_f * rotation_rad) * pose.linear();
    }
    wps.push_back({pose, w.duration_s});
    prev = pose;
  }
  return Trajectory(start, wps, 0.0);
}

namespace {

/// What metrics.window_from contributes: the window scenario's content (its canonical text, one
/// level: the window is that scenario's own path), not its absolute path, so that a twin's hash
/// does not depend on where the files live and changes when its sibling does. "" without one.
std::string windowIdentity(const Scenario& s, const Scenario* sibling) {
  if (s.metrics.window_from.empty()) return "";
  Scenario w = sibling ? *sibling : loadWindowSibling(s);
  w.metrics.window_from.clear();
  return "scenario:" + hashText(canonicalText(w));
}

}  // namespace

Scenario loadWindowSibling(const Scenario& s) {
  try {
    return loadScenario(s.metrics.window_from);
  } catch (const ConfigError& e) {
    const std::string at =
        s.metrics.window_from_at.empty() ? s.metrics.window_from : s.metrics.window_from_at;
    throw ConfigError(at + ": in the window_from scenario: " + e.what());
  }
}

std::string canonicalText(const Scenario& s, const Scenario* window_sibling) {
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
    if (w.q_rad)
      vec(*w.q_rad);
    else
      os << "-\n";
    os << " position=";
    if (w.position_m)
      vec(*w.position_m);
    else
      os << "-\n";
    os << " dp=";
    vec(w.delta_position_m);
    os << " dr=";
    vec(Vec3(w.delta_rotation_deg * scenario_read::kDeg));
  }
  os << "rate=" << s.rate_hz << " duration=" << s.duration_s << " seed=" << s.seed << "\n";
  os << "gains=" << s.gains.kp_pos << "," << s.gains.kv_pos << "," << s.gains.kp_ori << ","
     << s.gains.kv_ori << " compensation=" << static_cast<int>(s.compensation)
     << " restart_min=" << s.restart_min_duration_s << "\n";
  auto plugin = [&](const PluginConfig& p) {
    os << "plugin=" << p.name << " params=";
    if (p.params) os << paramBlockText(*p.params);
    os << "\n";
  };
  plugin(s.strategy);
  for (const auto& p : s.potentials) plugin(p);
  writeImperfectionsCanonical(os, s);
  os << "rotor=" << s.plant.rotor_mount << " accuracy=" << s.plant.integrator_accuracy
     << " kd=" << s.safety.fallback_kd_per_s << " budget=" << s.safety.compute_budget_us << "\n";
  if (s.plant.engine != "simbody") os << "engine=" << s.plant.engine << "\n";  // as above
  os << "goal=" << s.goal.pos_floor_mm << "," << s.goal.ori_floor_deg << ",";
  if (s.goal.settle_s)
    os << *s.goal.settle_s;
  else
    os << "derived";
  os << " window_from=" << windowIdentity(s, window_sibling) << "\n";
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
