// The plugin host against the test plugins of tests/host/plugins: lookup, every refusal with
// its message (the file checks before dlopen included), parameter resolution at creation, and
// library lifetime.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "opspace/config/plugin_params.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/plugin/host.hpp"
#include "puma_fixture.hpp"

namespace opspace {
namespace {

std::string dir(const std::string& c) {
  return OPSPACE_TEST_PLUGIN_DIR "/" + c;
}
std::string lib(const std::string& c, const std::string& name) {
  return dir(c) + "/opspace_" + name + ".so";
}

#define EXPECT_HAS(text, fragment) EXPECT_NE((text).find(fragment), std::string::npos) << (text)

template <class E, class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error)";
}

std::string findError(const std::vector<std::string>& dirs, const std::string& name,
                      PluginKind kind = PluginKind::kStrategy) {
  return errorOf<PluginError>([&] { PluginHost(dirs).find(name, kind); });
}

class Host : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("OPSPACE_PLUGIN_PATH"); }
  void TearDown() override { unsetenv("OPSPACE_PLUGIN_PATH"); }

  // Runs one cycle of `s` at the shipped PUMA's qr pose.
  StrategyOutput run(Strategy& s) {
    computeAll(model, data, test::puma().pose("qr"), Vec6::Zero());
    const TaskTarget target;
    const TaskGains gains;
    const StrategyInput in{model,   data, target, gains, NullSpaceCompensation::kFull,
                           nullptr, 0,    0.0,    1e-3,  20.0};
    StrategyOutput out;
    decideAndCompute(s, in, out);
    return out;
  }

  Model model{test::puma()};
  Data data{model};
};

TEST_F(Host, FindsByNameWithRecord) {
  const PluginRecord r = PluginHost({dir("good")}).find("test_good", PluginKind::kStrategy);
  EXPECT_EQ(r.name, "test_good");
  EXPECT_EQ(r.version, "1.0.0");
  EXPECT_EQ(r.kind, PluginKind::kStrategy);
  EXPECT_EQ(r.file, lib("good", "test_good"));
  EXPECT_HAS(r.description, "tau = gain g");
}

TEST_F(Host, FirstFolderWinsForTheSameFileName) {
  EXPECT_EQ(
      PluginHost({dir("shadow"), dir("good")}).find("test_good", PluginKind::kStrategy).version,
      "2.0.0");
  EXPECT_EQ(
      PluginHost({dir("good"), dir("shadow")}).find("test_good", PluginKind::kStrategy).version,
      "1.0.0");
}

TEST_F(Host, FindsByPath) {
  const PluginRecord r = PluginHost().find(lib("good", "test_potential"), PluginKind::kPotential);
  EXPECT_EQ(r.name, "test_potential");
  EXPECT_EQ(r.kind, PluginKind::kPotential);
}

TEST_F(Host, SearchPathOrderAndPluginPathVariable) {
  setenv("OPSPACE_PLUGIN_PATH", (":" + dir("shadow") + "::" + dir("good") + ":").c_str(), 1);
  const PluginHost host({dir("bad")});
  const auto& path = host.searchPath();
  ASSERT_GE(path.size(), 4u);
  EXPECT_EQ(path[0], dir("bad"));
  EXPECT_EQ(path[1], dir("shadow"));
  EXPECT_EQ(path[2], dir("good"));
  EXPECT_EQ(path[3], OPSPACE_BINARY_DIR "/plugins");
  // Nothing fixed at configure time (no <install prefix>/lib/opspace/plugins), and this test
  // program has no ../lib/opspace/plugins: the path ends there.
  EXPECT_EQ(path.size(), 4u);
  EXPECT_EQ(host.find("test_good", PluginKind::kStrategy).version, "2.0.0");
  EXPECT_EQ(host.find("test_nan", PluginKind::kStrategy).file, lib("good", "test_nan"));
  // The index (what `opspace plugins` prints) holds the same path, each folder's existence read.
  const PluginIndex index = PluginHost({dir("bad"), dir("missing")}).index();
  ASSERT_EQ(index.search_path.size(), 5u);
  EXPECT_EQ(index.search_path[0].path, dir("bad"));
  EXPECT_TRUE(index.search_path[0].exists);
  EXPECT_EQ(index.search_path[1].path, dir("missing"));
  EXPECT_FALSE(index.search_path[1].exists);
}

TEST_F(Host, ListsEveryKind) {
  const auto records = PluginHost({dir("good")}).list();
  auto has = [&](const std::string& name, PluginKind kind) {
    for (const auto& r : records)
      if (r.name == name) return r.kind == kind;
    return false;
  };
  EXPECT_TRUE(has("test_good", PluginKind::kStrategy));
  EXPECT_TRUE(has("test_potential", PluginKind::kPotential));
  EXPECT_TRUE(has("test_nan", PluginKind::kStrategy));
  EXPECT_TRUE(has("test_throw", PluginKind::kStrategy));
}

TEST_F(Host, ListRefusesBadLibrariesUnlessSkipped) {
  EXPECT_THROW(PluginHost({dir("bad")}).list(), PluginError);
  for (const auto& r : PluginHost({dir("bad")}).list(true))
    EXPECT_EQ(r.file.find(dir("bad")), std::string::npos) << r.file;
}

TEST_F(Host, MissingName) {
  EXPECT_HAS(findError({dir("good")}, "nope"), "plugin 'nope' not found in: " + dir("good") + ", ");
}

TEST_F(Host, MissingFile) {
  EXPECT_HAS(findError({}, lib("good", "nope")), lib("good", "nope") + ": no such plugin library");
}

TEST_F(Host, NotAPlugin) {
  EXPECT_HAS(findError({}, lib("bad", "test_noinfo")),
             lib("bad", "test_noinfo") + ": not an opspace plugin (no opspace_plugin_info)");
}

TEST_F(Host, NotASharedLibrary) {
  EXPECT_HAS(findError({}, lib("bad", "garbage")),
             lib("bad", "garbage") + ": not a loadable shared library: ");
}

TEST_F(Host, Directory) {
  EXPECT_HAS(findError({}, lib("bad", "test_dir")),
             lib("bad", "test_dir") + ": is a directory, expected a plugin library");
}

TEST_F(Host, OtherInterfaceVersionNamesBoth) {
  const std::string e = findError({dir("bad")}, "test_iface");
  EXPECT_HAS(e, "plugin 'test_iface' (" + lib("bad", "test_iface") + ")");
  EXPECT_HAS(e, "interface version 999, host expects " + std::to_string(hostInterfaceVersion()));
}

TEST_F(Host, OtherAbiTagNamesBoth) {
  EXPECT_HAS(findError({}, lib("bad", "test_abi")), "plugin 'test_abi' (" + lib("bad", "test_abi") +
                                                        "): ABI tag 'other-abi', host '" +
                                                        hostAbiTag() + "'");
}

// Built with another fingerprint (as against other SDK headers): refused in one line naming the
// plugin, the fingerprint found and the host's; the host's names the headers' hash, Eigen's static
// alignment, the std::string ABI and the compiler.
TEST_F(Host, OtherFingerprintNamesPluginFoundAndExpected) {
  const std::string e = findError({dir("bad")}, "test_fingerprint");
  EXPECT_HAS(e, "plugin 'test_fingerprint' (" + lib("bad", "test_fingerprint") +
                    "): SDK fingerprint 'sdk-0123456789abcdef/other', host expects '" +
                    hostFingerprint() + "'");
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  const std::string host = hostFingerprint();
  EXPECT_EQ(host.rfind("sdk-", 0), 0u) << host;
  EXPECT_EQ(host.find("unknown"), std::string::npos) << host;  // the tree's headers were hashed
  EXPECT_HAS(host, "/static-align-");
  EXPECT_HAS(host, "/cxx11-abi-");
  EXPECT_TRUE(host.find("/gcc-") != std::string::npos || host.find("/clang-") != std::string::npos)
      << host;
  // Every plugin of the tree carries the host's fingerprint.
  EXPECT_EQ(PluginHost({dir("good")}).find("test_good").name, "test_good");
}

// dup/ holds opspace_dup.so and a misnamed copy, opspace_dup_copy.so, that declares 'dup' too
// (the opspace_foo.so declaring sr_inverse). One rule everywhere: a file's declared name
// must be its file name's. The right one is found; the copy is refused by name, by path and in
// the index, with the same reason.
TEST_F(Host, MisnamedCopyIsRefusedEverywhereAndDoesNotBreakTheRightOne) {
  const PluginHost host({dir("dup")});
  EXPECT_EQ(host.find("dup", PluginKind::kStrategy).file, lib("dup", "dup"));
  const std::string why = lib("dup", "dup_copy") +
                          ": declares plugin name 'dup', expected 'dup_copy' (from its file name)";
  EXPECT_HAS(findError({dir("dup")}, "dup_copy"), why);
  EXPECT_HAS(findError({}, lib("dup", "dup_copy")), why);  // by path: the same refusal
  EXPECT_HAS(errorOf<PluginError>(
                 [&] { PluginHost().createStrategy(lib("dup", "dup_copy"), nullptr, model); }),
             why);
  const PluginIndex index = host.index();
  ASSERT_EQ(index.refused.size(), 1u);
  EXPECT_EQ(index.refused[0].file, lib("dup", "dup_copy"));
  EXPECT_EQ(index.refused[0].reason, why);
  bool listed = false;
  for (const auto& r : index.plugins) listed |= r.file == lib("dup", "dup");
  EXPECT_TRUE(listed);
  EXPECT_HAS(errorOf<PluginError>([&] { host.list(); }), why);
}

TEST_F(Host, NameMustMatchFileName) {
  const std::string why = "declares plugin name 'test_other_name', expected 'test_misnamed'";
  EXPECT_HAS(findError({dir("bad")}, "test_misnamed"), why);
  EXPECT_HAS(findError({}, lib("bad", "test_misnamed")), why);
}

// Every library file of bad/ is in the index's refused list, with the reason find() gives.
TEST_F(Host, IndexListsEveryRefusedFileWithItsReason) {
  const PluginIndex index = PluginHost({dir("bad")}).index();
  std::vector<std::string> files;
  for (const auto& r : index.refused) {
    files.push_back(r.file);
    EXPECT_EQ(r.reason, findError({}, r.file));
  }
  for (const char* name : {"garbage", "test_abi", "test_dir", "test_fingerprint", "test_iface",
                           "test_misnamed", "test_noinfo", "test_unknown_req"})
    EXPECT_NE(std::find(files.begin(), files.end(), lib("bad", name)), files.end()) << name;
  for (const auto& r : index.plugins) EXPECT_EQ(r.file.find(dir("bad")), std::string::npos);
}

// A requirement this host does not know is refused at lookup, naming it and the known ones.
TEST_F(Host, UnknownRequirementIsRefusedNamingTheKnownOnes) {
  const std::string e = findError({dir("bad")}, "test_unknown_req");
  EXPECT_HAS(e, "plugin 'test_unknown_req' (" + lib("bad", "test_unknown_req") +
                    "): requires 'warp_drive', which this host does not know (known: "
                    "puma_geometry)");
}

// A plugin that requires puma_geometry: created on the PUMA; on an arm without a spherical
// wrist (a_4 = 5 cm) refused before configure, in one line naming the plugin, the requirement,
// the robot and the entry at fault.
TEST_F(Host, RequirementCheckedAgainstTheRobotBeforeConfigure) {
  const PluginHost host({dir("good")});
  const PluginHandle<Strategy> ok = host.createStrategy("test_puma_only", nullptr, model);
  EXPECT_EQ(ok.record.requirements, std::vector<std::string>{"puma_geometry"});
  RobotDescription offset = test::puma();
  offset.joints[4].a_m = 0.05;
  const Model other(offset);
  const std::string e =
      errorOf<PluginError>([&] { host.createStrategy("test_puma_only", nullptr, other); });
  EXPECT_HAS(e, "plugin 'test_puma_only' requires puma_geometry (");
  EXPECT_HAS(e, "); robot 'puma560' (" + test::pumaPath() +
                    ") does not meet it: joints[4].a_m: expected 0, got 0.05");
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  // The plugin without the declaration runs on either arm.
  EXPECT_NO_THROW(host.createStrategy("test_good", nullptr, other));
}

// The shipped plugins: what assumes the PUMA says so; the generic ones require nothing.
TEST_F(Host, ShippedPluginsDeclareThePumaGeometryTheyAssume) {
  const PluginHost host;
  for (const char* name : {"row_collapse", "head_escape", "wrist_escape", "elbow_escape"})
    EXPECT_EQ(host.find(name).requirements, std::vector<std::string>{"puma_geometry"}) << name;
  for (const char* name : {"osc_plain", "dls", "svd_collapse", "joint_fallback", "posture",
                           "joint_limits", "singular_escape"})
    EXPECT_TRUE(host.find(name).requirements.empty()) << name;
}

TEST_F(Host, WrongKind) {
  EXPECT_HAS(findError({dir("good")}, "test_potential", PluginKind::kStrategy),
             "plugin 'test_potential' (" + lib("good", "test_potential") +
                 "): expected a strategy, got a potential");
  EXPECT_HAS(findError({dir("good")}, "test_good", PluginKind::kPotential),
             "expected a potential, got a strategy");
}

TEST_F(Host, SchemaAsDeclared) {
  const PluginHost host({dir("good")});
  const ParamSchema s = host.schema(host.find("test_good", PluginKind::kStrategy));
  ASSERT_EQ(s.specs().size(), 6u);
  const ParamSpec* gain = s.find("gain");
  ASSERT_NE(gain, nullptr);
  EXPECT_EQ(gain->unit, "1/s");
  EXPECT_EQ(gain->max, 10.0);
  EXPECT_EQ(s.find("mode")->choices, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(s.find("offset")->size, 3u);
}

TEST_F(Host, CreatesWithDefaultParams) {
  const auto h = PluginHost({dir("good")}).createStrategy("test_good", nullptr, model);
  EXPECT_EQ(h.params.getDouble("gain"), 1.0);
  EXPECT_EQ(h.params.getString("mode"), "a");
  const StrategyOutput out = run(*h);
  EXPECT_LT((out.tau - data.g).norm(), 1e-12);
  EXPECT_STREQ(out.mode, "mode_a");
}

TEST_F(Host, CreatesWithParamsFromYaml) {
  const YamlNode cfg = YamlNode::loadString(
      "strategy:\n  params: {gain: 2, mode: b, offset: [1, 2, 3]}\n", "run.yaml");
  const YamlNode node = cfg.at("strategy").at("params");
  const YamlParams p(&node);
  const auto h = PluginHost({dir("good")}).createStrategy("test_good", &p, model);
  const StrategyOutput out = run(*h);
  Vec6 expected = 2.0 * data.g;
  expected.head<3>() += Vec3(1, 2, 3);
  EXPECT_LT((out.tau - expected).norm(), 1e-12);
  EXPECT_STREQ(out.mode, "mode_b");
}

std::string createError(const Model& model, const std::string& params) {
  const YamlNode cfg = YamlNode::loadString("params: " + params + "\n", "run.yaml");
  const YamlNode node = cfg.at("params");
  const YamlParams p(&node);
  return errorOf<ConfigError>(
      [&] { PluginHost({dir("good")}).createStrategy("test_good", &p, model); });
}

TEST_F(Host, CreateRejectsBadParams) {
  EXPECT_HAS(createError(model, "{gian: 1}"),
             "run.yaml:1: key 'params.gian': unknown parameter of plugin 'test_good', expected "
             "one of: gain, mode, offset, count, verbose, fail");
  EXPECT_HAS(createError(model, "{gain: 12}"),
             "key 'params.gain': expected a number in [0, 10] (1/s), got '12'");
  EXPECT_HAS(createError(model, "{gain: high}"),
             "expected a number for parameter 'gain' of plugin 'test_good', got 'high'");
}

TEST_F(Host, ConfigureErrors) {
  EXPECT_HAS(createError(model, "{fail: config}"), "test.yaml:3: key 'fail': asked to fail");
  const YamlNode cfg = YamlNode::loadString("params: {fail: runtime}\n", "run.yaml");
  const YamlNode node = cfg.at("params");
  const YamlParams p(&node);
  EXPECT_HAS(errorOf<PluginError>(
                 [&] { PluginHost({dir("good")}).createStrategy("test_good", &p, model); }),
             "plugin 'test_good': configure failed: asked to fail");
}

TEST_F(Host, CreateChecksKind) {
  EXPECT_HAS(errorOf<PluginError>(
                 [&] { PluginHost({dir("good")}).createPotential("test_good", nullptr, model); }),
             "expected a potential, got a strategy");
}

bool mapped(const std::string& file) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(file) != std::string::npos) return true;
  return false;
}

// The handle alone keeps its library loaded, and the library goes with the last handle (the
// plugins are built with -fno-gnu-unique, so that dlclose does unload them).
TEST_F(Host, HandleKeepsLibraryAfterHostIsGone) {
  const std::string file = lib("shadow", "test_good");
  PluginHandle<Strategy> h;
  {
    const PluginHost host({dir("shadow")});
    h = host.createStrategy("test_good", nullptr, model);
  }
  EXPECT_TRUE(mapped(file));
  EXPECT_LT((run(*h).tau - data.g).norm(), 1e-12);
  PluginHandle<Strategy> moved = std::move(h);
  h = PluginHost({dir("good")}).createStrategy("test_good", nullptr, model);  // replace
  EXPECT_EQ(h.record.version, "1.0.0");
  EXPECT_LT((run(*moved).tau - data.g).norm(), 1e-12);
  EXPECT_TRUE(mapped(file));
  moved = PluginHandle<Strategy>();
  EXPECT_FALSE(mapped(file));
}

TEST_F(Host, CreatesPotential) {
  const auto h = PluginHost({dir("good")}).createPotential("test_potential", nullptr, model);
  computeAll(model, data, test::puma().pose("qr"), Vec6::Zero());
  const TaskTarget target;
  const Vec6 accel = Vec6::Zero();
  const SingularitySet singular;
  const PotentialInput in{model, data, target, accel, singular, 0.0};
  Vec6 gamma0;
  h->compute(in, gamma0);
  EXPECT_LT((gamma0 + 2.0 * data.q).norm(), 1e-12);
}

TEST_F(Host, SafetyTestPluginsLoad) {
  const PluginHost host({dir("good")});
  const auto nan = host.createStrategy("test_nan", nullptr, model);
  EXPECT_TRUE(std::isnan(run(*nan).tau[0]));
  const auto thrower = host.createStrategy("test_throw", nullptr, model);
  EXPECT_THROW(run(*thrower), std::runtime_error);
}

}  // namespace
}  // namespace opspace
