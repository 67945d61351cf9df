#include "opspace/singularity_detector.hpp"

#include <cmath>
#include <string>

#include "opspace/error.hpp"

namespace opspace {

namespace {

void check(const SingularityThresholds& th, const char* name) {
  if (!(th.enter > 0.0) || !(th.exit > th.enter))
    throw ConfigError(std::string("singularity detector: ") + name +
                      ": need 0 < enter < exit, got " + "enter " + std::to_string(th.enter) +
                      ", exit " + std::to_string(th.exit));
}

// Hysteresis of one singularity: enter below `enter`, leave above `exit`.
bool latch(bool was_active, double measure, const SingularityThresholds& th) {
  const double m = std::abs(measure);
  return was_active ? !(m > th.exit) : m < th.enter;
}

}  // namespace

double singularityWeight(double measure, const SingularityThresholds& th) {
  const double m = std::abs(measure);
  if (m <= th.enter) return 1.0;
  if (m >= th.exit) return 0.0;
  const double s = (th.exit - m) / (th.exit - th.enter);
  return s * s * (3.0 - 2.0 * s);  // smoothstep: C1, w' = 0 at both ends
}

int singularityType(unsigned active) {
  if (active & (kHeadLock | kWristLock)) return 2;
  return (active & kElbowLock) ? 1 : 0;
}

int singularityCount(unsigned active) {
  return ((active & kHeadLock) ? 1 : 0) + ((active & kElbowLock) ? 1 : 0) +
         ((active & kWristLock) ? 1 : 0);
}

SingularityDetector::SingularityDetector(const SingularityDetectorConfig& config)
    : config_(config) {
  if (config.enabled & kHeadLock) check(config.head, "head");
  if (config.enabled & kElbowLock) check(config.elbow, "elbow");
  if (config.enabled & kWristLock) check(config.wrist, "wrist");
}

void SingularityDetector::reset() {
  active_ = full_weight_ = released_ = entered_ = weight_released_ = weight_armed_ = kNoSingularity;
  exited_ = false;
}

void SingularityDetector::update(const Model& model, const Data& data, SingularitySet& set) {
  const SingularityMeasures& m = data.measures;
  const unsigned on = config_.enabled;
  unsigned next = kNoSingularity;
  if ((on & kHeadLock) && latch(active_ & kHeadLock, m.head_m, config_.head)) next |= kHeadLock;
  if ((on & kElbowLock) && latch(active_ & kElbowLock, m.elbow_m, config_.elbow))
    next |= kElbowLock;
  if ((on & kWristLock) && latch(active_ & kWristLock, m.wrist, config_.wrist)) next |= kWristLock;
  exited_ = active_ != kNoSingularity && next == kNoSingularity;
  released_ = active_ & ~next;
  entered_ = next & ~active_;
  active_ = next;
  weight_armed_ |= entered_;

  computeDegenerateDirections(model, data, set);
  set.active = next;
  set.head_weight = (on & kHeadLock) ? singularityWeight(m.head_m, config_.head) : 0.0;
  set.elbow_weight = (on & kElbowLock) ? singularityWeight(m.elbow_m, config_.elbow) : 0.0;
  set.wrist_weight = (on & kWristLock) ? singularityWeight(m.wrist, config_.wrist) : 0.0;
  const unsigned full = (set.head_weight >= 1.0 ? kHeadLock : 0u) |
                        (set.elbow_weight >= 1.0 ? kElbowLock : 0u) |
                        (set.wrist_weight >= 1.0 ? kWristLock : 0u);
  weight_released_ = full_weight_ & ~full & weight_armed_;
  weight_armed_ &= ~weight_released_;
  full_weight_ = full;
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
