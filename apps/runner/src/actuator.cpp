#include "actuator.hpp"

#include <algorithm>
#include <cstddef>

namespace opspace {

Actuator::Actuator(const Vec6& limits, int delay_cycles)
    : limits_(limits), line_(static_cast<std::size_t>(delay_cycles) + 1, Vec6::Zero()) {}

Vec6 Actuator::apply(const Vec6& tau_cmd) {
  const Vec6 clipped = tau_cmd.cwiseMax(-limits_).cwiseMin(limits_);
  saturated_ = (tau_cmd.cwiseAbs().array() > limits_.array()).any();
  std::rotate(line_.begin(), line_.begin() + 1, line_.end());
  line_.back() = clipped;
  if (first_) std::fill(line_.begin(), line_.end(), clipped);
  first_ = false;
  return line_.front();
}

}  // namespace opspace
