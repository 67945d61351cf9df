#include "opspace/runner/singular_window.hpp"

#include <algorithm>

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

}  // namespace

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

std::optional<TimeWindow> runSingularWindow(const Scenario& s, const Scenario* window_sibling) {
  std::optional<TimeWindow> w;
  if (s.metrics.window_from.empty())
    w = pathSingularWindow(s);
  else
    w = pathSingularWindow(window_sibling ? *window_sibling : loadWindowSibling(s));
  if (!w) return w;
  const double t_last = static_cast<double>(s.cycles() - 1) * s.dt();
  w->start_s = std::max(0.0, w->start_s);
  w->end_s = std::min(t_last, w->end_s);
  if (w->start_s > w->end_s) return std::nullopt;
  return w;
}

}  // namespace opspace
