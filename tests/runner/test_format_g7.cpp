// formatG7 (opspace/runner/format_g7.hpp) against glibc's printf "%.7g", an independent
// implementation that rounds the exact binary value: byte for byte wherever it answers, at
// random bit patterns, next to the rounding midpoints of the seventh digit, at powers of ten and
// their neighbours; nullptr (the caller's fallback) for zero, inf, NaN and out of its range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "opspace/runner/format_g7.hpp"

namespace opspace {
namespace {

std::string printfG7(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.7g", v);
  return buf;
}

// Checks v; returns whether the fast path answered.
bool checkOne(double v) {
  char buf[64];
  const char* end = formatG7(buf, buf + sizeof buf, v);
  if (end == nullptr) return false;
  EXPECT_EQ(std::string(static_cast<const char*>(buf), end), printfG7(v)) << std::hexfloat << v;
  return true;
}

TEST(FormatG7, EqualsPrintfAtRandomBitPatterns) {
  std::mt19937_64 rng(17);
  long answered = 0, in_range = 0;
  constexpr long kCount = 1000000;
  for (long k = 0; k < kCount; ++k) {
    // Sign, a random mantissa and an exponent over about 1e-20 .. 1e30.
    const std::uint64_t bits = (rng() & 0x800fffffffffffffULL) |
                               (static_cast<std::uint64_t>(1023 - 66 + rng() % 166) << 52);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    const bool reach = std::abs(v) >= 1e-16 && std::abs(v) < 1e28;
    in_range += reach ? 1 : 0;
    answered += checkOne(v) ? 1 : 0;
  }
  std::printf("  %ld of %ld answered (%ld within 1e-16..1e28)\n", answered, kCount, in_range);
  EXPECT_GT(answered, in_range * 999 / 1000);  // the fallback is the exception
}

TEST(FormatG7, EqualsPrintfNextToEveryKindOfMidpoint) {
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> digit(0, 9), first(1, 9), expo(-17, 27);
  for (int k = 0; k < 100000; ++k) {
    char text[40];
    std::snprintf(text, sizeof text, "%d.%d%d%d%d%d%d5e%d", first(rng), digit(rng), digit(rng),
                  digit(rng), digit(rng), digit(rng), digit(rng), expo(rng));
    const double m = std::strtod(text, nullptr);  // the double nearest the midpoint
    for (double v : {m, std::nextafter(m, 0.0), std::nextafter(m, 1e300), -m}) checkOne(v);
  }
  const double exact_ties[] = {1234567.5, 0.5, 2.5, 8388607.5, 1.0000005e-3};
  for (double v : exact_ties) checkOne(v);
}

TEST(FormatG7, EqualsPrintfAtPowersOfTenAndNeighbours) {
  for (int e = -16; e <= 27; ++e) {
    const double p = std::pow(10.0, e);
    for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300), 9.9999995 * p,
                     9.9999994 * p, 9.9999996 * p, -p})
      checkOne(v);
  }
  for (double v : {1.0, 100.0, 1234567.0, 12345678.0, 0.0001, 0.00001, 123.45, -0.25}) {
    ASSERT_TRUE(checkOne(v)) << v;  // the plain cases take the fast path
  }
}

TEST(FormatG7, LeavesZeroNonFiniteAndOutOfRangeToTheFallback) {
  char buf[64];
  const double inf = std::numeric_limits<double>::infinity();
  for (double v : {0.0, -0.0, inf, -inf, std::nan(""), 1e-300, 5e-324, 1e300}) {
    EXPECT_EQ(formatG7(buf, buf + sizeof buf, v), nullptr) << v;
  }
  EXPECT_EQ(formatG7(buf, buf + 8, 1.5), nullptr);  // too little room: the caller decides
}

}  // namespace
}  // namespace opspace
