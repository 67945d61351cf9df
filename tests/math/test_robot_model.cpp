// The controller's model against independent truth: hand-derived poses, finite differences of
// forward kinematics and energy, and the paper's closed forms (eq. 6-9).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "opspace/math/robot_model.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

using test::puma;
using test::randomVec6;

constexpr double a2 = 0.4318, a3 = -0.0203, d2 = 0.2435, d3 = -0.0934, d4 = 0.4331;

Vec3 wristAt(const Vec6& q) {
  const Model model(puma());
  Data data(model);
  computeForwardKinematics(model, data, q);
  return data.T_0c.translation();
}

// Hand derivation (docs/robot-description.md): at q = 0 frames {2}, {3} have x along x0 and z
// along y0, frame {4} has z along z0, so p_04 = (a2 + a3, d2 + d3, d4).
TEST(ForwardKinematics, NamedPosesMatchHandDerivedWristCentre) {
  const Vec6 qz = puma().pose("qz"), qr = puma().pose("qr"), qs = puma().pose("qstretch");
  EXPECT_LT((wristAt(qz) - Vec3(a2 + a3, d2 + d3, d4)).norm(), 1e-12);
  // qr: arm up, C2 = 0, S2 = -1, q2 + q3 = 0: p = (a3, d2 + d3, a2 + d4).
  EXPECT_LT((wristAt(qr) - Vec3(a3, d2 + d3, a2 + d4)).norm(), 1e-12);
  // qstretch: q2 + q3 = 90 deg: p = (a2 + d4, d2 + d3, -a3).
  EXPECT_LT((wristAt(qs) - Vec3(a2 + d4, d2 + d3, -a3)).norm(), 1e-12);
}

// p_0 = Rz(q1) [a2 C2 + a3 C23 + d4 S23, d2 + d3, -a2 S2 - a3 S23 + d4 C23]^T (in {1}).
TEST(ForwardKinematics, RandomPosesMatchClosedForm) {
  std::mt19937 rng(1);
  for (int k = 0; k < 50; ++k) {
    const Vec6 q = randomVec6(rng, M_PI);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
    const Vec3 p1(a2 * c2 + a3 * c23 + d4 * s23, d2 + d3, -a2 * s2 - a3 * s23 + d4 * c23);
    const Vec3 p0 = Eigen::AngleAxisd(q[0], Vec3::UnitZ()) * p1;
    EXPECT_LT((wristAt(q) - p0).norm(), 1e-12);
  }
}

TEST(Jacobian, MatchesCentralDifferencesOfForwardKinematics) {
  const Model model(puma());
  Data data(model), probe(model);
  std::mt19937 rng(2);
  const double h = 1e-6;
  for (int k = 0; k < 30; ++k) {
    const Vec6 q = randomVec6(rng, M_PI);
    computeForwardKinematics(model, data, q);
    computeJacobian(model, data);
    for (int j = 0; j < 6; ++j) {
      Vec6 qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      computeForwardKinematics(model, probe, qp);
      const Iso3 Tp = probe.T_0c;
      computeForwardKinematics(model, probe, qm);
      const Iso3 Tm = probe.T_0c;
      const Vec3 v = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::AngleAxisd dR(Tp.linear() * Tm.linear().transpose());
      const Vec3 w = dR.axis() * dR.angle() / (2 * h);
      EXPECT_LT(Vec3(data.J_0.block<3, 1>(0, j) - v).norm(), 1e-8) << "column " << j;
      EXPECT_LT(Vec3(data.J_0.block<3, 1>(3, j) - w).norm(), 1e-8) << "column " << j;
    }
    // Control point at the wrist centre: J12 = 0 (paper, below eq. 5).
    EXPECT_LT((data.J_0.topRightCorner<3, 3>()).norm(), 1e-14);
  }
}

TEST(Jacobian, JdotQdotMatchesFiniteDifferenceAlongTheMotion) {
  const Model model(puma());
  Data data(model), probe(model);
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (int k = 0; k < 30; ++k) {
    const Vec6 q = randomVec6(rng, M_PI), qd = randomVec6(rng, 2.0);
    computeAll(model, data, q, qd);
    computeForwardKinematics(model, probe, q + h * qd);
    computeJacobian(model, probe);
    const Mat6 Jp = probe.J_0;
    computeForwardKinematics(model, probe, q - h * qd);
    computeJacobian(model, probe);
    const Vec6 fd = (Jp - probe.J_0) / (2 * h) * qd;
    EXPECT_LT((data.Jdot_qdot_0 - fd).norm(), 1e-6 * (1 + fd.norm()));
  }
}

// Eq. 6 (with the erratum): det(J11) = -a2 (d4 C3 - a3 S3)(a2 C2 + a3 C23 + d4 S23), det(J22) =
// -S5.
TEST(Singularity, DeterminantsMatchEquation6) {
  const Model model(puma());
  Data data(model);
  std::mt19937 rng(4);
  for (int k = 0; k < 50; ++k) {
    const Vec6 q = randomVec6(rng, M_PI);
    computeForwardKinematics(model, data, q);
    computeJacobian(model, data);
    const double c2 = std::cos(q[1]), c3 = std::cos(q[2]), s3 = std::sin(q[2]);
    const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
    const double det11 = -a2 * (d4 * c3 - a3 * s3) * (a2 * c2 + a3 * c23 + d4 * s23);
    const double det_top = data.J_0.topLeftCorner<3, 3>().determinant();
    EXPECT_NEAR(det_top, det11, 1e-12);
    const double det_bottom = data.J_0.bottomRightCorner<3, 3>().determinant();
    EXPECT_NEAR(det_bottom, -std::sin(q[4]), 1e-12);
    const SingularityMeasures m = computeSingularityMeasures(model, q);
    EXPECT_NEAR(-a2 * m.elbow_m * m.head_m, det11, 1e-12);
    EXPECT_NEAR(m.wrist, std::sin(q[4]), 1e-15);
  }
}

Mat6 inFrame(const Mat3& R, const Mat6& J) {
  Mat6 B = Mat6::Zero();
  B.topLeftCorner<3, 3>() = R.transpose();
  B.bottomRightCorner<3, 3>() = R.transpose();
  return B * J;
}

// Eq. 7: at head lock the second row (y of {1}) of the top half of ^1J is zero.
TEST(Singularity, HeadLockZeroesSecondRowInFrame1) {
  const Model model(puma());
  Data data(model);
  std::mt19937 rng(5);
  const double R = std::hypot(a3, d4), phi = std::atan2(d4, a3);
  for (int k = 0; k < 20; ++k) {
    Vec6 q = randomVec6(rng, 1.2);
    // a3 C23 + d4 S23 = R cos(q23 - phi) = -a2 C2.
    q[2] = phi + std::acos(-a2 * std::cos(q[1]) / R) - q[1];
    computeForwardKinematics(model, data, q);
    computeJacobian(model, data);
    ASSERT_NEAR(computeSingularityMeasures(model, q).head_m, 0.0, 1e-12);
    const Mat6 J1 = inFrame(data.T_0[1].linear(), data.J_0);
    EXPECT_LT(J1.row(1).norm(), 1e-12) << J1;
    EXPECT_GT(J1.row(0).norm(), 1e-3);
  }
}

// Eq. 8-9: at q5 = 0 the fourth row of ^4J has zeros in its last three entries.
TEST(Singularity, WristLockZeroesFourthRowTailInFrame4) {
  const Model model(puma());
  Data data(model);
  std::mt19937 rng(6);
  for (int k = 0; k < 20; ++k) {
    Vec6 q = randomVec6(rng, M_PI);
    q[4] = 0.0;
    computeForwardKinematics(model, data, q);
    computeJacobian(model, data);
    const Mat6 J4 = inFrame(data.T_0[4].linear(), data.J_0);
    const double tail = J4.block<1, 3>(3, 3).norm();
    EXPECT_LT(tail, 1e-12) << J4;
    // Eq. 9: ^4J22 = [0 0 0; 0 1 0; 1 0 1].
    Mat3 expected;
    expected << 0, 0, 0, 0, 1, 0, 1, 0, 1;
    EXPECT_LT(Mat3(J4.bottomRightCorner<3, 3>() - expected).norm(), 1e-12);
  }
}

// Eq. 10-11: at elbow lock the first row of the top half of ^BJ is zero, and x_B points from the
// base origin to the wrist centre (up to sign).
TEST(Singularity, ElbowLockZeroesFirstRowInFrameB) {
  const Model model(puma());
  Data data(model);
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) {
    Vec6 q = randomVec6(rng, M_PI);
    q[2] = std::atan2(d4, a3);  // d4 C3 - a3 S3 = 0
    computeForwardKinematics(model, data, q);
    computeJacobian(model, data);
    const double beta = std::atan((d2 + d3) / (a2 + a3 * std::cos(q[2]) + d4 * std::sin(q[2])));
    const Mat3& R2 = data.T_0[2].linear();
    const Vec3 xB = std::cos(beta) * R2.col(0) + std::sin(beta) * R2.col(2);
    EXPECT_LT((xB.transpose() * data.J_0.topRows<3>()).norm(), 1e-12);
    const Vec3 radial = data.T_0c.translation().normalized();
    EXPECT_NEAR(std::abs(radial.dot(xB)), 1.0, 1e-12);
  }
}

TEST(Dynamics, MassMatrixSymmetricPositiveDefiniteWithArmature) {
  const Model model(puma());
  Data data(model);
  std::mt19937 rng(8);
  for (int k = 0; k < 30; ++k) {
    computeAll(model, data, randomVec6(rng, M_PI), Vec6::Zero());
    EXPECT_LT((data.A - data.A.transpose()).norm(), 1e-14);
    EXPECT_EQ(data.A_llt.info(), Eigen::Success);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6>(data.A).eigenvalues()[0], 0.1);
  }
  // The armature dominates the wrist: A55 about G5^2 Jm5 = 0.1811 plus link inertia.
  EXPECT_NEAR(model.armature[4], 71.923 * 71.923 * 35e-6, 1e-12);
}

// g = dV/dq with V = -sum m_i g0 . c_i, by central differences.
TEST(Dynamics, GravityIsGradientOfPotentialEnergy) {
  const Model model(puma());
  Data data(model), probe(model);
  auto potential = [&](const Vec6& q) {
    computeForwardKinematics(model, probe, q);
    double V = 0;
    for (int i = 0; i < 6; ++i)
      V -= model.joints[static_cast<std::size_t>(i)].mass_kg *
           model.gravity.dot(probe.c[static_cast<std::size_t>(i)]);
    return V;
  };
  std::mt19937 rng(9);
  const double h = 1e-6;
  for (int k = 0; k < 20; ++k) {
    const Vec6 q = randomVec6(rng, M_PI);
    computeAll(model, data, q, Vec6::Zero());
    for (int j = 0; j < 6; ++j) {
      Vec6 qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      EXPECT_NEAR(data.g[j], (potential(qp) - potential(qm)) / (2 * h), 1e-6);
    }
  }
}

// Lagrange: b = A' q' - 1/2 d/dq (q'^T A q'), with A' and dA/dq by central differences of A.
TEST(Dynamics, CoriolisMatchesLagrangeFromMassMatrixDerivatives) {
  const Model model(puma());
  Data data(model), probe(model);
  auto massAt = [&](const Vec6& q) {
    computeAll(model, probe, q, Vec6::Zero());
    return Mat6(probe.A);
  };
  std::mt19937 rng(10);
  const double h = 1e-6;
  for (int k = 0; k < 20; ++k) {
    const Vec6 q = randomVec6(rng, M_PI), qd = randomVec6(rng, 2.0);
    computeAll(model, data, q, qd);
    const Mat6 Adot = (massAt(q + h * qd) - massAt(q - h * qd)) / (2 * h);
    Vec6 expected = Adot * qd;
    for (int i = 0; i < 6; ++i) {
      Vec6 qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Mat6 dA = (massAt(qp) - massAt(qm)) / (2 * h);
      expected[i] -= 0.5 * qd.dot(dA * qd);
    }
    EXPECT_LT((data.b - expected).norm(), 1e-6 * (1 + expected.norm()))
        << data.b.transpose() << "\n"
        << expected.transpose();
  }
}

TEST(Dynamics, InverseDynamicsIsAqddPlusBPlusG) {
  const Model model(puma());
  Data data(model);
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    const Vec6 q = randomVec6(rng, M_PI), qd = randomVec6(rng, 2.0), qdd = randomVec6(rng, 5.0);
    computeAll(model, data, q, qd);
    const Vec6 expected = data.A * qdd + data.b + data.g;
    EXPECT_LT((computeInverseDynamics(model, data, qd, qdd) - expected).norm(), 1e-10);
  }
}

}  // namespace
}  // namespace opspace
