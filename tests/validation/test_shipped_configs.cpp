// `opspace validate` passes on every config shipped in configs/ (found by a glob, so that a new
// file is checked without editing this test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "process.hpp"

namespace opspace::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shippedConfigs() {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(OPSPACE_SOURCE_DIR "/configs")) {
    const std::string ext = e.path().extension().string();
    if (fs::is_regular_file(e.path()) && (ext == ".yaml" || ext == ".yml"))
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string testName(const std::string& path) {
  std::string n = fs::relative(path, OPSPACE_SOURCE_DIR "/configs").string();
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

class ShippedConfig : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedConfig, Validates) {
  const std::string dir = ::testing::TempDir() + "opspace_shipped_" + testName(GetParam());
  fs::create_directories(dir);
  const ProcessResult r = runProcess({OPSPACE_EXE, "validate", GetParam()}, dir);
  EXPECT_EQ(r.exitCode(), 0) << r.how() << "\n" << r.err;
  EXPECT_EQ(r.out, "ok: " + GetParam() + "\n");
  EXPECT_EQ(r.err, "");
}

INSTANTIATE_TEST_SUITE_P(Configs, ShippedConfig, ::testing::ValuesIn(shippedConfigs()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           return testName(i.param);
                         });

TEST(ShippedConfigs, GlobFindsScenariosAndBenches) {
  const auto all = shippedConfigs();
  const auto count = [&](const std::string& part) {
    return std::count_if(all.begin(), all.end(),
                         [&](const std::string& f) { return f.find(part) != std::string::npos; });
  };
  EXPECT_GE(count("/configs/scenarios/"), 6);
  EXPECT_GE(count("/configs/bench/"), 2);
}

}  // namespace
}  // namespace opspace::test
