// The controller's part of one cycle in the order the paper's Section 8 needs: the strategy
// decides from the measured state (what it removes, whether a removed row comes back), the host
// re-anchors the reference if asked, the desired motion is evaluated on the reference in use,
// and only then the strategy computes the torque. So a row that regains weight does so with
// zero PD error, against the new reference, on the very cycle it returns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "opspace/math/trajectory.hpp"
#include "opspace/plugin/strategy.hpp"

namespace opspace {

/// What the strategy input carries besides the state and the desired motion (from the scenario).
struct ControlSettings {
  TaskGains gains;
  NullSpaceCompensation compensation = NullSpaceCompensation::kFull;
  NullSpacePotential* const* potentials = nullptr;
  std::size_t num_potentials = 0;
  double dt = 1e-3;                     ///< Control period (s).
  double restart_min_duration_s = 0.0;  ///< Shortest restart segment (scenario key).
  double safe_hold_kd = 20.0;           ///< safety.fallback_kd_per_s (1/s), for StrategyInput.
};

/// What one cycle produced.
struct ControlCycle {
  StrategyOutput out;
  TaskTarget desired;           ///< The desired motion compute saw (after any re-anchor).
  bool reanchored = false;      ///< The host restarted the reference this cycle.
  const char* threw = nullptr;  ///< "decide" or "compute" if that call threw; then `what`.
  std::string what;
  double us = 0.0;           ///< Time in decide and compute (the re-anchor excluded).
  std::uint64_t allocs = 0;  ///< Heap allocations in them (when counting).
};

/// Paper Section 8, done by the host before the torque: if the decision asks, `current` restarts
/// at t from the pose and twist of the controller's model at the measured state (data: computeAll
/// on q_meas, qd_meas), with the outgoing desired acceleration current.evaluate(t).accel as its
/// initial acceleration (no step in the feed-forward), to the same goal. Returns whether it did.
/// Allocates (a new segment list).
bool reanchorIfNeeded(const StrategyDecision& decision, double t, const Data& data,
                      double min_duration_s, Trajectory& current);

/// The first half of a cycle: decide, reanchorIfNeeded, then cycle.desired = current.evaluate(t)
/// (data: computeAll done at the measured state). False if decide threw (cycle.threw, .what).
bool decideAndReanchor(Strategy& strategy, const Model& model, const Data& data,
                       const ControlSettings& settings, double t, bool count_allocs,
                       Trajectory& current, ControlCycle& cycle);

/// The second half: compute against cycle.desired into cycle.out (what it throws goes to
/// cycle.threw / cycle.what).
void computeTorque(Strategy& strategy, const Model& model, const Data& data,
                   const ControlSettings& settings, double t, bool count_allocs,
                   ControlCycle& cycle);

/// decideAndReanchor, then (if decide did not throw) computeTorque. `count_allocs`: count heap
/// allocations (the process must link opspace_alloc_counter).
void runControlCycle(Strategy& strategy, const Model& model, const Data& data,
                     const ControlSettings& settings, double t, bool count_allocs,
                     Trajectory& current, ControlCycle& cycle);

}  // namespace opspace
