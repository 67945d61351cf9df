// The command line through the real program: a scenario read from standard input ("-"), and
// option values that are not what the option takes, each refused on one line as a bad config is.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace opspace::test {
namespace {

namespace fs = std::filesystem;

const std::string kExe = OPSPACE_EXE;
const std::string kSource = OPSPACE_SOURCE_DIR;

/// A fresh folder with a copy of the PUMA description (robot.yaml) and `scenario.yaml` naming it
/// relative to the folder, with `duration` as duration_s.
std::string caseDir(const std::string& name, const std::string& duration = "0.2") {
  const std::string dir = ::testing::TempDir() + "opspace_command_line/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir + "/work");
  fs::copy_file(kSource + "/robots/puma560/puma560.yaml", dir + "/work/robot.yaml");
  std::ofstream(dir + "/scenario.yaml")
      << "scenario: from_stdin\nrobot: robot.yaml\ninitial: {q_deg: [0, -30, 120, 0, 20, 0]}\n"
         "trajectory: {waypoints: [{duration_s: 0.2, q_deg: [0, -30, 120, 0, 25, 0]}]}\n"
         "strategy: {name: osc_plain}\nduration_s: "
      << duration << "\n";
  return dir;
}

// `-` reads the scenario from standard input; its relative paths resolve from the working folder
// (work/ holds robot.yaml; the scenario file itself is elsewhere).
TEST(CommandLine, ScenarioFromStandardInputResolvesPathsFromTheWorkingFolder) {
  const std::string dir = caseDir("stdin_ok");
  const ProcessResult v =
      runProcess({kExe, "validate", "-"}, dir, dir + "/scenario.yaml", dir + "/work");
  EXPECT_EQ(v.exitCode(), 0) << v.err;
  EXPECT_EQ(v.out, "ok: -\n");
  const ProcessResult r = runProcess({kExe, "run", "-", "--out", dir + "/out", "--quiet"}, dir,
                                     dir + "/scenario.yaml", dir + "/work");
  EXPECT_EQ(r.exitCode(), 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/out/summary.json"));
  EXPECT_TRUE(fs::exists(dir + "/out/trace.csv"));
}

TEST(CommandLine, ScenarioFromStandardInputNamedInMessages) {
  const std::string dir = caseDir("stdin_bad", "-1");
  const std::string expected =
      "opspace: error: <stdin>:6: key 'duration_s': expected a number in (0, 10000], got '-1'\n";
  const ProcessResult v =
      runProcess({kExe, "validate", "-"}, dir, dir + "/scenario.yaml", dir + "/work");
  const ProcessResult r = runProcess({kExe, "run", "-", "--out", dir + "/out"}, dir,
                                     dir + "/scenario.yaml", dir + "/work");
  EXPECT_EQ(v.exitCode(), 2);
  EXPECT_EQ(r.exitCode(), 2);
  EXPECT_EQ(v.err, expected);
  EXPECT_EQ(r.err, expected);
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

struct OptionCase {
  std::vector<std::string> args;  ///< After the program; @CFG@: a valid scenario.
  std::string err;                ///< The whole of stderr.
};

// Each bad option value: exit 2, one line naming the option with what it takes and what it got,
// nothing written (CLI11's own messages said "not in range" for "two" and printed the bound of
// a positive number with 309 digits).
TEST(CommandLine, BadOptionValuesSayWhatTheOptionTakes) {
  const std::string dir = caseDir("options");
  const std::vector<OptionCase> cases = {
      {{"run", "@CFG@", "--visualize", "--rate", "-1"},
       "opspace: error: --rate: expected a number > 0, got '-1' (see 'opspace run --help')\n"},
      {{"run", "@CFG@", "--visualize", "--rate", "fast"},
       "opspace: error: --rate: expected a number > 0, got 'fast' (see 'opspace run --help')\n"},
      {{"run", "@CFG@", "--visualize", "--rate", "inf"},
       "opspace: error: --rate: expected a number > 0, got 'inf' (see 'opspace run --help')\n"},
      {{"bench", "@CFG@", "--jobs", "two"},
       "opspace: error: --jobs: expected an integer in [0, 256], got 'two' (see 'opspace bench "
       "--help')\n"},
      {{"bench", "@CFG@", "-j", "300"},
       "opspace: error: --jobs: expected an integer in [0, 256], got '300' (see 'opspace bench "
       "--help')\n"},
      {{"bench", "@CFG@", "--jobs", "1.5"},
       "opspace: error: --jobs: expected an integer in [0, 256], got '1.5' (see 'opspace bench "
       "--help')\n"},
  };
  for (const OptionCase& c : cases) {
    std::vector<std::string> args = {kExe};
    for (const std::string& a : c.args) args.push_back(a == "@CFG@" ? dir + "/scenario.yaml" : a);
    args.push_back("--out");
    args.push_back(dir + "/out");
    const ProcessResult p = runProcess(args, dir);
    std::string line;
    for (const std::string& a : c.args) line += a + " ";
    EXPECT_FALSE(p.signaled()) << line;
    EXPECT_EQ(p.exitCode(), 2) << line << p.err;
    EXPECT_EQ(p.err, c.err) << line;
    EXPECT_EQ(p.out, "") << line;
    EXPECT_FALSE(fs::exists(dir + "/out")) << line;
  }
}

TEST(CommandLine, HelpStillSucceeds) {
  const std::string dir = caseDir("help");
  const ProcessResult p = runProcess({kExe, "run", "--help"}, dir);
  EXPECT_EQ(p.exitCode(), 0) << p.err;
  EXPECT_NE(p.out.find("--rate"), std::string::npos) << p.out;
}

}  // namespace
}  // namespace opspace::test
