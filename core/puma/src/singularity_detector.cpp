#include "opspace/puma/singularity_detector.hpp"

#include <cmath>
#include <string>

#include "opspace/math/error.hpp"
#include "opspace/puma/puma_geometry.hpp"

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
  const SingularityMeasures m = computeSingularityMeasures(model, data.q);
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

}  // namespace opspace
