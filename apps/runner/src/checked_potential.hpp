// A potential wrapped by the host: a non-finite Gamma0 or an exception is recorded with the
// plugin's name (the strategy never sees the NaN: it gets zeros). Its compute time per cycle is
// kept, so that a cycle over the compute budget can name the potential that took it.
#pragma once

#include <chrono>
#include <exception>
#include <string>

#include "opspace/plugin/potential.hpp"
#include "opspace/runner/metrics.hpp"

namespace opspace {

class CheckedPotential final : public NullSpacePotential {
 public:
  CheckedPotential(NullSpacePotential* inner, std::string name)
      : inner_(inner), name_(std::move(name)) {}
  void configure(const Params&, const Model&) override {}
  void compute(const PotentialInput& in, Vec6& gamma0) override {
    if (status_) {
      gamma0.setZero();
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
      inner_->compute(in, gamma0);
    } catch (const std::exception& e) {
      addTime(t0);
      status_ = kRunFailed;
      what_ = std::string("compute threw: ") + e.what();
      gamma0.setZero();
      return;
    } catch (...) {
      addTime(t0);
      status_ = kRunFailed;
      what_ = "compute threw a non-standard exception";
      gamma0.setZero();
      return;
    }
    addTime(t0);
    if (!gamma0.allFinite()) {
      status_ = kRunDiverged;
      what_ = "compute returned a non-finite Gamma0";
      gamma0.setZero();
    }
  }
  /// Called by the host at the start of each cycle.
  void startCycle() { cycle_us_ = 0.0; }
  /// Time spent in this potential's compute since startCycle().
  double cycleUs() const { return cycle_us_; }
  bool failed() const { return status_ != RunFlag{}; }
  RunFlag status() const { return status_; }
  const std::string& name() const { return name_; }
  const std::string& what() const { return what_; }

 private:
  NullSpacePotential* inner_;
  std::string name_;
  RunFlag status_{};  ///< kRunFailed or kRunDiverged once it failed.
  std::string what_;
  double cycle_us_ = 0.0;

  void addTime(std::chrono::steady_clock::time_point t0) {
    cycle_us_ +=
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
};

}  // namespace opspace
