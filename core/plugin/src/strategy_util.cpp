#include "opspace/plugin/strategy_util.hpp"

namespace opspace {

Vec6 computePotentialsTorque(const StrategyInput& in, const Vec6& task_accel,
                             const SingularitySet& singular) {
  Vec6 sum = Vec6::Zero();
  const PotentialInput pin{in.model, in.data, in.desired, task_accel, singular, in.t};
  for (std::size_t i = 0; i < in.num_potentials; ++i) {
    Vec6 g0 = Vec6::Zero();
    in.potentials[i]->compute(pin, g0);
    sum += g0;
  }
  return sum;
}

const ParamTable<OscFallback>& oscFallbackParams() {
  static const ParamTable<OscFallback> t = ParamTable<OscFallback>().real(
      "rcond_min", 1e-12, "", 0.0, 1e-2,
      "Reciprocal condition of J A^-1 J^T below which the solve reports 'singular' "
      "and the torque falls back to b + g - A kd q' (kd: safety.fallback_kd_per_s)",
      &OscFallback::rcond_min);
  return t;
}

void addOscFallbackParams(ParamSchema& s) {
  for (const auto& spec : oscFallbackParams().schema().specs()) s.add(spec);
}

OscFallback oscFallbackFromParams(const Params& p) {
  return oscFallbackParams().read(p);
}

void finishOscCycle(const StrategyInput& in, const OscWorkspace& ws, SolveStatus status,
                    const Vec6& task_accel, StrategyOutput& out) {
  out.status = status;
  if (status != SolveStatus::kOk) {
    out.mode = "singular_hold";
    out.tau = computeSafeHoldTorque(in.data, in.safe_hold_kd);
    return;
  }
  const Vec6 gamma0 = computePotentialsTorque(in, task_accel, out.singular);
  out.tau = computeOscTorque(in.data, ws, gamma0, in.compensation);
}

void computeCollapsedControl(const StrategyInput& in, const CollapseSpec& spec,
                             CollapseWorkspace& ws, const OscFallback& fallback,
                             StrategyOutput& out) {
  const Vec6 f_star = computeTaskAccel(in.gains, in.data, in.desired);
  out.rows_removed = collapseTask(spec, in.data, f_star, ws);
  out.damping = ws.damping.size() > 0 ? ws.damping.maxCoeff() : 0.0;
  out.mode = ws.blended > 0 ? "blending" : (out.rows_removed > 0 ? "collapsed" : "osc");
  if (ws.osc.rows() == 0) {  // every direction removed: N = I
    out.status = SolveStatus::kOk;
    const Vec6 gamma0 = computePotentialsTorque(in, f_star, out.singular);
    out.tau =
        gamma0 + (in.compensation == NullSpaceCompensation::kFull ? Vec6(in.data.b + in.data.g)
                                                                  : Vec6::Zero());
    return;
  }
  const SolveStatus status = computeCollapsedTaskInertia(in.data, ws, fallback.rcond_min);
  finishOscCycle(in, ws.osc, status, f_star, out);
}

namespace {

using DetectorTable = ParamTable<SingularityDetectorConfig>;

auto enables(unsigned bit) {
  return [bit](SingularityDetectorConfig& c, bool on) {
    c.enabled = on ? c.enabled | bit : c.enabled & ~bit;
  };
}

template <double SingularityThresholds::*bound>
auto threshold(SingularityThresholds SingularityDetectorConfig::*lock) {
  return [lock](SingularityDetectorConfig& c, double v) { (c.*lock).*bound = v; };
}

DetectorTable makeDetectorTable() {
  using C = SingularityDetectorConfig;
  const C d;
  constexpr auto enter = &SingularityThresholds::enter;
  constexpr auto exit = &SingularityThresholds::exit;
  DetectorTable t;
  t.flag("detect_head", true, "Watch the head lock (a2 C2 + a3 C23 + d4 S23 = 0, eq. 6)",
         enables(kHeadLock))
      .flag("detect_elbow", true, "Watch the elbow lock (d4 C3 - a3 S3 = 0, eq. 6)",
            enables(kElbowLock))
      .flag("detect_wrist", true, "Watch the wrist lock (S5 = 0, eq. 6)", enables(kWristLock))
      .real("head_enter_m", d.head.enter, "m", 0.0, 1.0, "Head lock active below this |head_m|",
            threshold<enter>(&C::head))
      .real("head_exit_m", d.head.exit, "m", 0.0, 1.0, "Head lock released above this |head_m|",
            threshold<exit>(&C::head))
      .real("elbow_enter_m", d.elbow.enter, "m", 0.0, 1.0,
            "Elbow lock active below this |d4 C3 - a3 S3|", threshold<enter>(&C::elbow))
      .real("elbow_exit_m", d.elbow.exit, "m", 0.0, 1.0,
            "Elbow lock released above this |d4 C3 - a3 S3|", threshold<exit>(&C::elbow))
      .real("wrist_enter", d.wrist.enter, "", 0.0, 1.0, "Wrist lock active below this |S5|",
            threshold<enter>(&C::wrist))
      .real("wrist_exit", d.wrist.exit, "", 0.0, 1.0, "Wrist lock released above this |S5|",
            threshold<exit>(&C::wrist))
      .check([](const C& c) { const SingularityDetector check_only(c); });  // 0 < enter < exit
  return t;
}

}  // namespace

const ParamTable<SingularityDetectorConfig>& singularityDetectorParams() {
  static const DetectorTable t = makeDetectorTable();
  return t;
}

void addSingularityDetectorParams(ParamSchema& s) {
  for (const auto& spec : singularityDetectorParams().schema().specs()) s.add(spec);
}

SingularityDetectorConfig singularityDetectorConfig(const Params& p) {
  return singularityDetectorParams().read(p);
}

}  // namespace opspace
