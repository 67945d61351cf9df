#include "opspace/runner/singular_window.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "opspace/math/error.hpp"
#include "opspace/math/ik.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/puma_ik.hpp"
#include "opspace/runner/host_measure.hpp"

namespace opspace {

namespace {

/// Damped Newton for the path: near a fold (elbow, shoulder) the step along the lost direction
/// is damped and converges slowly, and from a singular start a pose that needs the lost direction
/// has no first-order step toward it (the restart offset).
IkNewtonOptions pathIkOptions() {
  IkNewtonOptions o;
  o.max_iterations = 500;
  o.restart_offset_rad = 1e-3;
  return o;
}

/// Whether the host's detector flags the configuration that follows the path at each cycle.
/// PUMA: the closed-form IK nearest the previous solution, flagged by the eq. 6 detector; a pose
/// out of reach is flagged and the last solution kept. Any other arm: damped Newton from the
/// previous solution, flagged by sigma_min (host_measure.hpp) or when it does not converge (out
/// of reach, or not yet off a singular start); its last iterate is the next start.
class PathFollower {
 public:
  explicit PathFollower(const Scenario& s)
      : model_(s.robot), work_(model_), measure_(hostMeasureOf(model_)), q_(s.q0) {}

  bool singularAt(const Iso3& pose) {
    if (measure_ == HostMeasure::kPumaEq6) {
      const bool reached = solvePumaIkNearest(model_, pose, q_, Vec6::Ones(), q_);
      return !reached || HostDetector::activeFlags(computeSingularityMeasures(model_, q_)) != 0;
    }
    const bool converged = solveIkNewton(model_, work_, pose, q_, q_, ik_) == IkStatus::kConverged;
    if (!converged) return true;
    computeForwardKinematics(model_, work_, q_);
    computeJacobian(model_, work_);
    return readHostMeasure(measure_, model_, work_, q_).singular;
  }

 private:
  const Model model_;  // exact kinematics, as the host's detector uses
  Data work_;
  const HostMeasure measure_;
  const IkNewtonOptions ik_ = pathIkOptions();
  Vec6 q_;
};

// The key's text: every double by its bits, so that equal keys mean equal inputs.
class KeyText {
 public:
  KeyText& num(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    text_ += std::to_string(bits) + ',';
    return *this;
  }
  template <typename M>
  KeyText& nums(const M& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) num(m.coeff(i));
    return *this;
  }
  template <typename M>
  KeyText& optional(const std::optional<M>& m) {
    text_ += m ? "+" : "-";
    return m ? nums(m->matrix()) : *this;
  }
  KeyText& word(const std::string& w) {
    text_ += std::to_string(w.size()) + ':' + w + ';';
    return *this;
  }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

// A new field in these structs may be one the path reads: add it to pathWindowKey, then here.
static_assert(sizeof(RobotDescription) == 2608 && sizeof(JointDescription) == 272 &&
                  sizeof(LinkDescription) == 136 && sizeof(WaypointSpec) == 192,
              "a description or waypoint field was added: does pathWindowKey need it?");

void robotKey(KeyText& k, const RobotDescription& d) {
  k.word(d.name).nums(d.gravity_mps2).num(d.reflected_motor_inertia ? 1.0 : 0.0);
  for (const JointDescription& j : d.joints) {
    k.word(j.name).num(j.alpha_rad).num(j.a_m).num(j.d_m).num(j.q_min_rad).num(j.q_max_rad);
    k.num(j.torque_limit_Nm).num(j.motor_inertia_kgm2).num(j.gear_ratio);
    k.num(j.viscous_Nms_per_rad).num(j.coulomb_pos_Nm).num(j.coulomb_neg_Nm);
    k.optional(j.origin);
  }
  for (const LinkDescription& l : d.links)
    k.word(l.name).num(l.mass_kg).nums(l.com_m).nums(l.inertia_com_kgm2);
}

}  // namespace

std::string pathWindowKey(const Scenario& s) {
  KeyText k;
  robotKey(k, s.robot);
  k.nums(s.q0).num(s.rate_hz).num(s.duration_s);
  for (const WaypointSpec& w : s.waypoints) {
    k.num(w.duration_s).optional(w.q_rad).optional(w.position_m);
    k.nums(w.delta_position_m).nums(w.delta_rotation_deg).word(w.frame);
  }
  return k.take();
}

std::optional<TimeWindow> SingularWindowCache::computePathWindow(const Scenario& s) {
  std::string key = pathWindowKey(s);
  for (const auto& [k, w] : entries_)
    if (k == key) {
      ++hits_;
      return w;
    }
  ++misses_;
  const std::optional<TimeWindow> w = pathSingularWindow(s);
  if (entries_.size() == kCapacity) entries_.erase(entries_.begin());
  entries_.emplace_back(std::move(key), w);
  return w;
}

std::optional<TimeWindow> pathSingularWindow(const Scenario& s) {
  PathFollower follow(s);
  const Trajectory path = buildTrajectory(s);
  const long n = s.cycles();
  const double dt = s.dt();
  long first = -1, last = -1;
  for (long k = 0; k < n; ++k) {
    if (follow.singularAt(path.evaluate(static_cast<double>(k) * dt).pose)) {
      if (first < 0) first = k;
      last = k;
    }
  }
  if (first < 0) return std::nullopt;
  return TimeWindow{static_cast<double>(first) * dt - kSingularWindowMargin_s,
                    static_cast<double>(last) * dt + kSingularWindowMargin_s};
}

std::optional<TimeWindow> runSingularWindow(const Scenario& s, const Scenario* window_sibling,
                                            SingularWindowCache* cache) {
  auto follow = [cache](const Scenario& p) {
    return cache ? cache->computePathWindow(p) : pathSingularWindow(p);
  };
  std::optional<TimeWindow> w;
  if (s.metrics.window_from.empty())
    w = follow(s);
  else
    w = follow(window_sibling ? *window_sibling : loadWindowSibling(s));
  if (!w) return w;
  const double t_last = static_cast<double>(s.cycles() - 1) * s.dt();
  w->start_s = std::max(0.0, w->start_s);
  w->end_s = std::min(t_last, w->end_s);
  if (w->start_s > w->end_s) return std::nullopt;
  return w;
}

}  // namespace opspace
