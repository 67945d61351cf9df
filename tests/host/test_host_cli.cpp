// The plugin author's path through the real `opspace` program: plugin paths relative to the
// scenario or bench file, one name rule for a misnamed copy (search path, by path and in
// `opspace plugins`), libasan as a strategy, plugin_dirs that are not folders, `new-plugin --out`
// as the parent folder, and `opspace model`'s sigma_min against an SVD of J.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/SVD>

#include "../validation/process.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/math/robot_model.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

namespace fs = std::filesystem;
using test::ProcessResult;

#define EXPECT_HAS(text, fragment) EXPECT_NE((text).find(fragment), std::string::npos) << (text)

const std::string kExe = OPSPACE_EXE;
const std::string kGood = OPSPACE_TEST_PLUGIN_DIR "/good/opspace_test_good.so";

/// A valid standalone scenario with strategy `strategy` and the extra top-level `more` lines.
std::string scenario(const std::string& strategy, const std::string& more = "") {
  return "scenario: cli_t\nrobot: " OPSPACE_SOURCE_DIR
         "/robots/puma560/puma560.yaml\n"
         "initial: {q_deg: [0, -30, 120, 0, 20, 0]}\n"
         "trajectory: {waypoints: [{duration_s: 0.5, q_deg: [0, -30, 120, 0, -20, 0]}]}\n"
         "strategy: " +
         strategy + "\npotentials: []\nduration_s: 0.05\n" + more;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("OPSPACE_PLUGIN_PATH");
    root_ = fs::temp_directory_path() / ("opspace_host_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "cfg" / "lib");
    fs::create_directories(root_ / "cfg" / "mixed");
    fs::copy_file(kGood, root_ / "cfg" / "lib" / "opspace_test_good.so");
    // The misnamed copy: opspace_foo.so declaring another plugin's name, beside it.
    fs::copy_file(kGood, root_ / "cfg" / "mixed" / "opspace_test_good.so");
    fs::copy_file(kGood, root_ / "cfg" / "mixed" / "opspace_foo.so");
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string write(const std::string& rel, const std::string& text) const {
    const fs::path f = root_ / rel;
    fs::create_directories(f.parent_path());
    std::ofstream(f) << text;
    return f.string();
  }
  ProcessResult opspace(std::vector<std::string> args) const {
    args.insert(args.begin(), kExe);
    return test::runProcess(args, root_.string());
  }
  /// `opspace validate` of a scenario with this strategy: "" when valid, else the one line.
  std::string validateError(const std::string& strategy, const std::string& more = "") const {
    const std::string f = write("cfg/run.yaml", scenario(strategy, more));
    const ProcessResult r = opspace({"validate", f});
    EXPECT_FALSE(r.signaled()) << r.how();
    if (r.exitCode() == 0) return "";
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    return r.err;
  }

  fs::path root_;
};

// The program loads an engine from <its folder>/../lib/opspace/modules at the run: a copy of it
// elsewhere has none, and says so in one line naming the module and the folder, writing nothing.
TEST_F(Cli, AMissingEngineModuleIsAOneLineErrorNamingItAndTheFolder) {
  fs::create_directories(root_ / "copy" / "bin");
  const fs::path exe = root_ / "copy" / "bin" / "opspace";
  fs::copy_file(kExe, exe);
  const std::string searched =
      (fs::canonical(root_) / "copy" / "lib" / "opspace" / "modules").string();
  for (const std::string& engine : {std::string("simbody"), std::string("mujoco")}) {
    const std::string f = write("cfg/" + engine + ".yaml",
                                scenario("{name: osc_plain}", "plant: {engine: " + engine + "}\n"));
    const fs::path out = root_ / ("out_" + engine);
    const ProcessResult r =
        test::runProcess({exe.string(), "run", f, "--out", out.string(), "-q"}, root_.string());
    EXPECT_EQ(r.exitCode(), 1) << r.how();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_HAS(r.err,
               "cannot load module opspace_" + engine + "_engine.so (searched " + searched + "): ");
    EXPECT_FALSE(fs::exists(out)) << out;
  }
}

// cwd is not the file's folder: the relative path resolves against the scenario file only.
TEST_F(Cli, PluginPathIsRelativeToTheScenarioFile) {
  EXPECT_EQ(validateError("{name: lib/opspace_test_good.so}"), "");
  EXPECT_HAS(validateError("{name: nolib/opspace_test_good.so}"),
             "run.yaml:5: key 'strategy.name': " +
                 (root_ / "cfg/nolib/opspace_test_good.so").string() + ": no such plugin library");
}

// The bench's runs read their config.yaml from their own folders: a relative plugin path of the
// bench file must reach them absolute.
TEST_F(Cli, PluginPathIsRelativeToTheBenchFile) {
  const std::string base = write("cfg/s.yaml", scenario("{name: lib/opspace_test_good.so}"));
  const std::string bench =
      write("cfg/bench.yaml",
            "bench: cli\nrepeats: 1\nseed: 1\nscenarios: [s.yaml]\ncontrollers:\n"
            "  - {label: good, strategy: {name: lib/opspace_test_good.so}}\n");
  const std::string out = (root_ / "bench_out").string();
  const ProcessResult r = opspace({"bench", bench, "--out", out, "--jobs", "1", "--no-report"});
  ASSERT_EQ(r.exitCode(), 0) << r.out << r.err;
  std::ifstream csv(out + "/summary.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_HAS(row, "test_good");
  (void)base;
}

TEST_F(Cli, MisnamedCopyOnTheSearchPathAndByPath) {
  const std::string dirs = "plugin_dirs: [mixed]\n";
  EXPECT_EQ(validateError("{name: test_good}", dirs), "");  // the right one is unaffected
  const std::string why = (root_ / "cfg/mixed/opspace_foo.so").string() +
                          ": declares plugin name 'test_good', expected 'foo' (from its file name)";
  EXPECT_HAS(validateError("{name: foo}", dirs), "key 'strategy.name': " + why);
  EXPECT_HAS(validateError("{name: mixed/opspace_foo.so}"), "key 'strategy.name': " + why);
  const ProcessResult r = opspace({"plugins", "--dir", (root_ / "cfg/mixed").string()});
  ASSERT_EQ(r.exitCode(), 0) << r.err;
  const std::string listed = r.out.substr(0, r.out.find("refused:"));
  EXPECT_HAS(listed, (root_ / "cfg/mixed/opspace_test_good.so").string());
  EXPECT_EQ(listed.find("opspace_foo.so"), std::string::npos) << r.out;
  EXPECT_HAS(r.out, "refused:\n  " + why + "\n");
}

TEST_F(Cli, LibasanAsAStrategyIsAOneLineError) {
  if (!fs::is_regular_file(OPSPACE_LIBASAN)) GTEST_SKIP() << "no libasan";
  const std::string lib = fs::path(OPSPACE_LIBASAN).lexically_normal().string();
  EXPECT_HAS(validateError("{name: " + lib + "}"),
             "run.yaml:5: key 'strategy.name': " + lib +
                 ": not an opspace plugin (no opspace_plugin_info)");
  const ProcessResult r =
      opspace({"run", (root_ / "cfg/run.yaml").string(), "--out", (root_ / "asan_out").string()});
  EXPECT_NE(r.exitCode(), 0);
  EXPECT_FALSE(r.signaled());
  EXPECT_HAS(r.err, lib + ": not an opspace plugin (no opspace_plugin_info)");
  EXPECT_FALSE(fs::exists(root_ / "asan_out"));
}

TEST_F(Cli, PluginDirsThatAreNotFoldersAreRefused) {
  write("cfg/a_file", "x\n");
  EXPECT_HAS(validateError("{name: osc_plain}", "plugin_dirs: [lib, nope]\n"),
             "run.yaml:8: key 'plugin_dirs[1]': expected an existing folder, got '" +
                 (root_ / "cfg/nope").string() + "', which does not exist");
  EXPECT_HAS(validateError("{name: osc_plain}", "plugin_dirs: [a_file]\n"),
             "run.yaml:8: key 'plugin_dirs[0]': expected an existing folder, got '" +
                 (root_ / "cfg/a_file").string() + "', which is not a folder");
  // In a bench file's overrides: relative to the bench file, at its line.
  write("cfg/s.yaml", scenario("{name: osc_plain}"));
  const std::string bench = write(
      "cfg/bench.yaml",
      "bench: cli\nscenarios: [s.yaml]\ncontrollers: [{label: a, strategy: {name: osc_plain}}]\n"
      "overrides: {plugin_dirs: [nope]}\n");
  const ProcessResult r = opspace({"validate", bench});
  EXPECT_NE(r.exitCode(), 0);
  EXPECT_HAS(r.err,
             "bench.yaml:4: key 'overrides.plugin_dirs[0]': expected an existing folder, got '" +
                 (root_ / "cfg/nope").string() + "', which does not exist");
}

// `opspace validate` refuses a plugin whose requirement the scenario's robot does not meet, before
// any run: row_collapse on the PUMA with its wrist centre moved off the axis of joint 5.
TEST_F(Cli, ValidateRefusesAPluginTheRobotCannotServe) {
  std::ifstream in(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "  - name: wrist_bend\n    alpha_deg: -90.0\n    a_m: 0.0\n";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(),
               "  - name: wrist_bend\n    alpha_deg: -90.0\n    a_m: 0.05\n");
  const std::string robot = write("cfg/offset_wrist.yaml", text);
  std::string s = scenario("{name: row_collapse}");
  s.replace(s.find(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml"),
            std::string(OPSPACE_SOURCE_DIR "/robots/puma560/puma560.yaml").size(), robot);
  const ProcessResult r = opspace({"validate", write("cfg/offset.yaml", s)});
  EXPECT_NE(r.exitCode(), 0) << r.how() << r.err;
  EXPECT_FALSE(r.signaled()) << r.how();
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_HAS(r.err, "plugin 'row_collapse' requires puma_geometry (");
  EXPECT_HAS(r.err, "(" + robot + ") does not meet it: joints[4].a_m: expected 0, got 0.05");
  EXPECT_EQ(validateError("{name: osc_plain}"), "");
}

TEST_F(Cli, NewPluginOutIsTheParentFolder) {
  const fs::path parent = root_ / "np";
  const ProcessResult r =
      opspace({"new-plugin", "--kind", "strategy", "cli_thing", "--out", parent.string()});
  ASSERT_EQ(r.exitCode(), 0) << r.err;
  EXPECT_HAS(r.out, "wrote " + (parent / "cli_thing").string() + "/:");
  for (const char* rel : {"CMakeLists.txt", "cli_thing.hpp", "cli_thing.cpp", "register.cpp",
                          "test_cli_thing.cpp", "README.md", "test/smoke.yaml.in"})
    EXPECT_TRUE(fs::is_regular_file(parent / "cli_thing" / rel)) << rel;
  EXPECT_FALSE(fs::exists(parent / "CMakeLists.txt"));
  std::ifstream readme(parent / "cli_thing" / "README.md");
  const std::string text((std::istreambuf_iterator<char>(readme)), {});
  EXPECT_HAS(text, "is relative to the scenario file, not to\nthe working directory");
  const ProcessResult again = opspace({"new-plugin", "cli_thing", "--out", parent.string()});
  EXPECT_NE(again.exitCode(), 0);
  EXPECT_HAS(again.err,
             (parent / "cli_thing" / "CMakeLists.txt").string() + " exists (--force overwrites)");
}

double jsonNumber(const std::string& json, const std::string& key) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(json, m, std::regex("\"" + key + "\": *([-+0-9.eE]+)"))) << json;
  return m.empty() ? NAN : std::stod(m[1]);
}

// sigma_min against an independent computation: the SVD of diag(I/L, I) J (the model uses the
// eigenvalues of J J^T), at a general pose and at the wrist lock (S5 = 0: J is singular).
TEST_F(Cli, ModelPrintsSigmaMinOfTheScaledJacobian) {
  const Model model(test::puma());
  Data data(model);
  const Vec6 q(0.3, -0.8, 1.2, 0.4, 0.9, -0.2);
  computeAll(model, data, q, Vec6::Zero());
  for (const double L : {1.0, 0.5}) {
    Mat6 J = data.J_0;
    J.topRows<3>() /= L;
    const Eigen::JacobiSVD<Eigen::MatrixXd> decomposition(Eigen::MatrixXd{J});
    const double svd = decomposition.singularValues().minCoeff();
    const ProcessResult r = opspace(
        {"model", "--q", "0.3 -0.8 1.2 0.4 0.9 -0.2", "--json", "--length-m", std::to_string(L)});
    ASSERT_EQ(r.exitCode(), 0) << r.err;
    EXPECT_NEAR(jsonNumber(r.out, "sigma_min"), svd, 1e-9 * (1.0 + svd));
    EXPECT_EQ(jsonNumber(r.out, "sigma_min_length_m"), L);
  }
  const ProcessResult lock = opspace({"model", "--q", "0 -1.5708 1.5708 0 0 0"});
  ASSERT_EQ(lock.exitCode(), 0) << lock.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(lock.out, m,
                                std::regex("sigma_min of diag\\(I/L, I\\) J, L = 1 m: (\\S+)\n")))
      << lock.out;
  EXPECT_LT(std::abs(std::stod(m[1])), 1e-6);
}

// `opspace model` on the UR5e's URDF: its frames (the last is T), J, the singular values of
// diag(I/L, I) J (against a full SVD of the printed J) and det J against UR's closed form
// a2 a3 s3 s5 (a2 c2 + a3 c23 + d5 s234) with UR's DH lengths; no eq. 6 measures there, which
// the PUMA's output has.
TEST_F(Cli, ModelPrintsAnyArmsQuantitiesAndThePumaMeasuresOnlyOnAPuma) {
  const double q_deg[6] = {10, -60, 70, -100, 40, 20};
  std::string q_text;
  for (double v : q_deg) q_text += std::to_string(v) + " ";
  const ProcessResult r = opspace({"model", "--robot", OPSPACE_SOURCE_DIR "/robots/ur5e/ur5e.urdf",
                                   "--q", q_text, "--deg", "--json", "--length-m", "0.5"});
  ASSERT_EQ(r.exitCode(), 0) << r.err;
  const YamlNode j = YamlNode::loadString(r.out, "model.json");
  EXPECT_EQ(j.at("robot").asString(), "ur5e");
  Mat6 J;
  for (int i = 0; i < 6; ++i) {
    const std::vector<double> row = j.at("J").at(static_cast<std::size_t>(i)).asDoubles(6);
    for (int k = 0; k < 6; ++k) J(i, k) = row[static_cast<std::size_t>(k)];
  }
  ASSERT_EQ(j.at("frames").size(), 6u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(j.at("frames").at(5).at(i).asDoubles(4), j.at("T").at(i).asDoubles(4));
  const double a2 = -0.425, a3 = -0.3922, d5 = 0.0997, deg = M_PI / 180.0;
  const double h = a2 * std::cos(q_deg[1] * deg) + a3 * std::cos((q_deg[1] + q_deg[2]) * deg) +
                   d5 * std::sin((q_deg[1] + q_deg[2] + q_deg[3]) * deg);
  EXPECT_NEAR(J.determinant(), a2 * a3 * std::sin(q_deg[2] * deg) * std::sin(q_deg[4] * deg) * h,
              1e-9);
  Mat6 Jh = J;
  Jh.topRows<3>() /= 0.5;
  const Eigen::JacobiSVD<Mat6> svd(Jh);
  const std::vector<double> sv = j.at("singularity").at("singular_values").asDoubles(6);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(sv[static_cast<std::size_t>(i)], svd.singularValues()[i], 1e-9) << i;
  EXPECT_HAS(r.out, "\"puma_geometry\"");
  EXPECT_EQ(r.out.find("\"head\""), std::string::npos) << r.out;
  const ProcessResult puma = opspace({"model", "--q", "0.3 -0.8 1.2 0.4 0.9 -0.2", "--json"});
  ASSERT_EQ(puma.exitCode(), 0) << puma.err;
  EXPECT_HAS(puma.out, "\"head\"");
  EXPECT_EQ(puma.out.find("\"puma_geometry\""), std::string::npos) << puma.out;
}

// The bench's worker, `opspace run-batch`: each folder's files as `opspace run` writes them, its
// output in the folder's log.txt, each finished folder on the done descriptor, and at the first
// run that fails it stops with that run's exit code and error line, the folders after it untouched.
TEST_F(Cli, RunBatchWritesWhatRunWritesAndStopsAtTheFirstFailure) {
  const std::string good = scenario("{name: osc_plain}");
  const std::string alone = write("alone/config.yaml", good);
  ASSERT_EQ(opspace({"run", alone, "--out", (root_ / "alone").string(), "-q"}).exitCode(), 0);
  // The log inline (as run-batch logs) or on a second core (`opspace run`'s default on two).
  ASSERT_EQ(opspace({"run", alone, "--out", (root_ / "inline").string(), "-q", "--no-log-thread"})
                .exitCode(),
            0);
  for (const char* f : {"/summary.json", "/trace.csv"})
    EXPECT_EQ(test::readAll((root_ / "inline").string() + f),
              test::readAll((root_ / "alone").string() + f))
        << f;
  std::vector<std::string> dirs;
  for (const char* d : {"a", "b", "c", "d"}) dirs.push_back((root_ / "batch" / d).string());
  write("batch/a/config.yaml", good);
  write("batch/b/config.yaml", good);
  write("batch/c/config.yaml", "scenario: [\n");  // not YAML: a ConfigError, exit code 2
  write("batch/d/config.yaml", good);
  int fds[2];
  ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
  std::vector<std::string> args = {kExe, "run-batch", "--done-fd", std::to_string(fds[1])};
  args.insert(args.end(), dirs.begin(), dirs.end());
  ChildIo io;
  io.output_file = dirs[0] + "/log.txt";
  io.keep_fds = {fds[1]};
  const pid_t pid = spawnChild(args, io);
  ::close(fds[1]);
  int status = 0;
  ASSERT_EQ(waitChild(pid, status), pid);
  std::string done;
  char buf[256];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) done.append(buf, std::size_t(n));
  ::close(fds[0]);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(done, dirs[0] + "\n" + dirs[1] + "\n");
  for (int i = 0; i < 2; ++i) {
    for (const char* f : {"/summary.json", "/trace.csv"})
      EXPECT_EQ(test::readAll(dirs[i] + f), test::readAll((root_ / "alone").string() + f)) << f;
    EXPECT_HAS(test::readAll(dirs[i] + "/log.txt"), "cli_t: status ");
  }
  const std::string log = test::readAll(dirs[2] + "/log.txt");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_HAS(log, "opspace: error: " + dirs[2] + "/config.yaml");
  EXPECT_FALSE(fs::exists(dirs[2] + "/summary.json"));
  EXPECT_FALSE(fs::exists(dirs[3] + "/log.txt"));
  EXPECT_FALSE(fs::exists(dirs[3] + "/summary.json"));
}

// Standard output and error become each run's log.txt: run-batch refuses them (and a closed
// descriptor) as --done-fd, in one line, before it runs anything.
TEST_F(Cli, RunBatchRefusesADoneDescriptorItCannotUse) {
  write("batch/a/config.yaml", scenario("{name: osc_plain}"));
  const std::string dir = (root_ / "batch" / "a").string();
  for (const char* fd : {"1", "2", "97"}) {
    const ProcessResult r = opspace({"run-batch", "--done-fd", fd, dir});
    EXPECT_EQ(r.exitCode(), 2) << r.how();
    EXPECT_EQ(r.err,
              "opspace: error: option --done-fd: expected an open file descriptor above 2, "
              "got " +
                  std::string(fd) + "\n");
  }
  EXPECT_FALSE(fs::exists(dir + "/log.txt"));
}

}  // namespace
}  // namespace opspace
