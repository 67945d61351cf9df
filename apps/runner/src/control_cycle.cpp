// The controller's part of one cycle: decide, re-anchor (paper Section 8), evaluate, compute.
#include "opspace/runner/control_cycle.hpp"

#include <chrono>
#include <exception>

#include "opspace/math/alloc_counter.hpp"

namespace opspace {

namespace {

/// Time and heap allocations summed over the spans between start() and stop().
class Meter {
 public:
  explicit Meter(bool counting) : counting_(counting) {}
  void start() {
    a0_ = counting_ ? allocationCount() : 0;
    t0_ = std::chrono::steady_clock::now();
  }
  void stop(ControlCycle& c) const {
    c.us +=
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0_).count();
    if (counting_) c.allocs += allocationCount() - a0_;
  }

 private:
  bool counting_;
  std::uint64_t a0_ = 0;
  std::chrono::steady_clock::time_point t0_;
};

/// Runs one strategy call; what it throws goes to cycle.threw / cycle.what. False if it threw.
template <class Call>
bool guarded(const char* name, ControlCycle& cycle, Call&& call) {
  try {
    call();
    return true;
  } catch (const std::exception& e) {
    cycle.what = e.what();
  } catch (...) {
    cycle.what = "a non-standard exception";
  }
  cycle.threw = name;
  return false;
}

}  // namespace

bool reanchorIfNeeded(const StrategyDecision& decision, double t, const Data& data,
                      double min_duration_s, Trajectory& current) {
  if (!decision.reanchor) return false;
  const Vec6 outgoing_accel = current.evaluate(t).accel;
  current = current.restartedFrom(t, data.T_0c, data.twist_0, outgoing_accel, min_duration_s);
  return true;
}

bool decideAndReanchor(Strategy& strategy, const Model& model, const Data& data,
                       const ControlSettings& c, double t, bool count_allocs, Trajectory& current,
                       ControlCycle& cycle) {
  Meter meter(count_allocs);
  StrategyDecision decision;
  meter.start();
  const bool decided = guarded("decide", cycle, [&] {
    strategy.decide(DecisionInput{model, data, t, c.dt}, decision);
  });
  meter.stop(cycle);
  if (decided)
    cycle.reanchored = reanchorIfNeeded(decision, t, data, c.restart_min_duration_s, current);
  cycle.desired = current.evaluate(t);
  return decided;
}

void computeTorque(Strategy& strategy, const Model& model, const Data& data,
                   const ControlSettings& c, double t, bool count_allocs, ControlCycle& cycle) {
  Meter meter(count_allocs);
  const StrategyInput in{model,          data,          cycle.desired,    c.gains,
                         c.compensation, c.potentials,  c.num_potentials, t,
                         c.dt,           c.safe_hold_kd};
  meter.start();
  guarded("compute", cycle, [&] { strategy.compute(in, cycle.out); });
  meter.stop(cycle);
}

void runControlCycle(Strategy& strategy, const Model& model, const Data& data,
                     const ControlSettings& c, double t, bool count_allocs, Trajectory& current,
                     ControlCycle& cycle) {
  if (decideAndReanchor(strategy, model, data, c, t, count_allocs, current, cycle))
    computeTorque(strategy, model, data, c, t, count_allocs, cycle);
}

}  // namespace opspace
