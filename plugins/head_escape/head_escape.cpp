#include "head_escape.hpp"

namespace opspace::potentials {

namespace {

void headAxes(const Data& data, Vec3& d, Vec3& d_q) {
  const Mat3& R_01 = data.T_0[1].linear();
  d = R_01.col(1);
  d_q = -R_01.col(0);
}

const TypeTwoLock kHeadLockEscape{0,
                                  0,
                                  headAxes,
                                  [](const SingularityMeasures& m) { return m.head_m; },
                                  [](const SingularitySet& set) { return set.head_weight; },
                                  headReachableSense};

EscapeDefaults headDefaults() {
  EscapeDefaults d;
  d.plugin = "head_escape";
  d.measure_unit = "m";
  d.measure_text = "head_m = a2 C2 + a3 C23 + d4 S23";
  d.measure_full = 0.04;
  d.measure_off = 0.07;
  d.need_unit = "m/s^2";
  d.need_min = 0.02;
  d.need_full = 0.2;
  d.kp = 20.0;
  d.kv = 10.0;
  d.direction_key = "turn_direction";
  d.direction = 1;
  d.direction_text =
      "Sense of the q1 turn when the needed motion lies within tie_break_deg of y1 (0: none)";
  d.tie_break_deg = 10.0;
  return d;
}

}  // namespace

HeadEscape::HeadEscape() : TypeTwoEscape(kHeadLockEscape, params()) {}

const ParamTable<EscapeConfig>& HeadEscape::params() {
  static const ParamTable<EscapeConfig> t = escapeParams(headDefaults());
  return t;
}

}  // namespace opspace::potentials
