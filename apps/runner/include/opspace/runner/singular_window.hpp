// The singular window of a run, taken from the REFERENCE PATH before the run (not from the arm's
// state), so that it is the same for every controller and for a scenario's nonsingular twin.
#pragma once

#include <optional>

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
/// last + margin]; none when no sample is flagged.
std::optional<TimeWindow> pathSingularWindow(const Scenario& s);

/// The window a run of `s` uses: that of metrics.window_from (a twin's singular sibling,
/// `window_sibling` when already loaded, else loaded here: loadWindowSibling) when set, else its
/// own; clipped to the run's times [0, (cycles - 1) dt]. Throws ConfigError naming the
/// window_from key when the sibling scenario cannot be loaded.
std::optional<TimeWindow> runSingularWindow(const Scenario& s,
                                            const Scenario* window_sibling = nullptr);

}  // namespace opspace
