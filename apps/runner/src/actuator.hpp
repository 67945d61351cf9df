// The plant's side of the command, in one place: the torque limits (the host clips) and the
// scenario's control delay (imperfections.control_delay_cycles). What apply() returns is the
// torque the plant applies this cycle, the one the trace logs as tau_applied.
#pragma once

#include <vector>

#include "opspace/math/types.hpp"

namespace opspace {

class Actuator {
 public:
  Actuator(const Vec6& limits, int delay_cycles);

  /// Clips tau_cmd to +-limits and queues it; returns the clipped command of delay_cycles ago
  /// (before that many cycles, the first one: the line starts full of it).
  Vec6 apply(const Vec6& tau_cmd);
  /// Whether the last command went over a limit.
  bool saturated() const { return saturated_; }

 private:
  Vec6 limits_;
  std::vector<Vec6> line_;  ///< Oldest first; the last is this cycle's clipped command.
  bool first_ = true;
  bool saturated_ = false;
};

}  // namespace opspace
