// Singularity-handling strategy plugins: from the model workspace and the desired task motion to
// joint torques, plus diagnostics the host records every cycle.
#pragma once

#include <cstddef>

#include "opspace/plugin/parameters.hpp"
#include "opspace/plugin/potential.hpp"
#include "opspace/plugin/task.hpp"

namespace opspace {

/// How a solve went. kSingular: Lambda^-1 too ill-conditioned to factor (the torque is then the
/// strategy's best effort, e.g. gravity and Coriolis compensation only).
enum class SolveStatus { kOk, kSingular };

/// Whether the torque compensates b + g in full (Gamma = J^T Lambda (F* - J'q') + b + g + N^T G0)
/// or only through the task, as the paper writes it (Gamma = J^T (Lambda F* + mu + p) + N^T G0).
enum class NullSpaceCompensation { kFull, kTaskOnly };

struct StrategyInput {
  const Model& model;
  const Data& data;          ///< computeAll done at the measured state.
  const TaskTarget& desired;
  const TaskGains& gains;
  NullSpaceCompensation compensation;
  NullSpacePotential* const* potentials;  ///< The configured potentials, in config order.
  std::size_t num_potentials;
  double t;  ///< Time since the start of the run (s).
  double dt; ///< Control period (s).
};

struct StrategyOutput {
  Vec6 tau = Vec6::Zero();        ///< Commanded joint torques (N m), before host saturation.
  const char* mode = "osc";       ///< Static string naming the control mode this cycle.
  SingularitySet singular;        ///< What the strategy treats as singular (its own detector).
  int rows_removed = 0;
  int singularity_type = 0;       ///< 0 none, 1 or 2 (Khatib's types; 2 if any type 2 is active).
  double sigma_min = 0.0;         ///< Smallest singular value of the (homogeneous) J it used.
  double damping = 0.0;           ///< lambda^2 used (damped strategies).
  bool restart_trajectory = false;///< Ask the host to restart the trajectory (paper Section 8).
  SolveStatus status = SolveStatus::kOk;
};

/// Lifecycle: configure (the only place that may allocate), reset (before each run), compute
/// (every cycle; must not allocate). Each run is its own process with its own instances.
class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual void configure(const Params& params, const Model& model) = 0;
  virtual void reset() {}
  virtual void compute(const StrategyInput& in, StrategyOutput& out) = 0;
};

}  // namespace opspace
