// wrapIntoRange (core/joint_range.hpp): the nearest equivalent for a range of less than one
// turn, never for a multi-turn joint (range >= 360 deg). wrapAngle: std::remainder(x, 2 pi) to
// the bit.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "opspace/math/joint_range.hpp"
#include "potential_fixture.hpp"

namespace opspace {
namespace {

using test::PotScene;

constexpr double kDeg = M_PI / 180.0;
constexpr double kTurn = 2.0 * M_PI;

TEST(WrapIntoRange, NearestEquivalentForLessThanOneTurnNeverForMultiTurn) {
  const double lo = 70 * kDeg, hi = 290 * kDeg;                       // 220 deg: wraps
  EXPECT_NEAR(wrapIntoRange(-71 * kDeg, lo, hi), 289 * kDeg, 1e-12);  // the q2
  EXPECT_EQ(wrapIntoRange(289 * kDeg, lo, hi), 289 * kDeg);           // inside: itself
  EXPECT_NEAR(wrapIntoRange(289 * kDeg + 3 * kTurn, lo, hi), 289 * kDeg, 1e-12);
  // Outside, the equivalent nearest to the range: the gap is (290, 430) deg, middle 360.
  EXPECT_NEAR(wrapIntoRange(300 * kDeg, lo, hi), 300 * kDeg, 1e-12);  // 10 past hi
  EXPECT_NEAR(wrapIntoRange(-10 * kDeg, lo, hi), 350 * kDeg, 1e-12);  // 60 past hi
  EXPECT_NEAR(wrapIntoRange(10 * kDeg, lo, hi), 10 * kDeg, 1e-12);    // 60 below lo
  EXPECT_NEAR(wrapIntoRange(60 * kDeg - kTurn, lo, hi), 60 * kDeg, 1e-12);
  for (double q = -800.0; q <= 800.0; q += 0.37) {  // never farther than any other equivalent
    const double w = wrapIntoRange(q * kDeg, lo, hi);
    const auto gap = [&](double x) { return std::max({lo - x, x - hi, 0.0}); };
    EXPECT_NEAR(std::remainder(w - q * kDeg, kTurn), 0.0, 1e-9);
    for (int k = -3; k <= 3; ++k) EXPECT_LE(gap(w), gap(q * kDeg + k * kTurn) + 1e-12) << q;
    EXPECT_EQ(insideRange(q * kDeg, lo, hi), gap(w) == 0.0) << q;
  }
  // Multi-turn: [-266, 266] and exactly one turn are left alone.
  EXPECT_EQ(wrapIntoRange(300 * kDeg, -266 * kDeg, 266 * kDeg), 300 * kDeg);
  EXPECT_EQ(wrapIntoRange(-300 * kDeg, -266 * kDeg, 266 * kDeg), -300 * kDeg);
  EXPECT_FALSE(insideRange(300 * kDeg, -266 * kDeg, 266 * kDeg));
  EXPECT_EQ(wrapIntoRange(-1.0, 0.0, kTurn), -1.0);
}

// The shortcut (x itself for |x| <= pi) must change no bit of std::remainder's result: at and next
// to +-pi, at +-0, far out, at random and at inf and NaN.
TEST(WrapAngle, IsStdRemainderToTheBit) {
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  const double pi = M_PI, inf = std::numeric_limits<double>::infinity();
  std::vector<double> xs = {0.0,
                            -0.0,
                            pi,
                            -pi,
                            std::nextafter(pi, 4.0),
                            std::nextafter(-pi, -4.0),
                            std::nextafter(pi, 0.0),
                            std::nextafter(-pi, 0.0),
                            kTurn,
                            -kTurn,
                            3 * pi,
                            -3 * pi,
                            1e6,
                            -1e300,
                            inf,
                            -inf};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int k = 0; k < 100000; ++k) xs.push_back(u(rng));
  for (const double x : xs) EXPECT_TRUE(same(wrapAngle(x), std::remainder(x, kTurn))) << x;
  EXPECT_TRUE(std::isnan(wrapAngle(std::nan(""))));
}

}  // namespace
}  // namespace opspace
