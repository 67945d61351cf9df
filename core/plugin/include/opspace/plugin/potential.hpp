// Null-space potential plugins: a joint torque Gamma0 that the strategy projects through N^T.
#pragma once

#include "opspace/plugin/parameters.hpp"
#include "opspace/plugin/task.hpp"

namespace opspace {

struct PotentialInput {
  const Model& model;
  const Data& data;                ///< Model quantities at the measured state (computeAll done).
  const TaskTarget& desired;       ///< Desired task motion this cycle.
  const Vec6& task_accel;          ///< F*: the commanded task acceleration [v'; w'] in {0}.
  const SingularitySet& singular;  ///< Active singularities and degenerate directions.
  double t;                        ///< Time since the start of the run (s).
};

/// Lifecycle: configure (the only place that may allocate), reset (before each run), compute
/// (every cycle; must not allocate or throw on valid input).
class NullSpacePotential {
 public:
  virtual ~NullSpacePotential() = default;
  virtual void configure(const Params& params, const Model& model) = 0;
  virtual void reset() {}
  /// Writes Gamma0 (N m, 6). Must be continuous in the state (blend activations in and out).
  virtual void compute(const PotentialInput& in, Vec6& gamma0) = 0;
};

}  // namespace opspace
