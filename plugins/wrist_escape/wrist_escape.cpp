#include "wrist_escape.hpp"

namespace opspace::potentials {

namespace {

void wristAxes(const Data& data, Vec3& d, Vec3& d_q) {
  const Mat3& R_04 = data.T_0[4].linear();
  d = R_04.col(0);
  d_q = R_04.col(1);
}

// Both senses of the rotation about x4 leave the lock: no reachable-sense restriction.
const TypeTwoLock kWristLockEscape{3,
                                   3,
                                   wristAxes,
                                   [](const SingularityMeasures& m) { return m.wrist; },
                                   [](const SingularitySet& set) { return set.wrist_weight; },
                                   nullptr};

EscapeDefaults wristDefaults() {
  EscapeDefaults d;
  d.plugin = "wrist_escape";
  d.measure_unit = "";
  d.measure_text = "S5";
  d.measure_full = 0.10;
  d.measure_off = 0.17;
  d.need_unit = "rad/s^2";
  d.need_min = 0.05;
  d.need_full = 0.5;
  d.kp = 5.0;
  d.kv = 2.0;
  d.direction_key = "turn_direction";
  d.direction = 1;
  d.direction_text =
      "Sense of the q4 turn when the needed rotation lies within tie_break_deg of x4 (0: none)";
  d.tie_break_deg = 10.0;
  return d;
}

}  // namespace

WristEscape::WristEscape() : TypeTwoEscape(kWristLockEscape, params()) {}

const ParamTable<EscapeConfig>& WristEscape::params() {
  static const ParamTable<EscapeConfig> t = escapeParams(wristDefaults());
  return t;
}

}  // namespace opspace::potentials
