// row_collapse: the paper's strategy (Sections 5-8). The PUMA detector of eq. 6 picks the active
// singularities; their analytic degenerate directions (y of {1}, x_B, rotation about x of {4})
// are removed from J_0, F* and J'q' in the rotated frame of eq. 12-13 (core/collapse.hpp); OSC
// on the remaining rows, potentials through the null space of the collapsed J, and a re-anchor of
// the reference, decided before the torque, on every change of the active set: when a removed
// row regains weight and when a lock becomes active (Section 8).
#pragma once

#include "opspace/math/collapse.hpp"
#include "opspace/plugin/detector_params.hpp"
#include "opspace/plugin/strategy_util.hpp"
#include "opspace/puma/singularity_detector.hpp"

namespace opspace::strategies {

class RowCollapse final : public Strategy {
 public:
  /// Its analytic directions and measures assume the PUMA's structure (the host checks it).
  static constexpr const char* kRequires = "puma_geometry";
  struct Config {
    SingularityDetectorConfig detector;
    bool blend = false;
    double blend_damping = 1.0;
    bool restart_on_exit = true, restart_on_entry = true;
    OscFallback fallback;
    bool report_sigma = false;
    double sigma_length_m = 0.5;
  };
  static const ParamTable<Config>& params();
  static ParamSchema schema() { return params().schema(); }
  void configure(const Params& params, const Model& model) override;
  void reset() override;
  void decide(const DecisionInput& in, StrategyDecision& decision) override;
  void compute(const StrategyInput& in, StrategyOutput& out) override;

 private:
  SingularityDetector detector_;
  SingularitySet singular_;  // decide's detector state, used by compute
  CollapseSpec spec_;
  CollapseWorkspace ws_;
  Config c_;
};

}  // namespace opspace::strategies
