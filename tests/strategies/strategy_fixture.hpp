// Helpers of the strategy tests: PUMA poses from the closed forms of eq. 6, states, a hand-made
// StrategyInput, a test potential, and the strategies built from their schemas.
#pragma once

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "opspace/math/collapse.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/singularity_detector.hpp"
#include "osc_plain.hpp"
#include "puma_fixture.hpp"
#include "row_collapse.hpp"
#include "svd_collapse.hpp"

namespace opspace::test {

inline const Model& pumaModel() {
  static const Model m(puma());
  return m;
}

/// Head lock for a given q2: a3 C23 + d4 S23 = -a2 C2 (eq. 6, Section 5), solved for q3 with
/// a3 cos(phi) + d4 sin(phi) = R sin(phi + psi), R = hypot(a3, d4), psi = atan2(a3, d4).
inline double headLockQ3(const Model& m, double q2) {
  const double R = std::hypot(pumaLengths(m).a3, pumaLengths(m).d4),
               psi = std::atan2(pumaLengths(m).a3, pumaLengths(m).d4);
  return std::asin(-pumaLengths(m).a2 * std::cos(q2) / R) - psi - q2;
}
/// Elbow lock: d4 C3 - a3 S3 = 0, q3 = atan2(d4, a3) (92.68 deg).
inline double elbowLockQ3(const Model& m) {
  return std::atan2(pumaLengths(m).d4, pumaLengths(m).a3);
}

struct Pose {
  std::string name;
  Vec6 q;
  unsigned expected;  // SingularityFlag bits singular at q
};

/// Singular poses built from the closed forms; the other measures are away from zero.
inline std::vector<Pose> singularPoses() {
  const Model& m = pumaModel();
  const double qe = elbowLockQ3(m), q2h = -0.3;
  Vec6 head, elbow, wrist, wrist_elbow, wrist_head, head_elbow;
  head << 0.4, q2h, headLockQ3(m, q2h), 0.5, 0.8, -0.3;
  elbow << 0.4, -0.6, qe, 0.5, 0.8, -0.3;
  wrist << 0.4, -0.6, 1.2, 0.5, 0.0, -0.3;
  wrist_elbow << 0.4, -0.6, qe, 0.5, 0.0, -0.3;
  wrist_head << 0.4, q2h, headLockQ3(m, q2h), 0.5, 0.0, -0.3;
  head_elbow << 0.4, -M_PI / 2, qe, 0.5, 0.8, -0.3;  // C2 = 0 at the stretch: both
  return {{"head", head, kHeadLock},
          {"elbow", elbow, kElbowLock},
          {"wrist", wrist, kWristLock},
          {"wrist_elbow", wrist_elbow, kWristLock | kElbowLock},
          {"wrist_head", wrist_head, kWristLock | kHeadLock},
          {"head_elbow", head_elbow, kHeadLock | kElbowLock}};
}

/// Random state whose three measures are well beyond the default exit thresholds.
inline Vec6 regularQ(std::mt19937& rng) {
  const Model& m = pumaModel();
  for (;;) {
    const Vec6 q = randomVec6(rng, M_PI);
    const SingularityMeasures s = computeSingularityMeasures(m, q);
    if (std::abs(s.head_m) > 0.15 && std::abs(s.elbow_m) > 0.12 && std::abs(s.wrist) > 0.4)
      return q;
  }
}

/// A target near the current pose, with random twist and acceleration.
inline TaskTarget randomTarget(std::mt19937& rng, const Data& d) {
  TaskTarget t;
  const Vec6 e = randomVec6(rng, 0.1);
  t.pose = d.T_0c;
  t.pose.translation() += e.head<3>();
  t.pose.linear() =
      Eigen::AngleAxisd(e.tail<3>().norm(), e.tail<3>().normalized()).toRotationMatrix() *
      d.T_0c.linear();
  t.twist = randomVec6(rng, 0.5);
  t.accel = randomVec6(rng, 1.0);
  return t;
}

/// Test potential: a joint spring-damper to q_ref, plus a term in the task command F* and the
/// wrist weight so that every input the strategy hands over is used.
class TestPotential final : public NullSpacePotential {
 public:
  void configure(const Params&, const Model&) override {}
  void compute(const PotentialInput& in, Vec6& gamma0) override {
    gamma0 = -30.0 * (in.data.q - q_ref) - 5.0 * in.data.qd;
    gamma0[3] += 2.0 * in.task_accel[3] + 3.0 * in.singular.wrist_weight;
  }
  Vec6 q_ref = (Vec6() << 0.1, -0.4, 1.0, 0.2, 0.6, 0.0).finished();
};

/// Everything a StrategyInput points to.
struct Cycle {
  explicit Cycle(const Vec6& q, const Vec6& qd) : data(pumaModel()) {
    computeAll(pumaModel(), data, q, qd);
    target.pose = data.T_0c;
  }
  StrategyInput input(NullSpaceCompensation comp = NullSpaceCompensation::kFull) const {
    return StrategyInput{pumaModel(), data, target, gains, comp, potentials, 1, 0.0, 1e-3, 20.0};
  }
  Data data;
  TaskTarget target;
  TaskGains gains;
  TestPotential potential;
  NullSpacePotential* potentials[1] = {&potential};
};

/// A configured strategy from its schema's defaults plus `overrides`.
template <class S>
std::unique_ptr<Strategy> makeStrategy(
    std::vector<std::pair<std::string, ParamValue>> overrides = {}) {
  Params p = defaultParams(S::schema());
  for (auto& [k, v] : overrides) p.set(k, v);
  auto s = std::make_unique<S>();
  s->configure(p, pumaModel());
  return s;
}

inline std::unique_ptr<Strategy> makeOscPlain() {
  return makeStrategy<strategies::OscPlain>();
}

inline Mat6 blockRotation(const Mat3& R) {  // diag(R^T, R^T): J_0 -> J in the frame of R
  Mat6 T = Mat6::Zero();
  T.topLeftCorner<3, 3>() = R.transpose();
  T.bottomRightCorner<3, 3>() = R.transpose();
  return T;
}

}  // namespace opspace::test
