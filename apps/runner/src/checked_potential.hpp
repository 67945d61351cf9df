// A potential wrapped by the host: a non-finite Gamma0 or an exception is recorded with the
// plugin's name (the strategy never sees the NaN: it gets zeros).
#pragma once

#include <exception>
#include <string>

#include "opspace/plugin/potential.hpp"

namespace opspace {

class CheckedPotential final : public NullSpacePotential {
 public:
  CheckedPotential(NullSpacePotential* inner, std::string name) : inner_(inner), name_(std::move(name)) {}
  void configure(const Params&, const Model&) override {}
  void compute(const PotentialInput& in, Vec6& gamma0) override {
    if (status_) {
      gamma0.setZero();
      return;
    }
    try {
      inner_->compute(in, gamma0);
    } catch (const std::exception& e) {
      status_ = "failed";
      what_ = std::string("compute threw: ") + e.what();
      gamma0.setZero();
      return;
    }
    if (!gamma0.allFinite()) {
      status_ = "diverged";
      what_ = "compute returned a non-finite Gamma0";
      gamma0.setZero();
    }
  }
  bool failed() const { return status_ != nullptr; }
  const char* status() const { return status_; }
  const std::string& name() const { return name_; }
  const std::string& what() const { return what_; }

 private:
  NullSpacePotential* inner_;
  std::string name_;
  const char* status_ = nullptr;
  std::string what_;
};

}  // namespace opspace
