// The actuator (apps/runner/src/actuator.hpp): the torque the plant applies is the command
// clipped to the limits, delay_cycles cycles late, the line starting full of the first command.
#include <gtest/gtest.h>

#include "actuator.hpp"

namespace opspace {
namespace {

Vec6 filled(double v) {
  return Vec6::Constant(v);
}

TEST(Actuator, ClipsToTheLimitsAndSaysSo) {
  Vec6 limits;
  limits << 1, 2, 3, 4, 5, 6;
  Actuator a(limits, 0);
  Vec6 cmd;
  cmd << 0.5, -2.5, 3.0, 10, -10, 0;
  Vec6 expected;
  expected << 0.5, -2, 3, 4, -5, 0;
  EXPECT_EQ(a.apply(cmd), expected);
  EXPECT_TRUE(a.saturated());
  EXPECT_EQ(a.apply(filled(0.5)), filled(0.5));  // at or under every limit
  EXPECT_FALSE(a.saturated());
  Vec6 at_limit = limits;
  EXPECT_EQ(a.apply(at_limit), limits);
  EXPECT_FALSE(a.saturated());  // a limit itself is not over it
}

TEST(Actuator, DelaysByTheGivenCyclesStartingFullOfTheFirstCommand) {
  Actuator a(filled(100.0), 2);
  EXPECT_EQ(a.apply(filled(1)), filled(1));  // cycle 0: the line is full of it
  EXPECT_EQ(a.apply(filled(2)), filled(1));
  EXPECT_EQ(a.apply(filled(3)), filled(1));  // two cycles late: cycle 0's
  EXPECT_EQ(a.apply(filled(4)), filled(2));
  EXPECT_EQ(a.apply(filled(500)), filled(3));
  EXPECT_TRUE(a.saturated());  // this cycle's command, whatever the delay
  EXPECT_EQ(a.apply(filled(0)), filled(4));
  EXPECT_EQ(a.apply(filled(0)), filled(100));  // the clipped command, late
}

}  // namespace
}  // namespace opspace
