#include "puma_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "armature_force.hpp"
#include "joint_friction.hpp"
#include "rotor_coupler.hpp"

namespace opspace::sim {
namespace {

// Inertia about the body origin from the one about the centre of mass r (parallel axes):
// I_o = I_c + m (|r|^2 E - r r^T).
SimTK::MassProperties linkMassProperties(const LinkDescription& link, int i) {
  double m = link.mass_kg;
  Vec3 r = link.com_m;
  if (m < 0.0)
    throw std::invalid_argument("plant: link " + std::to_string(i + 1) + " has negative mass");
  if (m == 0.0) {
    m = kTinyMassKg;
    r = Vec3(0.0, 0.0, r.z());  // on the link's joint axis
  }
  const Mat3 ic = 0.5 * (link.inertia_com_kgm2 + link.inertia_com_kgm2.transpose());
  const Mat3 io = ic + m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  SimTK::Mat33 io_s;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) io_s(a, b) = io(a, b);
  try {
    return SimTK::MassProperties(m, SimTK::Vec3(r.x(), r.y(), r.z()), SimTK::Inertia(io_s));
  } catch (const std::exception& e) {
    throw std::invalid_argument("plant: inertia of link " + std::to_string(i + 1) +
                                " rejected by Simbody: " + e.what());
  }
}

// Modified DH: ^{i-1}T_i = Rx(alpha) Tx(a) Rz(q) Tz(d). The pin's fixed frame F on the parent is
// Rx(alpha) Tx(a) (= rotation Rx(alpha), origin (a,0,0)); the pin turns Rz(q) about z_F; the
// mobilized frame M sits at Tz(d) from F, so in the body frame {i} it is X_BM = Tz(-d).
// A generic joint (origin set, d = 0): F is the origin itself.
SimTK::Transform jointFrameOnParent(const JointDescription& j) {
  if (j.origin) {
    const Mat3& R = j.origin->linear();
    const Vec3& p = j.origin->translation();
    SimTK::Mat33 r;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) r(a, b) = R(a, b);
    return SimTK::Transform(SimTK::Rotation(r), SimTK::Vec3(p.x(), p.y(), p.z()));
  }
  return SimTK::Transform(SimTK::Rotation(j.alpha_rad, SimTK::XAxis), SimTK::Vec3(j.a_m, 0, 0));
}

}  // namespace

std::unique_ptr<PumaSystem> buildPumaSystem(const RobotDescription& description,
                                            const PlantOptions& options) {
  auto ps = std::make_unique<PumaSystem>();
  const Vec3& g = description.gravity_mps2;
  ps->gravity = SimTK::Force::Gravity(ps->forces, ps->matter, SimTK::Vec3(g.x(), g.y(), g.z()));
  ps->torques = SimTK::Force::DiscreteForces(ps->forces, ps->matter);

  SimTK::MobilizedBody parent = ps->matter.Ground();
  for (std::size_t i = 0; i < kDof; ++i) {
    const JointDescription& j = description.joints[i];
    SimTK::Body::Rigid body(linkMassProperties(description.links[i], static_cast<int>(i)));
    ps->links[i] = SimTK::MobilizedBody::Pin(parent, jointFrameOnParent(j), body,
                                             SimTK::Transform(SimTK::Vec3(0, 0, -j.d_m)));
    parent = ps->links[i];
  }

  // kGround: the armature diag(G^2 Jm) as a force on the bare chain (armature_force.hpp).
  const bool armature =
      description.reflected_motor_inertia && options.rotor_mount == RotorMount::kGround;
  if (armature) {
    for (std::size_t i = 0; i < kDof; ++i) {
      const JointDescription& j = description.joints[i];
      if (j.motor_inertia_kgm2 <= 0.0) continue;
      ps->armature[static_cast<int>(i)] = j.reflectedInertia();
      ps->u_weights[static_cast<int>(i)] = std::max(1.0, std::abs(j.gear_ratio));
    }
    SimTK::Force::Custom(
        ps->forces,
        new ArmatureForce(ps->matter, ps->links, ps->gravity, ps->torques, description.joints,
                          options.friction, frictionLaw(options), ps->armature));
  }

  // Rotor bodies (kParent, kGroundBodies): inertia Jm about the spin axis z, thin-disc transverse
  // moments Jm/2 (the least the triangle inequality allows), tiny mass on the axis. Coupled
  // u_r = G u (rotor_coupler.hpp).
  std::vector<RotorPair> pairs;
  if (description.reflected_motor_inertia && !armature) {
    for (std::size_t i = 0; i < kDof; ++i) {
      const JointDescription& j = description.joints[i];
      const double jm = j.motor_inertia_kgm2;
      if (jm <= 0.0 || j.gear_ratio == 0.0) continue;
      SimTK::Body::Rigid body(SimTK::MassProperties(kTinyMassKg, SimTK::Vec3(0),
                                                    SimTK::Inertia(0.5 * jm, 0.5 * jm, jm)));
      const bool on_ground = options.rotor_mount != RotorMount::kParent;
      SimTK::MobilizedBody& mount =
          (on_ground || i == 0) ? ps->matter.updGround() : ps->links[i - 1];
      const SimTK::Transform x_pf = on_ground ? SimTK::Transform() : jointFrameOnParent(j);
      ps->rotors[i] = SimTK::MobilizedBody::Pin(mount, x_pf, body, SimTK::Transform());
      pairs.push_back({ps->rotors[i], ps->links[i], j.gear_ratio});
      ps->gear[static_cast<int>(i)] = j.gear_ratio;
    }
  }
  SimTK::Constraint::Custom coupler;
  if (!pairs.empty()) coupler = SimTK::Constraint::Custom(new RotorSpeedCoupler(ps->matter, pairs));

  if (options.friction)
    SimTK::Force::Custom(
        ps->forces, new JointFrictionForce(description.joints, frictionLaw(options), ps->links));

  SimTK::State s = ps->system.realizeTopology();
  ps->system.realizeModel(s);
  ps->system.realize(s, SimTK::Stage::Instance);
  if (!coupler.isEmptyHandle()) checkRotorCouplerLayout(coupler, s);
  if (armature) checkArmatureLayout(ps->links, s);
  ps->nu = s.getNU();
  ps->P = Eigen::MatrixXd::Zero(ps->nu, kDof);
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ps->P(int(ps->links[k].getFirstUIndex(s)), i) = 1.0;
    if (!ps->rotors[k].isEmptyHandle())
      ps->P(int(ps->rotors[k].getFirstUIndex(s)), i) = ps->gear[i];
  }
  return ps;
}

}  // namespace opspace::sim
