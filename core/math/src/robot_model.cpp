#include "opspace/math/robot_model.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "opspace/math/singular_values.hpp"
#include "opspace/math/spd_inverse.hpp"

namespace opspace {

namespace {

// ^{i-1}T_i = placement Rz(q) Tz(d): R = P Rz(q) from P's columns, t = t_P + d P e_z.
void computeJointTransform(const ModelJoint& joint, double q, Mat3& R, Vec3& t) {
  const double s = std::sin(q), c = std::cos(q);
  const Mat3& P = joint.placement.linear();
  R.col(0) = c * P.col(0) + s * P.col(1);
  R.col(1) = c * P.col(1) - s * P.col(0);
  R.col(2) = P.col(2);
  t = joint.placement.translation() + joint.d_m * P.col(2);
}

// Newton-Euler forward pass in frame {0}: angular velocity and acceleration of each link, the
// linear acceleration of each joint origin p_i (fixed in link i-1) and of each centre of mass.
// a_base: linear acceleration of the base (-gravity to include gravity).
void forwardPass(Data& data, const Vec6& qd, const Vec6& qdd, const Vec3& a_base) {
  Vec3 w_prev = Vec3::Zero(), wd_prev = Vec3::Zero(), a_prev = a_base, p_prev = Vec3::Zero();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    const int k = static_cast<int>(i);
    const Vec3 r = data.p[i] - p_prev;
    data.a_origin[i] = a_prev + wd_prev.cross(r) + w_prev.cross(w_prev.cross(r));
    data.w[i] = w_prev + data.z[i] * qd[k];
    data.wd[i] = wd_prev + data.z[i] * qdd[k] + w_prev.cross(data.z[i] * qd[k]);
    const Vec3 rc = data.c[i] - data.p[i];
    data.a_com[i] = data.a_origin[i] + data.wd[i].cross(rc) + data.w[i].cross(data.w[i].cross(rc));
    w_prev = data.w[i];
    wd_prev = data.wd[i];
    a_prev = data.a_origin[i];
    p_prev = data.p[i];
  }
}

// Newton-Euler backward pass: joint torques from the accelerations of forwardPass.
Vec6 backwardPass(const Model& model, Data& data, const Vec6& qdd) {
  Vec6 tau;
  Vec3 f_next = Vec3::Zero(), n_next = Vec3::Zero(), p_next = Vec3::Zero();
  for (int k = kDof - 1; k >= 0; --k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const Vec3 F = model.joints[i].mass_kg * data.a_com[i];
    const Vec3 N = data.I_0[i] * data.wd[i] + data.w[i].cross(data.I_0[i] * data.w[i]);
    data.f[i] = F + f_next;
    data.n[i] = N + n_next + (data.c[i] - data.p[i]).cross(F) +
                (k + 1 < kDof ? (p_next - data.p[i]).cross(f_next) : Vec3::Zero());
    tau[k] = data.z[i].dot(data.n[i]) + model.armature[k] * qdd[k];
    f_next = data.f[i];
    n_next = data.n[i];
    p_next = data.p[i];
  }
  return tau;
}

// S(r) = |r|^2 E - r r^T: the inertia of a unit point mass at r about the origin.
Mat3 pointInertia(const Vec3& r) {
  return r.squaredNorm() * Mat3::Identity() - r * r.transpose();
}

// A and g by composite rigid bodies, in frame {0}. C_i = links i..6 with mass m, centre c and
// inertia I about c. Unit q_j'' (j <= i, zero speed) turns C_i about (p_j, z_j): its centre
// accelerates at z_j x (c - p_j), so the moment about p_i is n = I z_j + m (c - p_i) x (z_j x
// (c - p_j)) and A_ij = z_i . n. Gravity: g_i = z_i . ((c - p_i) x (-m g0)).
void computeCompositeInertia(const Model& model, Data& data) {
  double m = 0.0;
  Vec3 c = Vec3::Zero();
  Mat3 I = Mat3::Zero();
  data.A = model.armature.asDiagonal();
  for (int i = kDof - 1; i >= 0; --i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const double m_i = model.joints[k].mass_kg, m_new = m + m_i;
    const Vec3 c_new = m_new > 0.0 ? Vec3((m * c + m_i * data.c[k]) / m_new) : data.c[k];
    I += m * pointInertia(c - c_new) + data.I_0[k] + m_i * pointInertia(data.c[k] - c_new);
    m = m_new;
    c = c_new;
    const Vec3 r_i = c - data.p[k];
    // z_i . n = (I z_i) . z_j + (m z_i x r_i) . (z_j x (c - p_j)), I being symmetric.
    const Vec3 Iz = I * data.z[k], mzr = m * data.z[k].cross(r_i);
    for (int j = 0; j <= i; ++j) {
      const std::size_t l = static_cast<std::size_t>(j);
      data.A(i, j) += Iz.dot(data.z[l]) + mzr.dot(data.z[l].cross(c - data.p[l]));
      if (j < i) data.A(j, i) = data.A(i, j);
    }
    data.g[i] = data.z[k].dot(r_i.cross(-m * model.gravity));
  }
}

}  // namespace

Model::Model(const RobotDescription& d) : description(d) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    const JointDescription& j = d.joints[i];
    const LinkDescription& l = d.links[i];
    ModelJoint& m = joints[i];
    if (j.origin) {  // ^{i-1}T_i = origin Rz(q_i)
      m.placement = *j.origin;
      m.d_m = 0.0;
    } else {
      m.placement.linear() = Eigen::AngleAxisd(j.alpha_rad, Vec3::UnitX()).toRotationMatrix();
      m.placement.translation() = Vec3(j.a_m, 0.0, 0.0);
      m.d_m = j.d_m;
    }
    m.mass_kg = l.mass_kg;
    m.com_m = l.com_m;
    m.inertia_com_kgm2 = l.inertia_com_kgm2;
    armature[static_cast<int>(i)] = d.reflected_motor_inertia ? j.reflectedInertia() : 0.0;
    torque_limits[static_cast<int>(i)] = j.torque_limit_Nm;
  }
  gravity = d.gravity_mps2;
}

Data::Data(const Model& /*model*/) {
  for (auto& t : T_0) t.setIdentity();
  T_0c.setIdentity();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    z[i] = p[i] = c[i] = w[i] = wd[i] = a_origin[i] = a_com[i] = f[i] = n[i] = Vec3::Zero();
    I_0[i].setZero();
  }
  A_llt.compute(Mat6::Identity());
}

void computeForwardKinematics(const Model& model, Data& data, const Vec6& q) {
  data.q = q;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    const ModelJoint& joint = model.joints[i];
    Mat3 R_local;
    Vec3 t_local;
    computeJointTransform(joint, q[static_cast<int>(i)], R_local, t_local);
    const Iso3& T_prev = data.T_0[i];
    Iso3& T = data.T_0[i + 1];
    T.linear().noalias() = T_prev.linear().lazyProduct(R_local);
    T.translation().noalias() = T_prev.linear().lazyProduct(t_local);
    T.translation() += T_prev.translation();
    const Mat3& R = T.linear();
    data.z[i] = R.col(2);
    data.p[i] = T.translation();
    data.c[i] = data.p[i] + R * joint.com_m;
    data.I_0[i].noalias() = R.lazyProduct(joint.inertia_com_kgm2).lazyProduct(R.transpose());
  }
  data.T_0c.linear() = data.T_0[6].linear();
  data.T_0c.translation() = data.T_0[6].translation();
}

void computeJacobian(const Model& /*model*/, Data& data) {
  const Vec3 pc = data.T_0c.translation();
  for (std::size_t j = 0; j < static_cast<std::size_t>(kDof); ++j) {
    const int k = static_cast<int>(j);
    data.J_0.block<3, 1>(0, k) = data.z[j].cross(pc - data.p[j]);
    data.J_0.block<3, 1>(3, k) = data.z[j];
  }
}

void computeJdotQdot(const Model& /*model*/, Data& data, const Vec6& qd) {
  data.qd = qd;
  data.twist_0 = data.J_0 * qd;
  forwardPass(data, qd, Vec6::Zero(), Vec3::Zero());
  // The control point is the origin of {6}, on axis 6: its acceleration at q'' = 0.
  data.Jdot_qdot_0.head<3>() = data.a_origin[5];
  data.Jdot_qdot_0.tail<3>() = data.wd[5];
}

void computeDynamics(const Model& model, Data& data, const Vec6& qd) {
  data.qd = qd;
  computeCompositeInertia(model, data);
  if (data.A_llt.compute(data.A).info() == Eigen::Success) {
    computeInverseFromCholesky<kDof>(data.A_llt.matrixL(), data.A_inv);
  } else {
    data.A_inv.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  forwardPass(data, qd, Vec6::Zero(), Vec3::Zero());
  data.b = backwardPass(model, data, Vec6::Zero());
}

void computeAll(const Model& model, Data& data, const Vec6& q, const Vec6& qd) {
  computeForwardKinematics(model, data, q);
  computeJacobian(model, data);
  computeDynamics(model, data, qd);  // leaves the q'' = 0 forward pass in data
  data.twist_0 = data.J_0 * qd;
  data.Jdot_qdot_0.head<3>() = data.a_origin[5];
  data.Jdot_qdot_0.tail<3>() = data.wd[5];
}

Vec6 computeInverseDynamics(const Model& model, Data& data, const Vec6& qd, const Vec6& qdd,
                            bool with_gravity) {
  forwardPass(data, qd, qdd, with_gravity ? Vec3(-model.gravity) : Vec3::Zero());
  return backwardPass(model, data, qdd);
}

double computeJacobianSigmaMin(const Data& data, double length_m) {
  return computeJacobianSingularValues(data, length_m)[5];
}

Mat6 computeHomogeneousGram(const Data& data, double length_m) {
  Mat6 J = data.J_0;
  J.topRows<3>() /= length_m;
  return J * J.transpose();
}

Vec6 computeJacobianSingularValues(const Data& data, double length_m) {
  Eigen::SelfAdjointEigenSolver<Mat6> eig(computeHomogeneousGram(data, length_m),
                                          Eigen::EigenvaluesOnly);
  Vec6 sigma;
  for (int i = 0; i < 6; ++i) sigma[i] = std::sqrt(std::max(0.0, eig.eigenvalues()[5 - i]));
  return sigma;
}

Vec3 computeWristCentre(const Model& model, const Vec6& q) {
  Mat3 R = Mat3::Identity(), R_local;
  Vec3 p = Vec3::Zero(), t_local;
  for (std::size_t i = 0; i < 4; ++i) {
    computeJointTransform(model.joints[i], q[static_cast<int>(i)], R_local, t_local);
    p += R * t_local;
    R = R * R_local;
  }
  return p;
}

}  // namespace opspace
