// Helpers for the null-space potential tests: the real plugins of build/plugins loaded by the
// host, a hand-built PotentialInput at chosen states, sweeps and the allocation check.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "alloc_check.hpp"
#include "opspace/config/plugin_params.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/plugin/potential_util.hpp"
#include "puma_fixture.hpp"

namespace opspace::test {

inline const Model& pumaModel() {
  static const Model m(puma());
  return m;
}

inline PluginHost potentialHost() {
  return PluginHost({OPSPACE_BINARY_DIR "/plugins"});
}

/// A potential plugin with the parameters of a YAML map ("" for the defaults).
inline PluginHandle<NullSpacePotential> loadPotential(const std::string& name,
                                                      const std::string& yaml = "") {
  const PluginHost host = potentialHost();
  if (yaml.empty()) return host.createPotential(name, nullptr, pumaModel());
  const YamlNode node = YamlNode::loadString(yaml, "test:" + name);
  const YamlParams params(&node);
  return host.createPotential(name, &params, pumaModel());
}

/// resolveParams of a YAML map against the plugin's own schema (what the host does at load).
inline Params resolveFor(const std::string& name, const std::string& yaml) {
  const PluginHost host = potentialHost();
  const ParamSchema schema = host.schema(host.find(name, PluginKind::kPotential));
  const YamlNode node = YamlNode::loadString(yaml, "test:" + name);
  return resolveParams(schema, &node, name);
}

/// A state, a desired motion and an F*, computeAll and the degenerate directions done.
struct PotScene {
  PotScene() = default;
  explicit PotScene(const Model& m) : model(m) {}  ///< Another arm than the PUMA.
  const Model& model = pumaModel();
  Data data{model};
  TaskTarget desired;
  Vec6 accel = Vec6::Zero();
  SingularitySet singular;

  void setState(const Vec6& q, const Vec6& qd = Vec6::Zero()) {
    computeAll(model, data, q, qd);
    computeDegenerateDirections(model, data, singular);
  }
  PotentialInput input() const {
    return PotentialInput{model, data, desired, accel, singular, 0.0};
  }
  Vec6 run(NullSpacePotential& p) const {
    Vec6 g = Vec6::Constant(std::numeric_limits<double>::quiet_NaN());
    p.compute(input(), g);
    return g;
  }
};

/// Gamma0 along a 1-D sweep t in [t0, t1] (n + 1 samples); `set` puts the scene at t.
inline std::vector<Vec6> sweep(NullSpacePotential& p, PotScene& s, double t0, double t1, int n,
                               const std::function<void(PotScene&, double)>& set) {
  std::vector<Vec6> g;
  for (int k = 0; k <= n; ++k) {
    set(s, t0 + (t1 - t0) * k / n);
    g.push_back(s.run(p));
  }
  return g;
}

/// Largest |g_k+1 - g_k|_inf of a sweep.
inline double maxJump(const std::vector<Vec6>& g) {
  double m = 0.0;
  for (std::size_t k = 1; k < g.size(); ++k)
    m = std::max(m, (g[k] - g[k - 1]).cwiseAbs().maxCoeff());
  return m;
}

inline double maxAbs(const std::vector<Vec6>& g) {
  double m = 0.0;
  for (const auto& v : g) m = std::max(m, v.cwiseAbs().maxCoeff());
  return m;
}

/// compute() allocates nothing: warm-up, then 100 calls.
inline void expectNoAllocation(NullSpacePotential& p, const PotScene& s) {
  ASSERT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  const PotentialInput in = s.input();
  Vec6 g;
  p.compute(in, g);
  const auto before = allocationCount();
  for (int k = 0; k < 100; ++k) p.compute(in, g);
  EXPECT_EQ(allocationCount(), before);
}

/// compute() allocates nothing, the latch (and its SVD) included: reset before every call.
inline void expectNoAllocationLatching(NullSpacePotential& p, const PotScene& s) {
  ASSERT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  const PotentialInput in = s.input();
  Vec6 g;
  p.compute(in, g);
  const auto before = allocationCount();
  for (int k = 0; k < 100; ++k) {
    p.reset();
    p.compute(in, g);
    p.compute(in, g);
  }
  EXPECT_EQ(allocationCount(), before);
}

/// Runs compute n times at the same input (the latch's hold reaches the path's ramp); the last.
inline Vec6 runCycles(NullSpacePotential& p, const PotScene& s, int n) {
  Vec6 g = Vec6::Zero();
  for (int k = 0; k < n; ++k) g = s.run(p);
  return g;
}

/// The schema errors every escape potential must report as ConfigError.
inline void expectEscapeSchemaRejects(const std::string& name, const std::string& direction_key) {
  EXPECT_NO_THROW(resolveFor(name, "kp: 3.0\n" + direction_key + ": -1"));
  const std::vector<std::string> bads{"kp: -1.0",
                                      "kv: -0.5",
                                      "no_such_key: 1",
                                      "tie_break_deg: 60",
                                      "friction_factor: -1",
                                      "friction_factor: 11",
                                      direction_key + ": 2",
                                      "activation: sometimes",
                                      "measure_full: 2.0",
                                      "need_min: 0.0",
                                      "kp: [1, 2]"};
  for (const std::string& bad : bads) EXPECT_THROW(resolveFor(name, bad), ConfigError) << bad;
  // Pairs are checked at configure.
  EXPECT_THROW(loadPotential(name, "need_min: 1.0\nneed_full: 0.5"), ConfigError);
  EXPECT_THROW(loadPotential(name, "measure_full: 0.2\nmeasure_off: 0.1"), ConfigError);
}

}  // namespace opspace::test
