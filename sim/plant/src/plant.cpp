#include "opspace/plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "joint_friction.hpp"
#include "puma_system.hpp"

namespace opspace::sim {

struct Plant::Impl {
  RobotDescription description;
  PlantOptions options;
  std::unique_ptr<PumaSystem> ps;
  std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> integ;
  bool initialized = false;
  long steps_before = 0;     // integrator steps taken before the last initialize()
  long rejected_before = 0;  // and rejected
  long control_steps = 0;    // step() calls since setState()
  mutable SimTK::State scratch;
  mutable SimTK::Matrix m;
  mutable SimTK::Vector udot, residual;

  const SimTK::State& state(SimTK::Stage stage) const {
    const SimTK::State& s = integ->getState();
    ps->system.realize(s, stage);
    return s;
  }
  Vec6 jointUs(const SimTK::State& s) const {
    Vec6 v;
    for (int i = 0; i < kDof; ++i) v[i] = ps->links[static_cast<std::size_t>(i)].getOneU(s, 0);
    return v;
  }
  void setTorques(SimTK::State& s, const Vec6& tau) const {
    for (int i = 0; i < kDof; ++i)
      ps->torques.setOneMobilityForce(s, ps->links[static_cast<std::size_t>(i)],
                                      SimTK::MobilizerUIndex(0), tau[i]);
  }
  Vec6 project(const SimTK::Vector& v) const {  // P^T v
    Vec6 out;
    for (int i = 0; i < kDof; ++i) {
      out[i] = 0.0;
      for (int r = 0; r < ps->nu; ++r) out[i] += ps->P(r, i) * v[r];
    }
    return out;
  }
};

Plant::Plant(const RobotDescription& description, const PlantOptions& options)
    : impl_(std::make_unique<Impl>()) {
  for (std::size_t i = 0; i < kDof; ++i)
    if (!(description.joints[i].torque_limit_Nm > 0.0))
      throw std::invalid_argument("plant: joint " + std::to_string(i + 1) +
                                  " needs a torque limit > 0");
  if (!(options.control_period_s > 0.0) || !(options.integrator_accuracy > 0.0) ||
      !(options.coulomb_velocity_rad_s > 0.0))
    throw std::invalid_argument("plant: control period, accuracy and Coulomb velocity must be > 0");
  if (!(options.breakaway_ratio >= 1.0) || !(options.stribeck_velocity_rad_s > 0.0))
    throw std::invalid_argument("plant: breakaway ratio must be >= 1, Stribeck velocity > 0");
  impl_->description = description;
  impl_->options = options;
  impl_->ps = buildPumaSystem(description, options);
  impl_->integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(impl_->ps->system);
  impl_->integ->setAccuracy(options.integrator_accuracy);
  impl_->integ->setAllowInterpolation(false);  // land exactly on each control instant
  impl_->m.resize(impl_->ps->nu, impl_->ps->nu);
  impl_->udot.resize(impl_->ps->nu);
  impl_->residual.resize(impl_->ps->nu);
  setState(Vec6::Zero(), Vec6::Zero());
}

Plant::~Plant() = default;

void Plant::setState(const Vec6& q, const Vec6& qd) {
  Impl& d = *impl_;
  SimTK::State s = d.ps->system.getDefaultState();
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    d.ps->links[k].setOneQ(s, 0, q[i]);
    d.ps->links[k].setOneU(s, 0, qd[i]);
    // Rotors set here, on the couplers (u_r = G u; q_r = G q only for tidiness, it is free):
    // an Assembler would move the links instead.
    if (!d.ps->rotors[k].isEmptyHandle()) {
      d.ps->rotors[k].setOneQ(s, 0, d.ps->gear[i] * q[i]);
      d.ps->rotors[k].setOneU(s, 0, d.ps->gear[i] * qd[i]);
    }
  }
  s.setTime(0.0);
  // Armature: error weights in motor units. Simbody scales each u's error by min(w, 1/|u|) (w the
  // weight, 1 by default). A rotor body's speed G u with w = 1 gave the joint min(|G|, 1/|u|);
  // w = |G| on the joint keeps that accuracy without the rotor state (docs/plant.md).
  if (d.ps->armature.any()) {
    d.ps->system.realizeModel(s);  // weights exist from Stage::Model on
    for (int k = 0; k < kDof; ++k) s.updUWeights()[k] = d.ps->u_weights[k];
  }
  if (d.initialized) {
    d.steps_before += d.integ->getNumStepsTaken();
    d.rejected_before += d.integ->getNumStepsAttempted() - d.integ->getNumStepsTaken();
  }
  d.integ->initialize(s);
  d.initialized = true;
  d.control_steps = 0;
}

Vec6 Plant::q() const {
  const SimTK::State& s = impl_->integ->getState();
  Vec6 v;
  for (int i = 0; i < kDof; ++i) v[i] = impl_->ps->links[static_cast<std::size_t>(i)].getOneQ(s, 0);
  return v;
}

Vec6 Plant::qd() const {
  return impl_->jointUs(impl_->integ->getState());
}

double Plant::time() const {
  return impl_->integ->getTime();
}

Vec6 Plant::step(const Vec6& tau_cmd) {
  Impl& d = *impl_;
  Vec6 tau;
  for (int i = 0; i < kDof; ++i) {
    if (!std::isfinite(tau_cmd[i]))
      throw std::domain_error("plant: non-finite torque command on joint " + std::to_string(i + 1));
    const double lim = d.description.joints[static_cast<std::size_t>(i)].torque_limit_Nm;
    tau[i] = std::clamp(tau_cmd[i], -lim, lim);
  }
  // Zero-order hold: change the held torque at the control instant, then tell the integrator
  // its state changed so it does not reuse the derivative of the previous interval.
  d.setTorques(d.integ->updAdvancedState(), tau);
  d.integ->reinitialize(SimTK::Stage::Dynamics, false);
  const double t_end = static_cast<double>(d.control_steps + 1) * d.options.control_period_s;
  for (int calls = 0; d.integ->getTime() < t_end; ++calls) {
    if (calls > 100000) throw std::runtime_error("plant: integrator made no progress");
    d.integ->stepTo(t_end, t_end);
  }
  ++d.control_steps;
  return tau;
}

double Plant::kineticEnergy() const {
  const Vec6 v = qd();  // armature: + 1/2 sum G^2 Jm q'^2
  return impl_->ps->system.calcKineticEnergy(impl_->state(SimTK::Stage::Velocity)) +
         0.5 * v.dot(impl_->ps->armature.cwiseProduct(v));
}

double Plant::potentialEnergy() const {
  return impl_->ps->system.calcPotentialEnergy(impl_->state(SimTK::Stage::Dynamics));
}

Mat6 Plant::massMatrix() const {
  const Impl& d = *impl_;
  d.ps->matter.calcM(d.state(SimTK::Stage::Position), d.m);
  Eigen::MatrixXd m(d.ps->nu, d.ps->nu);
  for (int r = 0; r < d.ps->nu; ++r)
    for (int c = 0; c < d.ps->nu; ++c) m(r, c) = d.m(r, c);
  return d.ps->P.transpose() * m * d.ps->P + Mat6(d.ps->armature.asDiagonal());
}

Vec6 Plant::inverseDynamics(const Vec6& qdd) const {
  const Impl& d = *impl_;
  const SimTK::State& s = d.state(SimTK::Stage::Velocity);
  for (int r = 0; r < d.ps->nu; ++r) d.udot[r] = d.ps->P.row(r).dot(qdd);
  // residual = M udot + C(q, u) - f_gravity; the coupler forces drop out under P^T. The armature
  // force is not applied here: its torque D qdd is added.
  d.ps->matter.calcResidualForceIgnoringConstraints(
      s, SimTK::Vector(), d.ps->gravity.getBodyForces(s), d.udot, d.residual);
  return d.project(d.residual) + d.ps->armature.cwiseProduct(qdd);
}

Vec6 Plant::forwardDynamics(const Vec6& tau) const {
  const Impl& d = *impl_;
  d.scratch = d.integ->getState();
  d.setTorques(d.scratch, tau);
  d.ps->system.realize(d.scratch, SimTK::Stage::Acceleration);
  Vec6 qdd;
  for (int i = 0; i < kDof; ++i)
    qdd[i] = d.ps->links[static_cast<std::size_t>(i)].getOneUDot(d.scratch, 0);
  return qdd;
}

Vec6 Plant::frictionTorque(const Vec6& qd) const {
  if (!impl_->options.friction) return Vec6::Zero();
  return jointFrictionTorque(impl_->description.joints, frictionLaw(impl_->options), qd);
}

Iso3 Plant::linkFrame(int i) const {
  if (i < 1 || i > kDof) throw std::out_of_range("plant: link frame index must be 1..6");
  const SimTK::Transform x = impl_->ps->links[static_cast<std::size_t>(i - 1)].getBodyTransform(
      impl_->state(SimTK::Stage::Position));
  Iso3 t = Iso3::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = x.R().asMat33()(r, c);
    t.translation()[r] = x.p()[r];
  }
  return t;
}

long Plant::integratorSteps() const {
  return impl_->steps_before + impl_->integ->getNumStepsTaken();
}

long Plant::rejectedSteps() const {
  return impl_->rejected_before + impl_->integ->getNumStepsAttempted() -
         impl_->integ->getNumStepsTaken();
}

}  // namespace opspace::sim
