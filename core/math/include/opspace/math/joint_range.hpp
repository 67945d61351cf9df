// Joint ranges, wrap-aware. The plant has no stops and counts turns, so q and q + 2 pi are the
// same physical pose of a joint: a joint whose range spans less than one turn is compared with
// its range through the equivalent of q nearest to the range. A joint whose range spans a turn or
// more (multi-turn, e.g. the PUMA's q4 and q6) has no such equivalent: its angle is never wrapped.
#pragma once

#include <cmath>

namespace opspace {

/// remainder(x, 2 pi): x less the nearest multiple of 2 pi, in [-pi, pi] (IEEE remainder, exact).
/// For |x| <= pi (most calls: atan2's results, differences of nearby angles) that is x itself,
/// returned without libm's call (about 60 instructions with its error handling).
inline double wrapAngle(double x) {
  constexpr double kHalfTurn = 3.14159265358979323846;
  return std::abs(x) <= kHalfTurn ? x : std::remainder(x, 2.0 * kHalfTurn);
}

/// The equivalent q + 2 pi k nearest to the range [lo, hi] (rad): q itself when the range spans
/// 2 pi or more, or when q is inside it. For hi - lo < 2 pi the equivalent nearest to the range's
/// centre c is also the one nearest to the range: c + remainder(q - c, 2 pi), in [c - pi, c + pi].
/// Outside, the result jumps from one side of the range to the other half way through the gap
/// (c + pi), where both limits are equally far.
inline double wrapIntoRange(double q, double lo, double hi) {
  constexpr double kTurn = 2.0 * 3.14159265358979323846;
  if (hi - lo >= kTurn || (q >= lo && q <= hi)) return q;
  const double c = 0.5 * (lo + hi);
  return c + wrapAngle(q - c);
}

/// True when q (any number of turns for a joint of less than one turn) lies in [lo, hi].
inline bool insideRange(double q, double lo, double hi) {
  const double w = wrapIntoRange(q, lo, hi);
  return w >= lo && w <= hi;
}

}  // namespace opspace
