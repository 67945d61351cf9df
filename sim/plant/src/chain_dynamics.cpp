#include "chain_dynamics.hpp"

namespace opspace::sim {

namespace {
Mat3 toEigen(const SimTK::Mat33& m) {
  Mat3 out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  return out;
}
// m (|r|^2 E - r r^T): the parallel-axis term of mass m at offset r.
Mat3 shift(double m, const Vec3& r) {
  return m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
}
}  // namespace

ChainDynamics::ChainDynamics(const std::array<SimTK::MobilizedBody, kDof>& links) : links_(links) {
  for (std::size_t k = 0; k < kDof; ++k) {
    const SimTK::MassProperties mp = links[k].getBody().getDefaultRigidBodyMassProperties();
    mass_[k] = mp.getMass();
    const SimTK::Vec3& c = mp.getMassCenter();
    com_b_[k] = Vec3(c[0], c[1], c[2]);
    inertia_com_b_[k] = toEigen(mp.getInertia().toMat33()) - shift(mass_[k], com_b_[k]);
  }
}

Mat6 ChainDynamics::massMatrix(const SimTK::State& s) const {
  std::array<Vec3, kDof> z, p;
  // Composites C_j, accumulated from the tip: mass, first moment and inertia about Ground's origin.
  std::array<double, kDof> m_c{};
  std::array<Vec3, kDof> c_c;
  std::array<Mat3, kDof> i_c;
  double m_sum = 0.0;
  Vec3 h_sum = Vec3::Zero();
  Mat3 i_sum = Mat3::Zero();
  for (int k = kDof - 1; k >= 0; --k) {
    const auto u = static_cast<std::size_t>(k);
    const SimTK::Transform& x = links_[u].getBodyTransform(s);
    const Mat3 r = toEigen(x.R().asMat33());
    p[u] = Vec3(x.p()[0], x.p()[1], x.p()[2]);
    z[u] = r.col(2);
    const Vec3 c = p[u] + r * com_b_[u];
    m_sum += mass_[u];
    h_sum += mass_[u] * c;
    i_sum += r * inertia_com_b_[u] * r.transpose() + shift(mass_[u], c);
    m_c[u] = m_sum;
    c_c[u] = h_sum / m_sum;
    i_c[u] = i_sum - shift(m_sum, c_c[u]);  // about the composite's centre
  }
  Mat6 a;
  for (std::size_t j = 0; j < kDof; ++j) {
    const Vec3 v = z[j].cross(c_c[j] - p[j]);  // composite centre's speed per unit q_j'
    const Vec3 iz = i_c[j] * z[j];
    for (std::size_t i = 0; i <= j; ++i) {
      const double mij = z[i].dot(iz + m_c[j] * (c_c[j] - p[i]).cross(v));
      a(static_cast<int>(i), static_cast<int>(j)) = mij;
      a(static_cast<int>(j), static_cast<int>(i)) = mij;
    }
  }
  return a;
}

Vec6 ChainDynamics::residual(const SimTK::State& s,
                             const SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                             const Vec6& mobility_forces) const {
  const SimTK::SimbodyMatterSubsystem& matter = links_[0].getMatterSubsystem();
  Vec3 moment = Vec3::Zero(), force = Vec3::Zero();  // about Ground's origin, bodies k..6
  Vec6 r;
  for (int k = kDof - 1; k >= 0; --k) {
    const auto u = static_cast<std::size_t>(k);
    const SimTK::MobilizedBodyIndex b = links_[u].getMobilizedBodyIndex();
    const SimTK::SpatialVec w = matter.getTotalCentrifugalForces(s, b) - body_forces[b];
    const SimTK::Transform& x = links_[u].getBodyTransform(s);
    const Vec3 p(x.p()[0], x.p()[1], x.p()[2]);
    const Vec3 f(w[1][0], w[1][1], w[1][2]);
    moment += Vec3(w[0][0], w[0][1], w[0][2]) + p.cross(f);
    force += f;
    const SimTK::Vec3 z = x.R().z();
    r[k] = Vec3(z[0], z[1], z[2]).dot(moment - p.cross(force)) - mobility_forces[k];
  }
  return r;
}

}  // namespace opspace::sim
