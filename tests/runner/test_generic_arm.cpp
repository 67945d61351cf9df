// A whole run on an arm without the PUMA geometry (the PUMA with a_4 = 5 cm: pumaGeometryMismatch
// is not ""), where the eq. 6 measures mean nothing: the host's detector reads sigma_min of
// diag(I/L, I) J_0 instead (host_measure.hpp). Checked against an independent SVD (Eigen's
// JacobiSVD of J, not the eigenvalues of J J^T the host uses), for every generic strategy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "opspace/config/scenario_yaml.hpp"
#include "opspace/puma/puma_geometry.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/runner/host_measure.hpp"
#include "opspace/runner/singular_window.hpp"

namespace opspace {
namespace {

const std::string kScenarios = OPSPACE_SOURCE_DIR "/configs/scenarios";

// Two arms that fail puma_geometry. kOffset: the PUMA with joints[4].a_m = 0.05 (as
// plugins/joint_fallback/test_joint_fallback.cpp), a wrist that is no longer spherical. kTool:
// the PUMA with joints[5].d_m = 0.1, a control point 10 cm out on the joint-6 axis; det J does not
// depend on the point J is taken at, so its singular configurations are the PUMA's.
enum class Arm { kOffset, kTool };

// A PUMA scenario (ideal conditions) with the given strategy, no potentials, on `arm`.
Scenario onOtherArm(const std::string& base, const std::string& strategy, Arm arm = Arm::kTool) {
  Scenario s = parseScenario(
      YamlNode::loadString(
          "base: ideal/" + base + "\npotentials: []\nstrategy: " + strategy + "\nduration_s: 3.0\n",
          "test.yaml"),
      kScenarios);
  if (arm == Arm::kOffset)
    s.robot.joints[4].a_m = 0.05;
  else
    s.robot.joints[5].d_m = 0.1;
  return s;
}

// sigma_min of diag(I/L, I) J_0 at q by a full SVD.
double svdSigmaMin(const Model& model, const Vec6& q, double L) {
  Data d(model);
  computeForwardKinematics(model, d, q);
  computeJacobian(model, d);
  Mat6 J = d.J_0;
  J.topRows<3>() /= L;
  return Eigen::JacobiSVD<Mat6>(J).singularValues()[5];
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) out.push_back(f);
  return out;
}

TEST(GenericArm, TheTestArmsAreNotPumaStructured) {
  const Scenario off = onOtherArm("elbow_escape.yaml", "{name: osc_plain}", Arm::kOffset);
  EXPECT_EQ(pumaGeometryMismatch(Model(off.robot)), "joints[4].a_m: expected 0, got 0.05");
  EXPECT_EQ(hostMeasureOf(Model(off.robot)), HostMeasure::kSigmaMin);
  const Scenario tool = onOtherArm("elbow_escape.yaml", "{name: osc_plain}", Arm::kTool);
  EXPECT_EQ(pumaGeometryMismatch(Model(tool.robot)), "joints[5].d_m: expected 0, got 0.1");
  EXPECT_EQ(hostMeasureOf(Model(tool.robot)), HostMeasure::kSigmaMin);
  EXPECT_EQ(hostMeasureOf(Model(
                parseScenario(YamlNode::loadString("base: ideal/elbow_escape.yaml", "test.yaml"),
                              kScenarios)
                    .robot)),
            HostMeasure::kPumaEq6);
}

// elbow_escape starts at the elbow stretch, singular on the tool arm too (SVD below);
// nonsingular's path stays far from it: the window is [0, ...] for one and none for the other.
TEST(GenericArm, SingularWindowFollowsSigmaMin) {
  const Scenario at = onOtherArm("elbow_escape.yaml", "{name: osc_plain}");
  const Scenario off = onOtherArm("nonsingular.yaml", "{name: osc_plain}");
  const Model model(at.robot);
  ASSERT_LT(svdSigmaMin(model, at.q0, HostSigmaDetector::kLength_m), HostSigmaDetector::kSigma);
  ASSERT_GT(svdSigmaMin(model, off.q0, HostSigmaDetector::kLength_m), 0.1);
  const std::optional<TimeWindow> w = runSingularWindow(at);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->start_s, 0.0);
  EXPECT_GT(w->end_s, 0.2);
  EXPECT_LT(w->end_s, at.duration_s);
  EXPECT_FALSE(runSingularWindow(off).has_value());
}

// A whole run per generic strategy: it completes, its metrics are finite, and the trace's
// measure columns are sigma_4..6 at L = 0.5 m (sigma_6 = the SVD's, host_singular = sigma_6 <
// 0.04), its summary names the measure.
void expectWholeRun(Arm arm, const char* strategy) {
  const Scenario s = onOtherArm("elbow_escape.yaml", strategy, arm);
  const std::string dir = ::testing::TempDir() + "/opspace_generic_arm";
  std::filesystem::remove_all(dir);
  RunOptions o;
  o.out_dir = dir;
  const RunResult r = runScenario(s, o);
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.cycles, s.cycles());
  EXPECT_EQ(m.flags & (kRunDiverged | kRunFailed), 0u) << m.failure;
  if (arm == Arm::kTool) {  // starts singular (SingularWindowFollowsSigmaMin)
    EXPECT_TRUE(m.has_window);
    EXPECT_EQ(m.win_start_s, 0.0);
    EXPECT_GT(m.time_singular_s, 0.0);
  }
  for (double v : {m.rms_pos_err_mm, m.max_pos_err_mm, m.final_pos_err_mm, m.rms_ori_err_deg,
                   m.win_rms_pos_err_mm, m.win_max_ori_err_deg, m.peak_cmd_torque_ratio,
                   m.time_singular_s, m.unreachable_mm})
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(m.unreachable_mm, 0.0);  // no lock type, no unreachable sense off the PUMA

  std::ifstream trace(dir + "/trace.csv");
  std::string line;
  ASSERT_TRUE(std::getline(trace, line));
  const std::vector<std::string> head = split(line);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  ASSERT_LT(col("sigma_6"), head.size()) << line;
  EXPECT_EQ(col("head_m"), head.size());
  const Model model(s.robot);
  long rows = 0;
  while (std::getline(trace, line)) {
    const std::vector<std::string> f = split(line);
    if (rows++ % 97 != 0) continue;
    Vec6 q;
    for (int i = 0; i < 6; ++i) q[i] = std::stod(f[col("q" + std::to_string(i + 1))]);
    const double sigma = svdSigmaMin(model, q, HostSigmaDetector::kLength_m);
    const double logged = std::stod(f[col("sigma_6")]);
    EXPECT_NEAR(logged, sigma, 1e-6 * (1.0 + sigma));
    if (std::abs(sigma - HostSigmaDetector::kSigma) > 1e-6) {
      EXPECT_EQ(f[col("host_singular")], sigma < HostSigmaDetector::kSigma ? "1" : "0");
    }
  }
  EXPECT_EQ(rows, s.cycles());
  std::ifstream summary(dir + "/summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  EXPECT_NE(text.str().find("\"host_measure\": \"sigma_min\""), std::string::npos);
}

TEST(GenericArm, WholeRunsOfEveryGenericStrategy) {
  for (const Arm arm : {Arm::kTool, Arm::kOffset})
    for (const char* strategy :
         {"{name: osc_plain}", "{name: dls, params: {mode: variable}}", "{name: svd_collapse}",
          "{name: joint_fallback, params: {detector: sigma_min}}"}) {
      SCOPED_TRACE(std::string(arm == Arm::kTool ? "tool arm, " : "offset arm, ") + strategy);
      expectWholeRun(arm, strategy);
    }
}

}  // namespace
}  // namespace opspace
