// The model built from a URDF against Orocos KDL built from urdfdom's own parse of the same file
// (as kdl_parser does: a segment per URDF joint, the joint axis in the parent frame, fixed
// joints as fixed segments, off-chain fixed links added with KDL's inertia algebra): frames,
// the control point's Jacobian, M, gravity and Coriolis at random states, and J'q' against
// central differences of J. On the UR5e (DH-shaped frames) and on random arms (generic origins
// and axes, fixed links on and off the chain).
#include <gtest/gtest.h>

#include <random>

#include <urdf_parser/urdf_parser.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "kdl_convert.hpp"
#include "opspace/config/input_file.hpp"
#include "opspace/config/urdf_file.hpp"
#include "opspace/math/robot_model.hpp"
#include "puma_fixture.hpp"
#include "urdf_fixture.hpp"

namespace opspace {
namespace {

using test::jnt;
using test::randomVec6;
using test::vec;
using test::vec3;

KDL::Frame frame(const urdf::Pose& p) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
      KDL::Vector(p.position.x, p.position.y, p.position.z));
}

KDL::RigidBodyInertia inertia(const urdf::InertialSharedPtr& i) {
  if (!i) return KDL::RigidBodyInertia::Zero();
  const KDL::Frame o = frame(i->origin);
  const KDL::RotationalInertia I(i->ixx, i->iyy, i->izz, i->ixy, i->ixz, i->iyz);
  const KDL::RotationalInertia I_c =
      (o.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), I)).getRotationalInertia();
  return KDL::RigidBodyInertia(i->mass, o.p, I_c);
}

/// The link's inertia plus that of every link fixed to it off the chain (`next`: the chain's).
KDL::RigidBodyInertia withBranches(const urdf::ModelInterface& m, const urdf::LinkConstSharedPtr& l,
                                   const std::string& next) {
  KDL::RigidBodyInertia I = inertia(l->inertial);
  for (const auto& j : l->child_joints)
    if (j->child_link_name != next && j->type == urdf::Joint::FIXED)
      I = I + frame(j->parent_to_joint_origin_transform) *
                  withBranches(m, m.getLink(j->child_link_name), "");
  return I;
}

struct KdlArm {
  KDL::Chain chain;
  std::vector<int> moving_segment;  // index of joint i's segment
};

KdlArm kdlFromUrdf(const std::string& text, const std::string& tip) {
  const urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(text);
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr l = m->getLink(tip); l->parent_joint; l = l->getParent())
    path.insert(path.begin(), l->parent_joint);
  KdlArm arm;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const urdf::Joint& j = *path[k];
    const KDL::Frame F = frame(j.parent_to_joint_origin_transform);
    const KDL::Joint kj =
        j.type == urdf::Joint::FIXED
            ? KDL::Joint(j.name, KDL::Joint::None)
            : KDL::Joint(j.name, F.p, F.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z),
                         KDL::Joint::RotAxis);
    const std::string next = k + 1 < path.size() ? path[k + 1]->child_link_name : "";
    if (j.type != urdf::Joint::FIXED) arm.moving_segment.push_back(static_cast<int>(k));
    arm.chain.addSegment(KDL::Segment(j.child_link_name, kj, F,
                                      withBranches(*m, m->getLink(j.child_link_name), next)));
  }
  return arm;
}

/// Every check at 30 random states (the model's armature added to KDL's M).
void compare(const std::string& text, const RobotDescription& d, unsigned seed) {
  KdlArm k = kdlFromUrdf(text, "tool0");
  const Model model(d);
  Data data(model);
  KDL::ChainFkSolverPos_recursive fk(k.chain);
  KDL::ChainJntToJacSolver jac(k.chain);
  KDL::ChainDynParam dyn(k.chain,
                         KDL::Vector(d.gravity_mps2.x(), d.gravity_mps2.y(), d.gravity_mps2.z()));
  std::mt19937 rng(seed);
  for (int n = 0; n < 30; ++n) {
    const Vec6 q = randomVec6(rng, M_PI), qd = randomVec6(rng, 2.0);
    computeAll(model, data, q, qd);
    for (int i = 0; i < 6; ++i) {  // joint i's origin and axis (frame {i}'s z)
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(jnt(q), f, k.moving_segment[static_cast<std::size_t>(i)] + 1), 0);
      const KDL::Segment& s =
          k.chain.getSegment(static_cast<unsigned>(k.moving_segment[static_cast<std::size_t>(i)]));
      const Vec3 axis = vec3(f.M * s.getFrameToTip().M.Inverse() * s.getJoint().JointAxis());
      const std::size_t t = static_cast<std::size_t>(i + 1);
      if (i < 5) {  // {6} is the tool frame, moved along joint 6's axis: checked below
        EXPECT_LT((vec3(f.p) - data.T_0[t].translation()).norm(), 1e-12) << "frame " << i + 1;
      }
      EXPECT_LT((axis - data.T_0[t].linear().col(2)).norm(), 1e-12) << "axis " << i + 1;
    }
    KDL::Frame tip;
    ASSERT_GE(fk.JntToCart(jnt(q), tip), 0);
    EXPECT_LT((test::iso(tip).matrix() - data.T_0c.matrix()).norm(), 1e-12) << "control frame";
    KDL::Jacobian J(6);
    ASSERT_GE(jac.JntToJac(jnt(q), J), 0);
    EXPECT_LT((Mat6(J.data) - data.J_0).norm(), 1e-12);
    KDL::JntSpaceInertiaMatrix M(6);
    KDL::JntArray g(6), c(6);
    ASSERT_GE(dyn.JntToMass(jnt(q), M), 0);
    ASSERT_GE(dyn.JntToGravity(jnt(q), g), 0);
    ASSERT_GE(dyn.JntToCoriolis(jnt(q), jnt(qd), c), 0);
    EXPECT_LT((Mat6(M.data) + Mat6(model.armature.asDiagonal()) - data.A).norm(), 1e-12);
    EXPECT_LT((vec(g) - data.g).norm(), 1e-11);
    EXPECT_LT((vec(c) - data.b).norm(), 1e-11);
  }
}

TEST(UrdfVsKdl, Ur5e) {
  const std::string path = OPSPACE_SOURCE_DIR "/robots/ur5e/ur5e.urdf";
  compare(readInputFile(path), loadUrdfDescription(path), 1601);
}

TEST(UrdfVsKdl, RandomArmsWithGenericOriginsAndAxes) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::string text = test::RandomUrdf(seed).text();
    const RobotDescription d = parseUrdfDescription(text, "random.urdf", nullptr);
    int generic = 0;
    for (const auto& j : d.joints) generic += j.origin ? 1 : 0;
    EXPECT_GE(generic, 5) << "random origins are not modified DH";
    compare(text, d, 1700 + seed);
  }
}

// J'q' = d/dt (J q') along q' at fixed q': central differences of J (O(h^2), h = 1e-6).
TEST(UrdfVsKdl, JdotQdotAgainstCentralDifferences) {
  const std::string path = OPSPACE_SOURCE_DIR "/robots/ur5e/ur5e.urdf";
  for (const RobotDescription& d :
       {loadUrdfDescription(path),
        parseUrdfDescription(test::RandomUrdf(9).text(), "r.urdf", nullptr)}) {
    const Model model(d);
    Data data(model), plus(model), minus(model);
    std::mt19937 rng(1801);
    for (int n = 0; n < 20; ++n) {
      const Vec6 q = randomVec6(rng, M_PI), qd = randomVec6(rng, 2.0);
      const double h = 1e-6;
      computeAll(model, data, q, qd);
      computeAll(model, plus, q + h * qd, qd);
      computeAll(model, minus, q - h * qd, qd);
      const Vec6 fd = (plus.J_0 - minus.J_0) / (2.0 * h) * qd;
      EXPECT_LT((fd - data.Jdot_qdot_0).norm(), 1e-7 * (1.0 + fd.norm()));
    }
  }
}

}  // namespace
}  // namespace opspace
