// The controller's model against Orocos KDL (liborocos-kdl-dev), an independent implementation:
// the chain is built from the description with KDL's own reading of Craig's modified DH
// (Frame::DH_Craig1989), then frames, the wrist-centre Jacobian, M (ChainDynParam, a composite
// rigid body algorithm), gravity and Coriolis torques are compared at random states.
#include <gtest/gtest.h>

#include <random>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "kdl_convert.hpp"
#include "opspace/math/robot_model.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

using test::iso;
using test::jnt;
using test::puma;
using test::randomVec6;
using test::vec;

// Joint i as two KDL segments: the fixed placement DH_Craig1989(a_{i-1}, alpha_{i-1}, 0, 0),
// then the joint about z with the tip at Tz(d_i): the tip is frame {i}, where link i's centre
// of mass and inertia are given (KDL takes a segment's inertia in its tip frame, about the
// centre of mass). Joint inertia 0: the armature is compared apart.
KDL::Chain kdlChain(const RobotDescription& d) {
  KDL::Chain chain;
  for (std::size_t i = 0; i < 6; ++i) {
    const JointDescription& j = d.joints[i];
    const LinkDescription& l = d.links[i];
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                                  KDL::Frame::DH_Craig1989(j.a_m, j.alpha_rad, 0.0, 0.0)));
    const Mat3& I = l.inertia_com_kgm2;
    const KDL::RotationalInertia Ic(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    const KDL::Vector com(l.com_m.x(), l.com_m.y(), l.com_m.z());
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame(KDL::Vector(0.0, 0.0, j.d_m)),
                                  KDL::RigidBodyInertia(l.mass_kg, com, Ic)));
  }
  return chain;
}

struct KdlPuma {
  RobotDescription description = puma();
  Model model{description};
  KDL::Chain chain = kdlChain(description);
  KDL::ChainFkSolverPos_recursive fk{chain};
  KDL::ChainJntToJacSolver jac{chain};
  KDL::ChainDynParam dyn{chain,
                         KDL::Vector(description.gravity_mps2.x(), description.gravity_mps2.y(),
                                     description.gravity_mps2.z())};
};

// Frames {1}..{6} and the control point: KDL's frame after 2i segments is {i}.
TEST(ModelVsKdl, FramesAndWristCentreJacobian) {
  KdlPuma k;
  Data data(k.model);
  std::mt19937 rng(1601);
  for (int n = 0; n < 50; ++n) {
    const Vec6 q = randomVec6(rng, M_PI);
    computeForwardKinematics(k.model, data, q);
    computeJacobian(k.model, data);
    for (int i = 1; i <= 6; ++i) {
      KDL::Frame f;
      ASSERT_GE(k.fk.JntToCart(jnt(q), f, 2 * i), 0);
      const Iso3 t = iso(f);
      const std::size_t s = static_cast<std::size_t>(i);
      EXPECT_LT((t.linear() - data.T_0[s].linear()).norm(), 1e-13) << "frame " << i;
      EXPECT_LT((t.translation() - data.T_0[s].translation()).norm(), 1e-13) << "frame " << i;
    }
    // KDL's Jacobian is that of the tip {6}; moved to the wrist centre p_04.
    KDL::Jacobian J(6);
    ASSERT_GE(k.jac.JntToJac(jnt(q), J), 0);
    const Vec3 p6_to_p4 = data.T_0[4].translation() - data.T_0[6].translation();
    J.changeRefPoint(KDL::Vector(p6_to_p4.x(), p6_to_p4.y(), p6_to_p4.z()));
    EXPECT_LT((Mat6(J.data) - data.J_0).norm(), 1e-12) << "q " << q.transpose();
  }
}

// A(q) without the armature (G^2 Jm on the diagonal, checked against the description), g(q)
// and b(q, q') = C(q, q') q'.
TEST(ModelVsKdl, MassMatrixGravityAndCoriolis) {
  KdlPuma k;
  Data data(k.model);
  std::mt19937 rng(1602);
  Vec6 armature;
  for (int i = 0; i < 6; ++i)
    armature[i] = k.description.joints[static_cast<std::size_t>(i)].reflectedInertia();
  ASSERT_TRUE(k.description.reflected_motor_inertia);
  EXPECT_LT((k.model.armature - armature).norm(), 1e-15);
  for (int n = 0; n < 50; ++n) {
    const Vec6 q = randomVec6(rng, M_PI), qd = randomVec6(rng, 2.0);
    computeAll(k.model, data, q, qd);
    KDL::JntSpaceInertiaMatrix M(6);
    KDL::JntArray g(6), c(6);
    ASSERT_GE(k.dyn.JntToMass(jnt(q), M), 0);
    ASSERT_GE(k.dyn.JntToGravity(jnt(q), g), 0);
    ASSERT_GE(k.dyn.JntToCoriolis(jnt(q), jnt(qd), c), 0);
    const Mat6 A_links = data.A - Mat6(armature.asDiagonal());
    EXPECT_LT((Mat6(M.data) - A_links).norm(), 1e-12) << "q " << q.transpose();
    EXPECT_LT((vec(g) - data.g).norm(), 1e-11) << "q " << q.transpose();
    EXPECT_LT((vec(c) - data.b).norm(), 1e-11) << "q " << q.transpose() << " qd " << qd.transpose();
  }
}

}  // namespace
}  // namespace opspace
