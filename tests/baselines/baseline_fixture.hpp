// Helpers for the baseline strategy tests: the real plugins loaded from the build's plugin folder,
// hand-built StrategyInputs at chosen states, and regular random states.
#pragma once

#include <random>
#include <string>

#include "opspace/config/plugin_params.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "puma_fixture.hpp"

namespace opspace::test {

/// A strategy plugin from build/plugins with the parameters of a YAML map ("" for defaults).
inline PluginHandle<Strategy> loadStrategy(const Model& model, const std::string& name,
                                           const std::string& yaml = "") {
  const PluginHost host({OPSPACE_BINARY_DIR "/plugins"});
  if (yaml.empty()) return host.createStrategy(name, nullptr, model);
  const YamlNode node = YamlNode::loadString(yaml, "test:" + name);
  const YamlParams params(&node);
  return host.createStrategy(name, &params, model);
}

/// A state and a task target, computeAll done: what the host hands to compute().
struct Scene {
  explicit Scene(const Model& m) : model(m), data(m) {}
  const Model& model;
  Data data;
  TaskTarget desired;
  TaskGains gains;
  NullSpaceCompensation compensation = NullSpaceCompensation::kFull;
  double t = 0.0, dt = 1e-3;
  mutable bool reanchored = false;  ///< The last run's decision asked for a re-anchor.

  void setState(const Vec6& q, const Vec6& qd) { computeAll(model, data, q, qd); }
  StrategyInput input() const {
    return StrategyInput{model, data, desired, gains, compensation, nullptr, 0, t, dt, 20.0};
  }
  StrategyOutput run(Strategy& s) const {
    StrategyOutput out;
    reanchored = decideAndCompute(s, input(), out);
    return out;
  }
};

/// Random gains in [10, 500] 1/s^2 and [5, 50] 1/s, a target pose near the state (FK of a
/// joint perturbation of 0.3 rad) and random desired twist and acceleration.
inline void randomTask(std::mt19937& rng, Scene& s) {
  std::uniform_real_distribution<double> kp(10.0, 500.0), kv(5.0, 50.0);
  s.gains = TaskGains{kp(rng), kv(rng), kp(rng), kv(rng)};
  Data probe(s.model);
  computeForwardKinematics(s.model, probe, s.data.q + randomVec6(rng, 0.3));
  s.desired.pose = probe.T_0c;
  s.desired.twist = randomVec6(rng, 0.5);
  s.desired.accel = randomVec6(rng, 2.0);
}

/// Random q in [-pi, pi]^6 whose eq. 6 measures all exceed the given margins.
inline Vec6 randomRegularQ(std::mt19937& rng, const Model& model, double head_m, double elbow_m,
                           double wrist) {
  for (;;) {
    const Vec6 q = randomVec6(rng, M_PI);
    const SingularityMeasures m = computeSingularityMeasures(model, q);
    if (std::abs(m.head_m) > head_m && std::abs(m.elbow_m) > elbow_m && std::abs(m.wrist) > wrist)
      return q;
  }
}

/// Largest |a_i - b_i| / max(1, |b|_inf).
inline double relDiff(const Vec6& a, const Vec6& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace opspace::test
