// trace.csv rows: state and torques in the shortest text that reads back to the same double
// (checked bit for bit with strtod, an independent parser), the derived columns at 7 digits.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "opspace/runner/trace.hpp"

namespace opspace {
namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) out.push_back(f);
  return out;
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The data row of a writer that holds one row.
std::string onlyRow(const TraceWriter& w) {
  const std::string& text = w.text();
  const std::size_t nl = text.find('\n');
  return text.substr(nl + 1, text.size() - nl - 2);  // without the final newline
}

TEST(Trace, StateAndTorquesReadBackToTheBit) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-320, 300);
  const std::vector<double> special = {std::numeric_limits<double>::denorm_min(),
                                       -std::numeric_limits<double>::min(),
                                       std::numeric_limits<double>::max(),
                                       0.1,
                                       1.0 / 3.0,
                                       -2.0 / 3.0,
                                       1e-300,
                                       123456789.123456789};
  for (int round = 0; round < 200; ++round) {
    TraceRow r;
    r.t = 0.001 * round;
    r.mode = "tracking";
    std::vector<double> values;
    for (Vec6* v : {&r.q, &r.qd, &r.tau_cmd, &r.tau_applied})
      for (int i = 0; i < 6; ++i) {
        const std::size_t k = values.size();
        (*v)[i] = round == 0 && k < special.size()
                      ? special[k]
                      : unit(rng) * std::pow(10.0, round % 2 ? exponent(rng) : 0);
        values.push_back((*v)[i]);
      }
    TraceWriter w(1);
    w.add(r);
    const std::vector<std::string> f = fields(onlyRow(w));
    ASSERT_EQ(f.size(), 50u);  // t, 24 state/torque, 12 pose, 6 errors/measures, 5 flags, 2 errors
    for (std::size_t k = 0; k < values.size(); ++k) {
      const double back = std::strtod(f[k + 1].c_str(), nullptr);
      EXPECT_EQ(bits(back), bits(values[k])) << f[k + 1] << " for " << values[k];
    }
  }
}

// tau_applied's text is copied from tau_cmd's where the two are equal: each field is still the
// library's shortest text of its own value.
TEST(Trace, AppliedTorquesEqualToTheCommandOrNot) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-100.0, 100.0);
  for (int round = 0; round < 100; ++round) {
    TraceRow r;
    r.mode = "tracking";
    for (int i = 0; i < 6; ++i) r.tau_applied[i] = r.tau_cmd[i] = unit(rng);
    r.tau_applied[2] = std::clamp(r.tau_cmd[2], -10.0, 10.0);  // saturated or not
    r.tau_cmd[4] = -0.0;
    r.tau_applied[4] = round % 2 ? 0.0 : -0.0;
    if (round == 7) r.tau_applied[5] = r.tau_cmd[5] = 1e-300;
    TraceWriter w(1);
    w.add(r);
    const std::vector<std::string> f = fields(onlyRow(w));
    for (int i = 0; i < 6; ++i) {
      char text[64];
      const double v = r.tau_applied[i] == 0.0 ? 0.0 : r.tau_applied[i];
      const std::string want(text, std::to_chars(text, text + sizeof text, v).ptr);
      EXPECT_EQ(f[19 + static_cast<std::size_t>(i)], want) << "tau_applied" << i + 1;
      EXPECT_EQ(bits(std::strtod(f[13 + static_cast<std::size_t>(i)].c_str(), nullptr)),
                bits(r.tau_cmd[i] == 0.0 ? 0.0 : r.tau_cmd[i]));
    }
  }
}

TEST(Trace, ShortestFormAndSevenDigitColumns) {
  TraceRow r;
  r.t = 1.25;
  r.q[0] = 0.1;   // shortest: "0.1", not 0.10000000000000001
  r.q[1] = -0.0;  // written as 0
  r.qd[0] = 1e-20;
  r.pos[0] = 0.123456789;  // derived column: %.7g
  r.mode = "osc";
  TraceWriter w(1);
  w.add(r);
  const std::vector<std::string> f = fields(onlyRow(w));
  EXPECT_EQ(f[0], "1.2500");
  EXPECT_EQ(f[1], "0.1");
  EXPECT_EQ(f[2], "0");
  EXPECT_EQ(f[7], "1e-20");
  EXPECT_EQ(f[25], "0.1234568");
  EXPECT_EQ(f[44], "osc");
  EXPECT_EQ(f[45], "none");
}

TEST(Trace, LongModeIsCutButKeepsTheNewline) {
  TraceRow r;
  const std::string mode(5000, 'm');
  r.mode = mode.c_str();
  TraceWriter w(1);
  w.add(r);
  const std::string& text = w.text();
  EXPECT_EQ(text.back(), '\n');
  EXPECT_LT(text.size() - text.find('\n'), 1600u);
}

}  // namespace
}  // namespace opspace
