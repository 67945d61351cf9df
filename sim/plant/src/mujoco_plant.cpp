#include "mujoco_plant.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engines.hpp"
#include "friction_law.hpp"
#include "mujoco_model.hpp"

namespace opspace::sim {
namespace {

// MuJoCo's callbacks and message handlers are process globals: one live plant owns them.
std::atomic<bool> g_live{false};
struct FrictionHook {
  bool on = false;
  std::array<JointDescription, kDof> joints;
  FrictionLaw law;
};
FrictionHook g_friction;

// mjcb_passive: called inside mj_passive, i.e. at every mj_forward, so at each RK4 stage.
void passiveFriction(const mjModel*, mjData* d) {
  if (!g_friction.on) return;
  const Vec6 tau =
      jointFrictionTorque(g_friction.joints, g_friction.law, Vec6(Eigen::Map<const Vec6>(d->qvel)));
  for (int i = 0; i < kDof; ++i) d->qfrc_passive[i] += tau[i];
}

// Default handlers print to stdout and append to MUJOCO_LOG.TXT in the working folder (outside
// the folder a user names): errors throw instead, warnings are read from mjData's counters.
void onError(const char* msg) {
  throw std::runtime_error(std::string("plant: MuJoCo error: ") + msg);
}
void onWarning(const char*) {}

void checkOptions(const PlantOptions& o, const MujocoOptions& mo) {
  if (o.rotor_mount == RotorMount::kParent)
    throw std::invalid_argument(
        "plant: engine mujoco has no equivalent of rotor_mount 'parent' (rotor bodies on the "
        "parent link); use 'ground' (armature G^2 Jm) or engine simbody");
  if (!(o.control_period_s > 0.0) || !(o.coulomb_velocity_rad_s > 0.0))
    throw std::invalid_argument("plant: control period and Coulomb velocity must be > 0");
  if (!(o.breakaway_ratio >= 1.0) || !(o.stribeck_velocity_rad_s > 0.0))
    throw std::invalid_argument("plant: breakaway ratio must be >= 1, Stribeck velocity > 0");
  if (mo.substeps < 1 || mo.substeps > 1000)
    throw std::invalid_argument("plant: MuJoCo substeps must be in [1, 1000]");
}

}  // namespace

MujocoPlant::MujocoPlant(const RobotDescription& description, const PlantOptions& options,
                         const MujocoOptions& mujoco)
    : description_(description), options_(options), substeps_(mujoco.substeps) {
  checkOptions(options, mujoco);
  for (std::size_t i = 0; i < kDof; ++i)
    if (!(description.joints[i].torque_limit_Nm > 0.0))
      throw std::invalid_argument("plant: joint " + std::to_string(i + 1) +
                                  " needs a torque limit > 0");
  if (g_live.exchange(true))
    throw std::logic_error(
        "plant: one MuJoCo plant per process (mjcb_passive, which applies the friction, is "
        "global)");
  try {
    mju_user_error = onError;
    mju_user_warning = onWarning;
    m_ = compileMujocoModel(
        mujocoModelXml(description, options, options.control_period_s / substeps_));
    if (m_->nv != kDof) throw std::logic_error("plant: MuJoCo model has the wrong number of dofs");
    d_ = mj_makeData(m_);
    scratch_ = mj_makeData(m_);
  } catch (...) {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
    g_live = false;
    throw;
  }
  g_friction.on = options.friction;
  g_friction.joints = description.joints;
  g_friction.law = frictionLaw(options);
  mjcb_passive = passiveFriction;
  setState(Vec6::Zero(), Vec6::Zero());
}

MujocoPlant::~MujocoPlant() {
  mjcb_passive = nullptr;
  g_friction.on = false;
  mj_deleteData(scratch_);
  mj_deleteData(d_);
  mj_deleteModel(m_);
  mju_user_error = nullptr;
  mju_user_warning = nullptr;
  g_live = false;
}

void MujocoPlant::setState(const Vec6& q, const Vec6& qd) {
  mj_resetData(m_, d_);
  for (int i = 0; i < kDof; ++i) {
    d_->qpos[i] = q[i];
    d_->qvel[i] = qd[i];
  }
  d_->time = 0.0;
  control_steps_ = 0;
}

Vec6 MujocoPlant::q() const {
  return Eigen::Map<const Vec6>(d_->qpos);
}

Vec6 MujocoPlant::qd() const {
  return Eigen::Map<const Vec6>(d_->qvel);
}

double MujocoPlant::time() const {
  return static_cast<double>(control_steps_) * options_.control_period_s;
}

Vec6 MujocoPlant::step(const Vec6& tau_cmd) {
  Vec6 tau;
  for (int i = 0; i < kDof; ++i) {
    if (!std::isfinite(tau_cmd[i]))
      throw std::domain_error("plant: non-finite torque command on joint " + std::to_string(i + 1));
    const double lim = description_.joints[static_cast<std::size_t>(i)].torque_limit_Nm;
    tau[i] = std::clamp(tau_cmd[i], -lim, lim);
  }
  // Zero-order hold: the generalized force is held over the period's RK4 steps.
  for (int i = 0; i < kDof; ++i) d_->qfrc_applied[i] = tau[i];
  for (int k = 0; k < substeps_; ++k) {
    mj_step(m_, d_);
    ++steps_;
  }
  // MuJoCo resets the state after a bad qpos/qvel/qacc (mj_checkPos/Vel/Acc) and only warns.
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC})
    if (d_->warning[w].number > 0)
      throw std::runtime_error("plant: MuJoCo found a non-finite or huge state (unstable)");
  // The model has no constraint rows (njmax = 1, mujoco_model.hpp): were one dropped, say so.
  if (d_->warning[mjWARN_CNSTRFULL].number > 0 || d_->warning[mjWARN_CONTACTFULL].number > 0)
    throw std::logic_error("plant: MuJoCo ran out of constraint rows (the model should have none)");
  ++control_steps_;
  return tau;
}

mjData* MujocoPlant::scratchAt(const Vec6& tau) const {
  mj_copyData(scratch_, m_, d_);
  for (int i = 0; i < kDof; ++i) scratch_->qfrc_applied[i] = tau[i];
  mj_forward(m_, scratch_);
  return scratch_;
}

Mat6 MujocoPlant::massMatrix() const {
  mjData* s = scratchAt(Vec6::Zero());
  Eigen::Matrix<double, kDof, kDof, Eigen::RowMajor> m;
  mj_fullM(m_, m.data(), s->qM);  // qM holds the armature on its diagonal
  return m;
}

Vec6 MujocoPlant::inverseDynamics(const Vec6& qdd) const {
  mjData* s = scratchAt(Vec6::Zero());
  for (int i = 0; i < kDof; ++i) s->qacc[i] = qdd[i];
  Vec6 tau;
  mj_rne(m_, s, 1, tau.data());  // M_links qdd + C + g (bodies only; no passive forces)
  for (int i = 0; i < kDof; ++i) tau[i] += m_->dof_armature[i] * qdd[i];
  return tau;
}

Vec6 MujocoPlant::forwardDynamics(const Vec6& tau) const {
  return Eigen::Map<const Vec6>(scratchAt(tau)->qacc);
}

Iso3 MujocoPlant::linkFrame(int i) const {
  if (i < 1 || i > kDof) throw std::out_of_range("plant: link frame index must be 1..6");
  const mjData* s = scratchAt(Vec6::Zero());
  Iso3 t = Iso3::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = s->xmat[9 * i + 3 * r + c];
    t.translation()[r] = s->xpos[3 * i + r];
  }
  return t;
}

// mj_energyPos/Vel compute only with the energy flag on, which would cost every step: here.
double MujocoPlant::kineticEnergy() const {
  mjData* s = scratchAt(Vec6::Zero());
  Vec6 mv;
  mj_mulM(m_, s, mv.data(), s->qvel);  // M holds the armature: 1/2 v^T M v includes it
  return 0.5 * mv.dot(Eigen::Map<const Vec6>(s->qvel));
}

double MujocoPlant::potentialEnergy() const {
  const mjData* s = scratchAt(Vec6::Zero());
  double v = 0.0;  // sum -m g . x_com
  for (int b = 1; b < m_->nbody; ++b)
    for (int k = 0; k < 3; ++k) v -= m_->body_mass[b] * m_->opt.gravity[k] * s->xipos[3 * b + k];
  return v;
}

long MujocoPlant::integratorSteps() const {
  return steps_;
}

std::unique_ptr<PlantEngine> makeMujocoPlant(const RobotDescription& description,
                                             const PlantOptions& options,
                                             const MujocoOptions& mujoco) {
  return std::make_unique<MujocoPlant>(description, options, mujoco);
}

}  // namespace opspace::sim
