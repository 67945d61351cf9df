// The templates of new_plugin_sources.hpp.
#include "new_plugin_sources.hpp"

namespace opspace::cli {

namespace {

const char* const kStrategyHeader =
    R"tpl(// @NAME@: TODO say what this strategy does and write its equations here.
// Written by `opspace new-plugin --kind strategy @NAME@`. It starts as plain operational space
// control of the wrist centre, Gamma = J^T Lambda (F* - J'q') + b + g + N^T Gamma0; symbols and
// frames: docs/notation.md, lifecycle rules: docs/writing-plugins.md.
#pragma once

#include "opspace/math/osc.hpp"
#include "opspace/plugin/param_table.hpp"
#include "opspace/plugin/strategy_util.hpp"

class @CLASS@ final : public opspace::Strategy {
 public:
  /// The parameters as configure() keeps them.
  struct Config {
    double rcond_min = 1e-12;
  };
  // What a scenario may set under `strategy: {name: @NAME@, params: {...}}`, declared once: each
  // entry is the schema line the host checks (key, type, range; `opspace plugins --describe`
  // prints it) and the Config field its value goes to.
  static const opspace::ParamTable<Config>& params();
  static opspace::ParamSchema schema() { return params().schema(); }

  // Once, before the run: read the parameters, size workspaces. The only place that may
  // allocate (or throw opspace::ConfigError for a bad combination of parameters).
  void configure(const opspace::Params& p, const opspace::Model& model) override;

  // Before the run starts: forget what earlier cycles left (filters, hysteresis, counters).
  void reset() override {}

  // Every control cycle, first, before the host evaluates the desired motion: update what this
  // strategy keeps from the measured state (a detector, the active set, blend weights) and set
  // decision.reanchor on the cycle a task row it had removed starts to regain weight; the host
  // then restarts the reference at the measured pose and twist before compute (the paper's
  // Section 8). No allocation, no exception. This one removes nothing, so it never re-anchors.
  void decide(const opspace::DecisionInput& /*in*/,
              opspace::StrategyDecision& /*decision*/) override {}

  // Every control cycle, after decide: no allocation, no exception, no I/O. Write out.tau (N m,
  // before the host's saturation) and the diagnostics the host records (mode, status, ...).
  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override;

 private:
  opspace::OscWorkspace ws_;  // fixed maximum sizes: resized once, never allocates
  Config c_;
};
)tpl";

const char* const kStrategySource = R"tpl(#include "@NAME@.hpp"

const opspace::ParamTable<@CLASS@::Config>& @CLASS@::params() {
  static const auto t =
      opspace::ParamTable<Config>()
          .real("rcond_min", 1e-12, "", 0.0, 1e-2,
                "Reciprocal condition of J A^-1 J^T below which the torque falls back to "
                "b + g - A kd q' (kd: the host's safety.fallback_kd_per_s)",
                &Config::rcond_min);
  return t;
}

void @CLASS@::configure(const opspace::Params& p, const opspace::Model& /*model*/) {
  c_ = params().read(p);
  ws_.resize(6);
}

void @CLASS@::compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) {
  const opspace::Vec6 f_star = opspace::computeTaskAccel(in.gains, in.data, in.desired);
  ws_.J = in.data.J_0;  // 6x6 Jacobian of the wrist centre in {0}, rows vx vy vz wx wy wz
  ws_.F_star = f_star;
  ws_.Jdot_qdot = in.data.Jdot_qdot_0;
  out.mode = "osc";
  out.status = opspace::computeTaskInertia(in.data, ws_, 0.0, c_.rcond_min);
  if (out.status != opspace::SolveStatus::kOk) {  // Lambda^-1 cannot be factored: hold
    out.mode = "singular_hold";
    out.tau = opspace::computeSafeHoldTorque(in.data, in.safe_hold_kd);
    return;
  }
  const opspace::Vec6 gamma0 = opspace::computePotentialsTorque(in, f_star, out.singular);
  out.tau = opspace::computeOscTorque(in.data, ws_, gamma0, in.compensation);
}
)tpl";

const char* const kStrategyRegister = R"tpl(#include "@NAME@.hpp"
#include "opspace/plugin/register.hpp"

// The one registration line: class, name (= the file name opspace_@NAME@.so), version, description.
OPSPACE_REGISTER_STRATEGY(@CLASS@, "@NAME@", "0.1.0", "TODO: what @NAME@ does")
)tpl";

const char* const kStrategyTest =
    R"tpl(// @NAME@'s own test (GoogleTest; opspace_add_plugin's TESTS builds it with @NAME@.cpp). It
// checks the parameters; add the strategy's behaviour at chosen states here.
#include <gtest/gtest.h>

#include "@NAME@.hpp"

TEST(@CLASS@, SchemaAndDefaultsAreTheTable) {
  const opspace::ParamSchema s = @CLASS@::schema();
  ASSERT_EQ(s.specs().size(), 1u);
  EXPECT_EQ(s.specs()[0].name, "rcond_min");
  const @CLASS@::Config c = @CLASS@::params().read(opspace::defaultParams(s));
  EXPECT_EQ(c.rcond_min, 1e-12);
}
)tpl";

const char* const kPotentialHeader =
    R"tpl(// @NAME@: TODO say what this potential does and write its equations here.
// Written by `opspace new-plugin --kind potential @NAME@`. It starts as joint damping,
// Gamma0 = -kv q'; the strategy projects Gamma0 through the null space of its task (N^T), so it
// only moves the arm where the strategy leaves freedom. Symbols and frames: docs/notation.md,
// lifecycle rules: docs/writing-plugins.md.
#pragma once

#include "opspace/plugin/param_table.hpp"
#include "opspace/plugin/potential.hpp"

class @CLASS@ final : public opspace::NullSpacePotential {
 public:
  /// The parameters as configure() keeps them.
  struct Config {
    double kv = 1.0;  ///< N m s/rad
  };
  // What a scenario may set under `potentials: [{name: @NAME@, params: {...}}]`, declared once:
  // each entry is the schema line the host checks (key, type, range; `opspace plugins
  // --describe` prints it) and the Config field its value goes to.
  static const opspace::ParamTable<Config>& params();
  static opspace::ParamSchema schema() { return params().schema(); }

  // Once, before the run: read the parameters, size workspaces. The only place that may
  // allocate (or throw opspace::ConfigError for a bad combination of parameters).
  void configure(const opspace::Params& p, const opspace::Model& model) override;

  // Before the run starts: forget what earlier cycles left.
  void reset() override {}

  // Every control cycle: no allocation, no exception, no I/O. Gamma0 (N m) must be finite and
  // continuous in the state (blend any activation in and out).
  void compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) override;

 private:
  Config c_;
};
)tpl";

const char* const kPotentialSource = R"tpl(#include "@NAME@.hpp"

const opspace::ParamTable<@CLASS@::Config>& @CLASS@::params() {
  static const auto t = opspace::ParamTable<Config>().real(
      "kv", 1.0, "N m s/rad", 0.0, 1e3, "Joint damping", &Config::kv);
  return t;
}

void @CLASS@::configure(const opspace::Params& p, const opspace::Model& /*model*/) {
  c_ = params().read(p);
}

void @CLASS@::compute(const opspace::PotentialInput& in, opspace::Vec6& gamma0) {
  gamma0 = -c_.kv * in.data.qd;
}
)tpl";

const char* const kPotentialRegister = R"tpl(#include "@NAME@.hpp"
#include "opspace/plugin/register.hpp"

// The one registration line: class, name (= the file name opspace_@NAME@.so), version, description.
OPSPACE_REGISTER_POTENTIAL(@CLASS@, "@NAME@", "0.1.0", "TODO: what @NAME@ does")
)tpl";

const char* const kPotentialTest =
    R"tpl(// @NAME@'s own test (GoogleTest; opspace_add_plugin's TESTS builds it with @NAME@.cpp). It
// checks the parameters; add the potential's behaviour at chosen states here.
#include <gtest/gtest.h>

#include "@NAME@.hpp"

TEST(@CLASS@, SchemaAndDefaultsAreTheTable) {
  const opspace::ParamSchema s = @CLASS@::schema();
  ASSERT_EQ(s.specs().size(), 1u);
  EXPECT_EQ(s.specs()[0].name, "kv");
  EXPECT_EQ(@CLASS@::params().read(opspace::defaultParams(s)).kv, 1.0);
}
)tpl";

}  // namespace

const PluginSources& strategySources() {
  static const PluginSources s{kStrategyHeader, kStrategySource, kStrategyRegister, kStrategyTest};
  return s;
}

const PluginSources& potentialSources() {
  static const PluginSources s{kPotentialHeader, kPotentialSource, kPotentialRegister,
                               kPotentialTest};
  return s;
}

}  // namespace opspace::cli
