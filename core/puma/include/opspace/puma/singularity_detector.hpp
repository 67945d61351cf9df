// PUMA singularity detector (paper eq. 6 with the erratum, docs/notation.md): hysteresis on the
// measures head_m, elbow_m (m) and wrist = S5, a smooth blend weight per singularity, and the
// degenerate directions of computeDegenerateDirections. Shared by the strategies; no allocation.
#pragma once

#include "opspace/puma/singularity_set.hpp"

namespace opspace {

/// Thresholds on |measure|: a singularity becomes active when |m| < enter and stops being active
/// when |m| > exit (0 < enter < exit); in between it keeps its previous state (hysteresis).
struct SingularityThresholds {
  double enter = 0.0;
  double exit = 0.0;
};

struct SingularityDetectorConfig {
  unsigned enabled = kHeadLock | kElbowLock | kWristLock;  ///< SingularityFlag bits to watch.
  SingularityThresholds head{0.04, 0.07};   ///< |head_m| (m): wrist centre to the z1-y1 plane.
  SingularityThresholds elbow{0.03, 0.05};  ///< |elbow_m| (m): 4.0 and 6.6 deg from the stretch.
  SingularityThresholds wrist{0.10, 0.17};  ///< |S5|: 5.7 and 9.8 deg of q5.
};

/// Blend weight, C1 in |m|: 1 for |m| <= enter, 0 for |m| >= exit, smoothstep in between:
/// s = (exit - |m|) / (exit - enter), w = s^2 (3 - 2 s). Independent of the hysteresis state.
double singularityWeight(double measure, const SingularityThresholds& th);

/// Khatib's type of an active set: 0 none, 1 elbow lock only, 2 if head or wrist lock is active
/// (a type-2 singularity needs the null-space motion that shifts the degenerate direction, so the
/// set is reported as type 2 whenever one is present).
int singularityType(unsigned active);

/// Number of set bits of a SingularityFlag set.
int singularityCount(unsigned active);

class SingularityDetector {
 public:
  SingularityDetector() = default;
  /// Throws ConfigError unless 0 < enter < exit for every enabled singularity.
  explicit SingularityDetector(const SingularityDetectorConfig& config);

  const SingularityDetectorConfig& config() const { return config_; }
  /// Forgets the hysteresis state (nothing active).
  void reset();
  /// From the measures at data.q (computeSingularityMeasures): updates the hysteresis state and
  /// fills `set`: active bits, the three directions (always), and the weights (0 for disabled
  /// ones).
  void update(const Model& model, const Data& data, SingularitySet& set);
  unsigned active() const { return active_; }
  /// True on the one update at which the active set went from non-empty to empty (Section 8).
  bool exited() const { return exited_; }
  /// Bits active before the last update and not after it: a full or a partial exit (one of two
  /// locks released while the other stays), the cycle a switched row regains its weight.
  unsigned released() const { return released_; }
  /// Bits active after the last update and not before it: an entry (full or partial, one lock
  /// added to another), the cycle a switched row loses its weight.
  unsigned entered() const { return entered_; }
  /// Bits whose blend weight was 1 at the previous update and is below 1 now: the cycle a blended
  /// row starts to come back (its weight keeps falling to 0 over the next cycles). At most once
  /// per activation of the hysteresis (armed when the bit enters, disarmed when it fires): the
  /// weight leaves 1 where |m| crosses `enter`, and measurement noise there would make it leave
  /// and regain 1 on successive cycles; re-arming needs |m| > exit and then < enter again, a
  /// gap (exit - enter: 0.07 in |S5|, 0.02 m in elbow_m, 0.03 m in head_m) hundreds of times the
  /// noise of the measures (3 sigma of the realistic encoder, 1.05e-4 rad of q, is 1.05e-4 in S5).
  unsigned weightReleased() const { return weight_released_; }

 private:
  SingularityDetectorConfig config_;
  unsigned active_ = kNoSingularity;
  unsigned full_weight_ = kNoSingularity;  ///< Bits whose weight was 1 at the last update.
  unsigned released_ = kNoSingularity, entered_ = kNoSingularity;
  unsigned weight_released_ = kNoSingularity;
  unsigned weight_armed_ = kNoSingularity;  ///< Bits whose weight release may still fire.
  bool exited_ = false;
};

}  // namespace opspace
