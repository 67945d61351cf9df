// The singular window of a run, taken from the REFERENCE PATH before the run (not from the arm's
// state), so that it is the same for every controller and for a scenario's nonsingular twin.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "opspace/config/scenario.hpp"
#include "opspace/runner/metrics.hpp"

namespace opspace {

/// Margin added on each side of the singular stretch of the path (s), issue 12 section 4.
inline constexpr double kSingularWindowMargin_s = 0.2;

/// The times t_k = k dt (k = 0 .. cycles - 1) at which the host's detector (host_measure.hpp)
/// flags the joint configuration that follows the scenario's original trajectory, starting at
/// q0: on a PUMA-structured arm the closed-form IK (puma_ik.hpp) of each desired pose, the
/// solution nearest to the previous one, flagged by HostDetector; on any other arm damped Newton
/// (ik.hpp) from the previous solution, flagged when sigma_min of diag(I/L, I) J_0 is below
/// HostSigmaDetector::kSigma. A pose out of reach counts as singular (on the PUMA the path is
/// then beyond the elbow-lock surface that bounds the workspace). Window: [first - margin,
/// last + margin]; none when no sample is flagged. Reads s.robot, q0, waypoints, rate_hz and
/// duration_s only: pathWindowKey names what it reads.
std::optional<TimeWindow> pathSingularWindow(const Scenario& s);

/// Everything pathSingularWindow reads, as text that is equal exactly when the inputs are: the
/// robot's kinematic and dynamic numbers (every field of RobotDescription but its file names,
/// poses and drawing sizes; doubles by their bits), q0, the waypoints, the rate and the duration.
std::string pathWindowKey(const Scenario& s);

/// pathSingularWindow, each result kept for the process by its inputs (pathWindowKey): a process
/// that runs many runs of one scenario (the bench's run batches, a sweep's shard) follows the
/// path once (about 10 % of a 4 s MuJoCo run). Keeps the last kCapacity paths. Not thread-safe:
/// one per thread of runs.
class SingularWindowCache {
 public:
  static constexpr std::size_t kCapacity = 8;
  /// pathSingularWindow(s), from the cache when its inputs were seen.
  std::optional<TimeWindow> computePathWindow(const Scenario& s);
  long hits() const { return hits_; }
  long misses() const { return misses_; }

 private:
  std::vector<std::pair<std::string, std::optional<TimeWindow>>> entries_;  ///< Oldest first.
  long hits_ = 0, misses_ = 0;
};

/// The window a run of `s` uses: that of metrics.window_from (a twin's singular sibling,
/// `window_sibling` when already loaded, else loaded here: loadWindowSibling) when set, else its
/// own; clipped to the run's times [0, (cycles - 1) dt]. Throws ConfigError naming the
/// window_from key when the sibling scenario cannot be loaded. `cache`: where paths already
/// followed are kept (nullptr: follow it here).
std::optional<TimeWindow> runSingularWindow(const Scenario& s,
                                            const Scenario* window_sibling = nullptr,
                                            SingularWindowCache* cache = nullptr);

}  // namespace opspace
