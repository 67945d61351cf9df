#include "opspace/math/robot_model.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace opspace {

namespace {

// ^{i-1}T_i = placement * Rz(q) Tz(d).
Iso3 jointMotion(double q, double d) {
  Iso3 t = Iso3::Identity();
  t.linear() = Eigen::AngleAxisd(q, Vec3::UnitZ()).toRotationMatrix();
  t.translation() = Vec3(0.0, 0.0, d);
  return t;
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
    Jv_com[i].setZero();
    Jw[i].setZero();
  }
  A_llt.compute(Mat6::Identity());
}

void computeForwardKinematics(const Model& model, Data& data, const Vec6& q) {
  data.q = q;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    const int k = static_cast<int>(i);
    data.T_0[i + 1] =
        data.T_0[i] * model.joints[i].placement * jointMotion(q[k], model.joints[i].d_m);
    const Mat3& R = data.T_0[i + 1].linear();
    data.z[i] = R.col(2);
    data.p[i] = data.T_0[i + 1].translation();
    data.c[i] = data.p[i] + R * model.joints[i].com_m;
    data.I_0[i] = R * model.joints[i].inertia_com_kgm2 * R.transpose();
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
  // Centre-of-mass Jacobians of every link: A = sum m Jv^T Jv + Jw^T I Jw, g = -sum m Jv^T g0.
  data.A = model.armature.asDiagonal();
  data.g.setZero();
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
    const int k = static_cast<int>(i);
    for (std::size_t j = 0; j <= i; ++j) {
      data.Jv_com[i].col(static_cast<int>(j)) = data.z[j].cross(data.c[i] - data.p[j]);
      data.Jw[i].col(static_cast<int>(j)) = data.z[j];
    }
    const auto Jv = data.Jv_com[i].leftCols(k + 1);
    const auto Jw = data.Jw[i].leftCols(k + 1);
    data.A.topLeftCorner(k + 1, k + 1).noalias() += model.joints[i].mass_kg * Jv.transpose() * Jv;
    data.A.topLeftCorner(k + 1, k + 1).noalias() += Jw.transpose() * data.I_0[i] * Jw;
    data.g.head(k + 1).noalias() -= model.joints[i].mass_kg * Jv.transpose() * model.gravity;
  }
  data.A_llt.compute(data.A);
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
  Mat6 J = data.J_0;
  J.topRows<3>() /= length_m;
  const Mat6 JJt = J * J.transpose();
  Eigen::SelfAdjointEigenSolver<Mat6> eig(JJt, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
}

Vec3 computeWristCentre(const Model& model, const Vec6& q) {
  Iso3 t = Iso3::Identity();
  for (std::size_t i = 0; i < 4; ++i)
    t = t * model.joints[i].placement * jointMotion(q[static_cast<int>(i)], model.joints[i].d_m);
  return t.translation();
}

}  // namespace opspace
