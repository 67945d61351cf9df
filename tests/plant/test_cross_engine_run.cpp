// A whole ideal scenario in both engines: the same rms and final errors, within the spread that
// a slight perturbation of the initial state makes in one engine (Simbody). Peaks, restarts and
// statuses can move by a cycle and are not compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "opspace/runner/closed_loop.hpp"

namespace opspace {
namespace {

struct Errors {
  double rms_pos_mm, rms_ori_deg, final_pos_mm, final_ori_deg;
};

Errors run(Scenario s) {
  RunOptions o;
  o.write_trace = false;
  const RunMetrics m = runScenario(s, o).metrics;
  return {m.rms_pos_err_mm, m.rms_ori_err_deg, m.final_pos_err_mm, m.final_ori_err_deg};
}

TEST(CrossEngineRun, IdealWristFeasibleGivesTheSameErrors) {
  const Scenario base =
      loadScenario(OPSPACE_SOURCE_DIR "/configs/scenarios/ideal/wrist_feasible.yaml");
  Scenario mujoco = base, perturbed = base;
  mujoco.plant.engine = "mujoco";
  // 1e-6 rad on every joint: the size of state error the Simbody plant's integrator may make in
  // one step at its accuracy 1e-6 (docs/plant.md), i.e. the engines' disagreement allowed.
  perturbed.q0.array() += 1e-6;
  const Errors a = run(base), b = run(mujoco), p = run(perturbed);
  const double ea[] = {a.rms_pos_mm, a.rms_ori_deg, a.final_pos_mm, a.final_ori_deg};
  const double eb[] = {b.rms_pos_mm, b.rms_ori_deg, b.final_pos_mm, b.final_ori_deg};
  const double ep[] = {p.rms_pos_mm, p.rms_ori_deg, p.final_pos_mm, p.final_ori_deg};
  // An exact model converges to round-off: final errors near 1e-11 mm (1e-14 m on poses of about
  // 1 m) in both engines, where the perturbed spread is round-off too. Floor: 100 ulp of the
  // 1 m reach, 2.2e-14 m = 2.2e-11 mm, and of 1 rad, 2.2e-14 rad = 1.3e-12 deg.
  const double floor[] = {2.2e-11, 1.3e-12, 2.2e-11, 1.3e-12};
  const char* const name[] = {"rms_pos_err_mm", "rms_ori_err_deg", "final_pos_err_mm",
                              "final_ori_err_deg"};
  for (int i = 0; i < 4; ++i) {
    const double spread = std::abs(ea[i] - ep[i]);
    EXPECT_LE(std::abs(ea[i] - eb[i]), std::max(spread, floor[i]))
        << name[i] << ": simbody " << ea[i] << ", mujoco " << eb[i] << ", perturbed simbody "
        << ep[i];
    std::printf("%s: simbody %.6g, mujoco %.6g: differ %.2g, perturbed spread %.2g\n", name[i],
                ea[i], eb[i], std::abs(ea[i] - eb[i]), spread);
  }
}

}  // namespace
}  // namespace opspace
