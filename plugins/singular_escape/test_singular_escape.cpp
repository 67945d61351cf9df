// singular_escape against independent truth: its derivatives against central differences of the
// model's Jacobian; the same torque for any signs and basis of the singular vectors; on the PUMA
// the null motion in the sense of the built-in wrist_escape, elbow_escape and head_escape when
// the path needs the lost direction, none when it does not or when it points past a boundary; a tie
// broken by the bias; loads and drives on an arm without the PUMA geometry; N^T Gamma0 inside
// svd_collapse leaves the kept task rows unaccelerated; compute allocates nothing.
#include <cstdio>
#include <random>
#include <vector>

#include "baseline_fixture.hpp"
#include "opspace/config/robot_file.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "potential_fixture.hpp"
#include "singular_escape.hpp"

namespace opspace {
namespace {

using potentials::SingularEscape;
using test::PotScene;

const Model& offsetArm() {  // no spherical wrist: a_4 = 5 cm (as test_joint_fallback.cpp)
  static const Model m([] {
    RobotDescription d = test::puma();
    d.joints[4].a_m = 0.05;
    return d;
  }());
  return m;
}

// The UR5e's kinematics (UR's published DH: d1 0.1625, a2 -0.425, a3 -0.3922, d4 0.1333,
// d5 0.0997, d6 0.0996 m, alpha1 = alpha4 = 90 deg, alpha5 = -90 deg) in Craig's modified DH
// (alpha_{i-1}, a_{i-1}, d_i of joint i: the standard table shifted by one row, exact since
// a6 = alpha6 = 0), on the PUMA's links and friction, ranges +-360 deg: an arm with a wrist that
// is not spherical at {4} and no PUMA geometry. det J = a2 a3 s3 s5 (a2 c2 + a3 c23 + d5 s234).
const Model& urArm() {
  static const Model m([] {
    RobotDescription d = test::puma();
    const double alpha[6] = {0, M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2};
    const double a[6] = {0, 0, -0.425, -0.3922, 0, 0};
    const double dd[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
    for (std::size_t i = 0; i < 6; ++i) {
      d.joints[i].alpha_rad = alpha[i];
      d.joints[i].a_m = a[i];
      d.joints[i].d_m = dd[i];
      d.joints[i].q_min_rad = -2.0 * M_PI;
      d.joints[i].q_max_rad = 2.0 * M_PI;
    }
    d.name = "ur5e_kinematics";
    return d;
  }());
  return m;
}

Mat6 homogeneous(double L) {
  Mat6 H = Mat6::Identity();
  H.topLeftCorner<3, 3>() /= L;
  return H;
}

Mat6 jacobianAt(const Model& m, const Vec6& q) {
  Data d(m);
  computeForwardKinematics(m, d, q);
  computeJacobian(m, d);
  return d.J_0;
}

std::unique_ptr<SingularEscape> makeEscape(const Model& m, const std::string& yaml = "") {
  auto p = std::make_unique<SingularEscape>();
  p->configure(yaml.empty() ? defaultParams(SingularEscape::schema())
                            : test::resolveFor("singular_escape", yaml),
               m);
  return p;
}

Vec6 wristQ(double q5) {
  return (Vec6() << 0.3, -0.5, 1.2, 0.4, q5, -0.6).finished();
}
double elbowQ3() {
  const PumaLengths l = pumaLengths(test::pumaModel());
  return std::atan2(l.d4, l.a3);
}
Vec6 elbowQ(double bend) {
  return (Vec6() << 0.4, -0.6, elbowQ3() + bend, 0.5, 0.8, -0.3).finished();
}

// F* and the path's acceleration both n (6-vector [v'; w'] in {0}).
void need(PotScene& s, const Vec6& n) {
  s.accel = n;
  s.desired.accel = n;
}
Vec6 rotation(const Vec3& w) {
  return (Vec6() << Vec3::Zero(), w).finished();
}
Vec6 translation(const Vec3& v) {
  return (Vec6() << v, Vec3::Zero()).finished();
}

// The null vector of H J_0 (smallest singular value) at the scene's state.
Vec6 nullVector(const PotScene& s) {
  const Eigen::JacobiSVD<Mat6> svd(homogeneous(0.5) * s.data.J_0, Eigen::ComputeFullV);
  return svd.matrixV().col(5);
}

TEST(SingularEscape, JacobianDerivativeMatchesCentralDifferences) {
  std::mt19937 rng(3);
  const double h = 1e-6;
  for (const Model* m : {&test::pumaModel(), &offsetArm()}) {
    for (int n = 0; n < 10; ++n) {
      const Vec6 q = test::randomVec6(rng, M_PI);
      const Mat6 J = jacobianAt(*m, q);
      for (int k = 0; k < kDof; ++k) {
        const Vec6 dq = h * Vec6::Unit(k);
        const Mat6 fd = (jacobianAt(*m, q + dq) - jacobianAt(*m, q - dq)) / (2.0 * h);
        Mat6 dJ;
        potentials::jacobianDerivative(J, k, dJ);
        EXPECT_LT((dJ - fd).cwiseAbs().maxCoeff(), 1e-8) << "k " << k;
      }
    }
  }
}

// grad h and the null motion's task acceleration c against central differences of h and of
// J_0 d computed from the model's Jacobian at perturbed q.
TEST(SingularEscape, GradientAndNullAccelerationMatchCentralDifferences) {
  std::mt19937 rng(5);
  const Mat6 H = homogeneous(0.5);
  const double h = 1e-6, eps = 0.01;
  for (const Model* m : {&test::pumaModel(), &offsetArm()}) {
    for (int n = 0; n < 20; ++n) {
      const Vec6 q = test::randomVec6(rng, M_PI);
      const Vec6 e = test::randomVec6(rng, 1.0).normalized();
      const Vec6 d = test::randomVec6(rng, 1.0).normalized();
      const Mat6 J = jacobianAt(*m, q);
      const Vec6 g = potentials::alignmentGradient(J, H, e, eps);
      for (int k = 0; k < kDof; ++k) {
        const Vec6 dq = h * Vec6::Unit(k);
        const double fd = (potentials::alignment(jacobianAt(*m, q + dq), H, e, eps) -
                           potentials::alignment(jacobianAt(*m, q - dq), H, e, eps)) /
                          (2.0 * h);
        EXPECT_NEAR(g[k], fd, 1e-7) << "k " << k;
      }
      const Vec6 fd_c = H * (jacobianAt(*m, q + h * d) - jacobianAt(*m, q - h * d)) * d / (2.0 * h);
      EXPECT_LT((potentials::nullAcceleration(J, H, d) - fd_c).cwiseAbs().maxCoeff(), 1e-7);
    }
  }
}

// Flipped singular vectors (u_i, v_i -> -u_i, -v_i) and, at the double zero of head + elbow
// lock (J11 of rank 1), any rotation of the pair: the same torque.
TEST(SingularEscape, SameTorqueForAnySignsAndBasisOfTheSingularVectors) {
  const Model& m = test::pumaModel();
  auto p = makeEscape(m);
  PotScene s;
  const Vec6 q_double = (Vec6() << 0.4, -M_PI / 2, elbowQ3(), 0.5, 0.8, -0.3).finished();
  for (const Vec6& q : {wristQ(0.0), wristQ(0.02), elbowQ(0.01), q_double}) {
    s.setState(q, Vec6::Constant(0.1));
    need(s, (Vec6() << -1.0, 0.5, 0.3, 1.5, -0.4, 0.8).finished());
    const Eigen::JacobiSVD<Mat6> svd(homogeneous(0.5) * s.data.J_0,
                                     Eigen::ComputeFullU | Eigen::ComputeFullV);
    Vec6 g0, g1;
    p->reset();
    p->computeFrom(s.input(), svd.singularValues(), svd.matrixU(), svd.matrixV(), g0);
    Mat6 U = svd.matrixU(), V = svd.matrixV();
    for (int i : {0, 3, 5}) {
      U.col(i) *= -1.0;
      V.col(i) *= -1.0;
    }
    p->reset();
    p->computeFrom(s.input(), svd.singularValues(), U, V, g1);
    EXPECT_GT(g0.norm(), 0.1) << q.transpose();
    EXPECT_LT((g1 - g0).norm(), 1e-9 * g0.norm()) << q.transpose();
    if (q != q_double) continue;
    ASSERT_LT(svd.singularValues()[4], 1e-9);  // a repeated zero
    const double c = std::cos(0.7), sn = std::sin(0.7);
    const Mat6 U2 = U, V2 = V;
    U.col(4) = c * U2.col(4) + sn * U2.col(5);
    U.col(5) = -sn * U2.col(4) + c * U2.col(5);
    V.col(4) = c * V2.col(4) + sn * V2.col(5);
    V.col(5) = -sn * V2.col(4) + c * V2.col(5);
    p->reset();
    p->computeFrom(s.input(), svd.singularValues(), U, V, g1);
    EXPECT_LT((g1 - g0).norm(), 1e-9 * g0.norm());
  }
}

// PUMA wrist lock, need about x4 at phi from it (outside both tie bands): the null motion along
// v (q4 - q6) in the sense wrist_escape turns q4; x4 turns away from the need.
TEST(SingularEscape, WristLockSameSenseAsWristEscape) {
  auto generic = makeEscape(test::pumaModel());
  auto builtin = test::loadPotential("wrist_escape");
  PotScene s, probe;
  s.setState(wristQ(0.0));
  const Vec3 x4 = s.data.T_0[4].linear().col(0), y4 = s.data.T_0[4].linear().col(1);
  const Vec6 v = nullVector(s);
  for (double phi_deg : {-60.0, -30.0, -15.0, 15.0, 30.0, 60.0}) {
    const double phi = phi_deg * M_PI / 180.0;
    const Vec3 w = 2.0 * (std::cos(phi) * x4 + std::sin(phi) * y4);
    need(s, rotation(w));
    generic->reset();
    builtin->reset();
    const Vec6 g = s.run(*generic), b = s.run(*builtin);
    std::printf(
        "  phi %+5.0f deg: generic v.G %+.3f N m (G4 %+.3f, G6 %+.3f), wrist_escape G4 %+.3f\n",
        phi_deg, v.dot(g), g[3], g[5], b[3]);
    EXPECT_GT(v.dot(g) * v.dot(b), 0.0) << phi_deg;
    EXPECT_GT(std::abs(v.dot(g)), 2.0) << phi_deg;
    probe.setState(wristQ(0.0) + 1e-3 * g.normalized());
    EXPECT_LT(std::abs(w.dot(probe.data.T_0[4].linear().col(0))), std::abs(w.dot(x4)));
  }
}

// PUMA elbow, 2 deg either side of the stretch: an inward need bends the elbow the way
// elbow_escape does (away from the stretch); an outward one (past the workspace boundary) gets
// nothing from either.
TEST(SingularEscape, ElbowStretchSameSenseAsElbowEscapeAndNothingOutward) {
  auto generic = makeEscape(test::pumaModel());
  auto builtin = test::loadPotential("elbow_escape");
  PotScene s;
  for (double bend : {-0.035, 0.035}) {
    s.setState(elbowQ(bend));
    const Vec6 v = nullVector(s);
    const Vec3 p_hat = s.data.T_0[4].translation().normalized();
    need(s, translation(-0.5 * p_hat));
    generic->reset();
    builtin->reset();
    const Vec6 g = s.run(*generic), b = s.run(*builtin);
    std::printf(
        "  bend %+.3f rad, inward: generic v.G %+.3f N m (G2 %+.2f, G3 %+.2f), "
        "elbow_escape G3 %+.2f\n",
        bend, v.dot(g), g[1], g[2], b[2]);
    EXPECT_GT(v.dot(g) * v.dot(b), 0.0) << bend;
    EXPECT_GT(std::abs(v.dot(g)), 2.0) << bend;
    need(s, translation(0.5 * p_hat));
    generic->reset();
    builtin->reset();
    EXPECT_LT(s.run(*generic).norm(), 1e-9) << bend;
    EXPECT_EQ(s.run(*builtin), Vec6::Zero()) << bend;
  }
}

// Once engaged, the sense holds while the need turns to the other side of the tie; released
// when the need along the lost direction is gone, the next engagement takes it anew.
TEST(SingularEscape, HoldsTheSenseUntilReleased) {
  auto p = makeEscape(test::pumaModel());
  PotScene s;
  s.setState(wristQ(0.0));
  const Vec3 x4 = s.data.T_0[4].linear().col(0), y4 = s.data.T_0[4].linear().col(1);
  const Vec6 plus = rotation(2.0 * (std::cos(0.5) * x4 + std::sin(0.5) * y4));
  const Vec6 minus = rotation(2.0 * (std::cos(0.5) * x4 - std::sin(0.5) * y4));
  const Vec6 v = nullVector(s);
  need(s, plus);
  const double first = v.dot(s.run(*p));
  need(s, minus);
  EXPECT_GT(v.dot(s.run(*p)) * first, 0.0);  // held
  need(s, Vec6::Zero());
  EXPECT_EQ(s.run(*p), Vec6::Zero());  // released
  need(s, minus);
  EXPECT_LT(v.dot(s.run(*p)) * first, 0.0);  // taken anew
}

// Type 2 is not taken for a boundary: over the wrist region (|q5| up to 0.06, sigma_min 0.028)
// and for either sign of the need, the torque is the one with the gate off (boundary_tol 10),
// to 2 % (measured: identical up to |q5| = 0.04, 1.5 % less at q5 = 0.06 with one sign).
TEST(SingularEscape, WristRegionNeverGated) {
  auto p = makeEscape(test::pumaModel());
  auto ungated = makeEscape(test::pumaModel(), "boundary_tol: 10");
  PotScene s;
  for (double q5 : {-0.06, -0.04, -0.02, 0.0, 0.02, 0.04, 0.06}) {
    s.setState(wristQ(q5));
    const Vec3 x4 = s.data.T_0[4].linear().col(0), y4 = s.data.T_0[4].linear().col(1);
    for (double sign : {-1.0, 1.0}) {
      need(s, rotation(2.0 * sign * (std::cos(0.5) * x4 + std::sin(0.5) * y4)));
      p->reset();
      ungated->reset();
      const Vec6 g = s.run(*p);
      EXPECT_GT(g.norm(), 1.0) << q5 << " " << sign;
      const Vec6 free = s.run(*ungated);
      EXPECT_LE((g - free).norm(), 0.02 * free.norm()) << q5 << " " << sign;
      if (std::abs(q5) <= 0.04) {
        EXPECT_EQ(g, free) << q5 << " " << sign;
      }
    }
  }
}

// PUMA head lock, an inner boundary (the wrist centre is never nearer than |d2 + d3| to z0): the
// generic gate finds it from the null motion's second-order task acceleration alone. Outward
// along y1 the null motion goes the way head_escape turns it; inward neither drives.
TEST(SingularEscape, HeadLockOutwardAsHeadEscapeAndNothingInward) {
  auto generic = makeEscape(test::pumaModel());
  auto builtin = test::loadPotential("head_escape");
  const PumaLengths l = pumaLengths(test::pumaModel());
  const double q2 = -0.3, R = std::hypot(l.a3, l.d4), psi = std::atan2(l.a3, l.d4);
  const double q3 = std::asin(-l.a2 * std::cos(q2) / R) - psi - q2;  // head_m = 0 (eq. 6)
  PotScene s;
  s.setState((Vec6() << 0.4, q2, q3, 0.5, 0.8, -0.3).finished());
  ASSERT_LT(std::abs(computeSingularityMeasures(s.model, s.data.q).head_m), 1e-12);
  const Vec3 out = (l.d2 + l.d3 > 0.0 ? 1.0 : -1.0) * s.data.T_0[1].linear().col(1);
  const Vec3 across = s.data.T_0[1].linear().col(0);
  const Vec6 v = nullVector(s);
  for (double phi : {-0.5, 0.5}) {  // outward, turned 29 deg across: outside the tie
    need(s, translation(0.5 * (std::cos(phi) * out + std::sin(phi) * across)));
    generic->reset();
    builtin->reset();
    const Vec6 g = s.run(*generic), b = s.run(*builtin);
    std::printf(
        "  head, outward %+.1f rad: generic v.G %+.3f N m (G1 %+.2f), head_escape G1 %+.2f\n", phi,
        v.dot(g), g[0], b[0]);
    EXPECT_GT(v.dot(g) * v.dot(b), 0.0) << phi;
    EXPECT_GT(std::abs(v.dot(g)), 2.0) << phi;
  }
  need(s, translation(-0.5 * out));
  generic->reset();
  builtin->reset();
  EXPECT_LT(s.run(*generic).norm(), 1e-9);
  EXPECT_EQ(s.run(*builtin), Vec6::Zero());
}

// A need the arm can meet (about y4 or z4 at the wrist lock; across the radial direction at the
// stretch) or no need: no drive; off the singularities nothing at all. (A translation of the
// wrist centre at the wrist lock does have a lost part in homogeneous coordinates: q1..q3 then
// turn the forearm about x4, which the locked wrist cannot undo.)
TEST(SingularEscape, NothingWhenTheNeedIsNotLost) {
  auto p = makeEscape(test::pumaModel());
  PotScene s;
  s.setState(wristQ(0.0));
  const Mat3 R4 = s.data.T_0[4].linear();
  for (const Vec6& n :
       {Vec6::Zero().eval(), rotation(2.0 * R4.col(1)), rotation(2.0 * R4.col(2))}) {
    need(s, n);
    p->reset();
    EXPECT_LT(s.run(*p).norm(), 1e-9) << n.transpose();
  }
  s.setState(elbowQ(0.035));
  const Vec3 p_hat = s.data.T_0[4].translation().normalized();
  need(s, translation(0.5 * p_hat.cross(Vec3::UnitZ()).normalized()));
  p->reset();
  EXPECT_LT(s.run(*p).norm(), 1e-9);
  s.setState(wristQ(0.5), Vec6::Constant(0.2));
  need(s, rotation(2.0 * R4.col(0)));
  EXPECT_EQ(s.run(*p), Vec6::Zero());
}

// The exact tie: at q5 = 0 with the need along x4, h is even along the null motion and its
// gradient vanishes; the bias takes the sense toward the joint-range centres.
TEST(SingularEscape, ExactTieTakesTheBiasTowardTheRangeCentres) {
  const Model& m = test::pumaModel();
  PotScene s;
  s.setState(wristQ(0.0));
  need(s, rotation(2.0 * s.data.T_0[4].linear().col(0)));
  auto unbiased = makeEscape(m, "tie_bias: 0");
  EXPECT_LT(s.run(*unbiased).norm(), 1e-6);
  auto biased = makeEscape(m);
  const Vec6 g = s.run(*biased);
  const Vec6 v = nullVector(s);
  double centre = 0.0;  // (q_mid - q) / half-range along v
  for (int i = 0; i < kDof; ++i) {
    const auto& j = m.description.joints[static_cast<std::size_t>(i)];
    centre += v[i] * (0.5 * (j.q_min_rad + j.q_max_rad) - s.data.q[i]) /
              (0.5 * (j.q_max_rad - j.q_min_rad));
  }
  std::printf("  tie: v.G %+.3f N m toward the centres (v.r %+.3f)\n", v.dot(g), centre);
  EXPECT_GT(v.dot(g) * centre, 0.0);
  // Sized above the model's Coulomb friction along v: 2 (|v4| c4 + |v6| c6).
  EXPECT_GT(std::abs(v.dot(g)), 1.0);
}

// The offset wrist (no PUMA geometry): the host loads it (no requirement), and at the elbow
// stretch, still singular there, an inward need gives a finite drive within the torque limits.
TEST(SingularEscape, LoadsAndDrivesOnAnArmWithoutThePumaGeometry) {
  const Model& m = offsetArm();
  ASSERT_NE(pumaGeometryMismatch(m), "");
  auto p = test::potentialHost().createPotential("singular_escape", nullptr, m);
  EXPECT_TRUE(p.record.requirements.empty());
  PotScene s{m};
  s.setState((Vec6() << 0.3, -0.5, elbowQ3() + 0.01, 0.4, 0.6, -0.6).finished());
  ASSERT_LT(computeJacobianSigmaMin(s.data, 0.5), 0.04);
  need(s, translation(-0.5 * s.data.T_0c.translation().normalized()));
  const Vec6 g = s.run(*p);
  std::printf("  offset arm, stretch: |G| %.3f N m, v.G %+.3f\n", g.norm(), nullVector(s).dot(g));
  EXPECT_TRUE(g.allFinite());
  EXPECT_GT(std::abs(nullVector(s).dot(g)), 1.0);
  EXPECT_TRUE((g.cwiseAbs().array() <= m.torque_limits.array()).all());
}

// A UR-type arm. Wrist lock (s5 = 0, type 2) at q_wrist: a need n_wrist with a lost part gets a
// drive for either sign, and a small step along it raises h. Elbow stretch (s3 = 0, type 1) at
// q_elbow: a translation of the control point toward the shoulder (along the line from axis 2
// to axis 4, in the plane normal to z2) gets a drive that raises h; away from it (past the
// reach) nothing.
void expectUrEscapes(const Model& m, const Vec6& q_wrist, const Vec6& n_wrist,
                     const Vec6& q_elbow) {
  const Mat6 H = homogeneous(0.5);
  auto p = makeEscape(m);
  PotScene s(m), probe(m);
  auto raises = [&](const Vec6& n, const Vec6& g) {
    probe.setState(s.data.q + 1e-4 * g.normalized());
    const Vec6 e = (H * n).normalized();
    return potentials::alignment(probe.data.J_0, H, e, 0.01) -
           potentials::alignment(s.data.J_0, H, e, 0.01);
  };
  s.setState(q_wrist);
  ASSERT_LT(computeJacobianSigmaMin(s.data, 0.5), 1e-7);  // its accuracy: 1e-8 sigma_max
  for (double sign : {-1.0, 1.0}) {
    need(s, sign * n_wrist);
    p->reset();
    const Vec6 g = s.run(*p);
    std::printf("  %s wrist, sign %+.0f: |G| %.3f N m, h step %+.2e\n", m.description.name.c_str(),
                sign, g.norm(), raises(sign * n_wrist, g));
    EXPECT_GT(g.norm(), 1.0);
    EXPECT_GT(raises(sign * n_wrist, g), 0.0);
  }
  s.setState(q_elbow);
  ASSERT_LT(computeJacobianSigmaMin(s.data, 0.5), 1e-7);
  const Vec3 z2 = s.data.T_0[2].linear().col(2);
  Vec3 r = s.data.T_0[4].translation() - s.data.T_0[2].translation();
  r = (r - z2 * z2.dot(r)).normalized();
  need(s, translation(-0.5 * r));
  p->reset();
  const Vec6 g = s.run(*p);
  std::printf("  %s elbow inward: |G| %.3f N m, h step %+.2e\n", m.description.name.c_str(),
              g.norm(), raises(translation(-0.5 * r), g));
  EXPECT_GT(g.norm(), 1.0);
  EXPECT_GT(raises(translation(-0.5 * r), g), 0.0);
  need(s, translation(0.5 * r));
  p->reset();
  EXPECT_LT(s.run(*p).norm(), 1e-9);
}

TEST(SingularEscape, OnTheUr5eKinematicsWristBothSidesElbowInwardOnly) {
  expectUrEscapes(urArm(), (Vec6() << 0.3, -1.0, 1.2, -0.8, 0.0, 0.5).finished(),
                  (Vec6() << 0.1, -0.2, 0.1, 1.5, -1.0, 0.7).finished(),
                  (Vec6() << 0.3, -1.0, 0.0, -0.8, 0.7, 0.5).finished());
}

// The shipped UR5e (robots/ur5e/ur5e.urdf and its sidecar): loaded by the host with no
// requirement; at the sidecar's wrist_singular pose the lost direction is a rotation about z0
// (with a translation along y0), at elbow_singular the stretch. (A need about z0 alone is an
// exact tie there, h even along the null motion by the pose's symmetry; about (0.3, 0, 1) it
// is not: h changes by -1.7e-3 and +1.75e-3 for steps of +0.01 and -0.01 rad along v.)
TEST(SingularEscape, OnTheUr5eUrdf) {
  const Model m(loadRobotDescription(OPSPACE_SOURCE_DIR "/robots/ur5e/ur5e.urdf"));
  ASSERT_NE(pumaGeometryMismatch(m), "");
  EXPECT_NO_THROW(test::potentialHost().createPotential("singular_escape", nullptr, m));
  expectUrEscapes(m, m.description.pose("wrist_singular"), rotation(Vec3(0.6, 0.0, 2.0)),
                  m.description.pose("elbow_singular"));
}

// Inside svd_collapse, on the PUMA at the wrist lock and on the offset arm at the stretch:
// N^T Gamma0 (the torque with the potential less the torque without) accelerates none of the
// kept rows (U_k^T H J A^-1 N^T Gamma0 = 0) and moves the arm along v in Gamma0's sense.
TEST(SingularEscape, ProjectedBySvdCollapseItLeavesTheKeptRowsStill) {
  PotScene pw, po{offsetArm()};
  pw.setState(wristQ(0.0));
  po.setState((Vec6() << 0.3, -0.5, elbowQ3() + 0.01, 0.4, 0.6, -0.6).finished());
  const Vec3 x4 = pw.data.T_0[4].linear().col(0), y4 = pw.data.T_0[4].linear().col(1);
  for (const auto& [scene, n] :
       {std::pair<PotScene*, Vec6>{&pw, rotation(2.0 * (0.8 * x4 + 0.6 * y4))},
        std::pair<PotScene*, Vec6>{&po,
                                   translation(-0.5 * po.data.T_0c.translation().normalized())}}) {
    const Model& m = scene->model;
    auto svd = test::loadStrategy(m, "svd_collapse");
    auto esc = makeEscape(m);
    NullSpacePotential* pots[1] = {esc.get()};
    TaskTarget target;
    target.pose = scene->data.T_0c;
    target.accel = n;
    const TaskGains gains;
    const StrategyInput with{m,    scene->data, target, gains, NullSpaceCompensation::kFull,
                             pots, 1,           0.0,    1e-3,  20.0};
    const StrategyInput without{m,    scene->data, target, gains, NullSpaceCompensation::kFull,
                                pots, 0,           0.0,    1e-3,  20.0};
    StrategyOutput a, b;
    decideAndCompute(*svd, with, a);
    decideAndCompute(*svd, without, b);
    ASSERT_EQ(a.rows_removed, 1);
    const Vec6 d = a.tau - b.tau;
    const Eigen::JacobiSVD<Mat6> dec(homogeneous(0.5) * scene->data.J_0,
                                     Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vec6 qdd = scene->data.A_llt.solve(d);
    const Eigen::Matrix<double, 5, 1> kept =
        dec.matrixU().leftCols<5>().transpose() * homogeneous(0.5) * scene->data.J_0 * qdd;
    Vec6 g0;
    esc->reset();
    PotScene probe{m};
    probe.setState(scene->data.q);
    need(probe, n);
    esc->compute(probe.input(), g0);
    const Vec6 v = dec.matrixV().col(5);
    std::printf("  |N^T G0| %.3f N m, |kept rows of J A^-1 N^T G0| %.2e, v.qdd %+.3f\n", d.norm(),
                kept.norm(), v.dot(qdd));
    EXPECT_GT(d.norm(), 1.0);
    EXPECT_LT(kept.norm(), 1e-9 * qdd.norm());
    EXPECT_GT(v.dot(qdd) * v.dot(g0), 0.0);
  }
}

// Time sequences as in test_wrist_escape.cpp: the path's need ramps up and down and q5 crosses
// the region; 0 at both ends, and continuous: the largest change per sample halves when the
// samples double (no jump; the activation ramps over sigma 0.06 -> 0.04, about 0.04 rad of q5).
TEST(SingularEscape, ContinuousInTime) {
  auto p = makeEscape(test::pumaModel());
  PotScene s;
  auto sweep = [&](int n) {
    p->reset();
    std::vector<Vec6> g;
    const Vec6 qd = (Vec6() << 0, 0, 0, 0.2, 0, -0.2).finished();
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      s.setState(wristQ(0.3 * (2.0 * t - 1.0)), qd);  // |S5| from 0.3 through 0 to 0.3
      const Mat3 R4 = s.data.T_0[4].linear();
      const Vec3 w = std::cos(0.3) * R4.col(0) + std::sin(0.3) * R4.col(1);
      need(s, rotation(2.0 * std::sin(M_PI * t) * w));
      g.push_back(s.run(*p));
    }
    return g;
  };
  const std::vector<Vec6> g = sweep(4000), fine = sweep(8000);
  std::printf("  max |Gamma0| %.3f N m, max jump %.2e N m (%.2e at twice the samples)\n",
              test::maxAbs(g), test::maxJump(g), test::maxJump(fine));
  EXPECT_GT(test::maxAbs(g), 1.0);
  EXPECT_LT(test::maxJump(g), 0.02 * test::maxAbs(g));
  EXPECT_LT(test::maxJump(fine), 0.6 * test::maxJump(g));
  EXPECT_EQ(g.front(), Vec6::Zero());
  EXPECT_EQ(g.back(), Vec6::Zero());
}

TEST(SingularEscape, SchemaRejectsBadParams) {
  EXPECT_NO_THROW(test::resolveFor("singular_escape", "kp: 3.0\ntie_bias: 0"));
  for (const std::string bad :
       {"kp: -1", "kv: -0.5", "no_such_key: 1", "sigma_full: -1", "smoothing: 0", "need_min: 0",
        "friction_factor: 11", "tie_bias: [1, 2]"})
    EXPECT_THROW(test::resolveFor("singular_escape", bad), ConfigError) << bad;
  EXPECT_THROW(test::loadPotential("singular_escape", "sigma_full: 0.1\nsigma_off: 0.05"),
               ConfigError);
  EXPECT_THROW(test::loadPotential("singular_escape", "need_min: 1.0\nneed_full: 0.5"),
               ConfigError);
}

TEST(SingularEscape, ComputeDoesNotAllocate) {
  auto p = test::loadPotential("singular_escape");
  PotScene s;
  s.setState(wristQ(0.01), Vec6::Constant(0.3));
  need(s, rotation(Vec3(1.0, 2.0, -0.5)));
  EXPECT_GT(s.run(*p).norm(), 0.0);
  test::expectNoAllocationLatching(*p, s);
}

}  // namespace
}  // namespace opspace
