#include "opspace/runner/singular_window.hpp"

#include <algorithm>

#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/puma_ik.hpp"

namespace opspace {

std::optional<TimeWindow> pathSingularWindow(const Scenario& s) {
  const Model model(s.robot);  // exact kinematics, as the host's detector uses
  if (!pumaIkApplies(model)) return std::nullopt;
  const Trajectory path = buildTrajectory(s);
  const long n = s.cycles();
  const double dt = s.dt();
  Vec6 q = s.q0;
  long first = -1, last = -1;
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const bool reached = solvePumaIkNearest(model, path.evaluate(t).pose, q, Vec6::Ones(), q);
    if (!reached || HostDetector::activeFlags(computeSingularityMeasures(model, q)) != 0) {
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
