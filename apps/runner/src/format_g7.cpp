#include "opspace/runner/format_g7.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace opspace {

namespace {

// 10^0 .. 10^22: every one exact in a double, so that a * 10^k and a / 10^k round once.
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kMaxPow = 22;

// a 10^k for |k| <= 22, one rounding (relative error <= 2^-53).
double scaleByPow10(double a, int k) {
  return k >= 0 ? a * kPow10[k] : a / kPow10[-k];
}

// The seven significant digits of a > 0, correctly rounded, as n in [10^6, 10^7) with a ~ n
// 10^(e - 6); false when the scaled value lies too near a rounding midpoint to tell, or when a
// is outside the exact powers' reach.
bool computeSevenDigits(double a, std::int64_t& n, int& e) {
  // floor(log10 a) is floor(e2 log10 2) or one more, e2 the binary exponent (a is normal here).
  std::uint64_t bits = 0;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  e = static_cast<int>(std::floor(e2 * 0.30102999566398120));
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (6 - e > kMaxPow || e - 6 > kMaxPow) return false;
    const double y = scaleByPow10(a, 6 - e);  // = t (1 + d), |d| <= 2^-53, t the exact value
    if (y < 1e6) {
      --e;
      continue;
    }
    if (y >= 1e7) {
      ++e;
      continue;
    }
    const double whole = static_cast<double>(static_cast<std::int64_t>(y));  // floor: y > 0
    const double frac = y - whole;                                           // exact (y < 2^24)
    // |y - t| <= 2^-53 * 1e7 < 1.2e-9: farther than that from .5, t rounds the same way.
    if (std::abs(frac - 0.5) <= 2e-9) return false;
    n = static_cast<std::int64_t>(whole) + (frac > 0.5 ? 1 : 0);
    if (n == 10000000) {
      n = 1000000;
      ++e;
    }
    return true;
  }
  return false;
}

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// The seven digits of n in [10^6, 10^7) into d[0, 7), in pairs (three steps deep, not seven).
void putSevenDigits(char* d, std::int64_t n) {
  const auto hi = static_cast<unsigned>(n / 10000), lo = static_cast<unsigned>(n % 10000);
  d[0] = static_cast<char>('0' + hi / 100);
  std::memcpy(d + 1, kPairs + 2 * (hi % 100), 2);
  std::memcpy(d + 3, kPairs + 2 * (lo / 100), 2);
  std::memcpy(d + 5, kPairs + 2 * (lo % 100), 2);
}

}  // namespace

char* formatG7(char* first, char* last, double v) {
  if (last - first < 16 || !std::isfinite(v) || v == 0.0) return nullptr;
  std::int64_t n = 0;
  int e = 0;
  if (!computeSevenDigits(std::abs(v), n, e)) return nullptr;
  // The copies below have fixed sizes and the end steps back to the number's: what lies past
  // it, within the 16 bytes asked for, is scratch. d is padded so that they stay inside it.
  char d[16] = {};
  putSevenDigits(d, n);
  int kept = 7;  // %g drops trailing zeros (and a point left with none after it)
  while (kept > 1 && d[kept - 1] == '0') --kept;
  char* p = first;
  if (v < 0.0) *p++ = '-';
  if (e >= -4 && e < 7) {  // style f, precision 6 - e
    if (e < 0) {           // "0.", -e - 1 zeros, the digits
      std::memcpy(p, "0.000", 5);
      std::memcpy(p + 1 - e, d, 7);
      return p + 1 - e + kept;
    }
    std::memcpy(p, d, 7);  // the integer part, then the point and the rest if any
    p[e + 1] = '.';
    std::memcpy(p + e + 2, d + e + 1, 6);
    return p + (kept > e + 1 ? kept + 1 : e + 1);
  }
  p[0] = d[0];  // style e, precision 6, an exponent of at least two digits
  p[1] = '.';
  std::memcpy(p + 2, d + 1, 6);
  p += kept > 1 ? kept + 1 : 1;
  *p++ = 'e';
  *p++ = e < 0 ? '-' : '+';
  const int x = e < 0 ? -e : e;
  if (x >= 100) *p++ = static_cast<char>('0' + x / 100);
  std::memcpy(p, kPairs + 2 * (x % 100), 2);
  return p + 2;
}

}  // namespace opspace
