// The host's checks of a plugin file made before dlopen runs any of its code: a regular file, an
// ELF shared object of this host, with the registration line's entry points in its dynamic
// symbol table (read by hand), named opspace_<name>.so. Damaged copies of a real plugin and
// real libraries without the entry points (libasan, libopspace_plugin) give one-line errors, and
// none of them gets mapped into the process.
#include <gtest/gtest.h>

#include <elf.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "opspace/math/error.hpp"
#include "opspace/plugin/host.hpp"

namespace opspace {
namespace {

namespace fs = std::filesystem;

#define EXPECT_HAS(text, fragment) EXPECT_NE((text).find(fragment), std::string::npos) << (text)

const std::string kGood = OPSPACE_TEST_PLUGIN_DIR "/good/opspace_test_good.so";

std::string findError(const std::vector<std::string>& dirs, const std::string& name) {
  try {
    PluginHost(dirs).find(name, PluginKind::kStrategy);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "(no error)";
}

bool mapped(const std::string& file) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(file) != std::string::npos) return true;
  return false;
}

class PluginFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("OPSPACE_PLUGIN_PATH");
    dir_ = fs::temp_directory_path() / ("opspace_plugin_files_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ifstream in(kGood, std::ios::binary);
    good_.assign(std::istreambuf_iterator<char>(in), {});
    ASSERT_GT(good_.size(), sizeof(Elf64_Ehdr));
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes `bytes` as dir/opspace_<name>.so and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string f = (dir_ / ("opspace_" + name + ".so")).string();
    std::ofstream(f, std::ios::binary) << bytes;
    return f;
  }
  /// The good plugin with the header field at `offset` set to `value`.
  template <class T>
  std::string patched(std::size_t offset, T value) const {
    std::string b = good_;
    std::memcpy(&b[offset], &value, sizeof value);
    return b;
  }

  fs::path dir_;
  std::string good_;
};

TEST_F(PluginFiles, TheGoodCopyLoads) {
  const std::string f = write("test_good", good_);
  EXPECT_EQ(PluginHost({dir_.string()}).find("test_good", PluginKind::kStrategy).file, f);
}

TEST_F(PluginFiles, DamagedElfFilesAreRefusedBeforeLoading) {
  const std::string prefix = ": not a loadable shared library: ";
  const struct {
    const char* name;
    std::string bytes;
    const char* why;
  } cases[] = {
      {"empty", "", "not an ELF file (too short)"},
      {"header_only", good_.substr(0, 40), "not an ELF file (too short)"},
      {"text", std::string(200, 'x'), "not an ELF file"},
      {"truncated", good_.substr(0, 4096), "section header table beyond the end of the file"},
      {"elf32", patched<unsigned char>(EI_CLASS, ELFCLASS32), "a 32-bit ELF file, expected 64-bit"},
      {"exec", patched<Elf64_Half>(offsetof(Elf64_Ehdr, e_type), ET_EXEC),
       "ELF type 2, expected a shared object (ET_DYN)"},
      {"machine", patched<Elf64_Half>(offsetof(Elf64_Ehdr, e_machine), EM_RISCV), "ELF machine "},
      {"shoff", patched<Elf64_Off>(offsetof(Elf64_Ehdr, e_shoff), ~Elf64_Off{0} - 8),
       "section header table beyond the end of the file"},
      {"shnum", patched<Elf64_Half>(offsetof(Elf64_Ehdr, e_shnum), 0),
       "no dynamic symbol table (.dynsym)"},
  };
  for (const auto& c : cases) {
    const std::string f = write(c.name, c.bytes);
    const std::string e = findError({}, f);
    EXPECT_HAS(e, f + prefix + c.why);
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_FALSE(mapped(f)) << c.name;
  }
}

// A .dynsym whose string table offset points past the end of the file.
TEST_F(PluginFiles, DynsymStringTableOutsideTheFileIsRefused) {
  std::string b = good_;
  Elf64_Ehdr e;
  std::memcpy(&e, b.data(), sizeof e);
  for (unsigned i = 0; i < e.e_shnum; ++i) {
    Elf64_Shdr s;
    const std::size_t at = e.e_shoff + i * sizeof s;
    std::memcpy(&s, b.data() + at, sizeof s);
    if (s.sh_type != SHT_DYNSYM) continue;
    Elf64_Shdr str;
    const std::size_t str_at = e.e_shoff + s.sh_link * sizeof str;
    std::memcpy(&str, b.data() + str_at, sizeof str);
    str.sh_offset = b.size() - 1;
    std::memcpy(&b[str_at], &str, sizeof str);
  }
  const std::string f = write("bad_strtab", b);
  EXPECT_HAS(findError({}, f), f + ": not a loadable shared library: .dynstr beyond the end");
}

// The case: a strategy path to libasan ended the process with ASan's own message. Its
// symbols are read from the file and it is refused without being loaded.
TEST_F(PluginFiles, LibasanAndOtherLibrariesWithoutEntryPointsAreNotLoaded) {
  std::vector<std::string> libs{OPSPACE_PLUGIN_LIBRARY};
  if (fs::is_regular_file(OPSPACE_LIBASAN)) libs.push_back(OPSPACE_LIBASAN);
  for (const auto& lib : libs) {
    const std::string f = fs::absolute(lib).lexically_normal().string();
    const bool was_mapped = mapped(fs::canonical(f).string());
    EXPECT_EQ(findError({}, f), f + ": not an opspace plugin (no opspace_plugin_info)");
    EXPECT_EQ(mapped(fs::canonical(f).string()), was_mapped) << f;
  }
}

TEST_F(PluginFiles, ByPathTheFileMustBeNamedOpspaceName) {
  const std::string f = (dir_ / "libmine.so").string();
  std::ofstream(f, std::ios::binary) << good_;
  EXPECT_EQ(findError({}, f),
            f + ": expected a plugin file named opspace_<name>.so, got 'libmine.so'");
  EXPECT_FALSE(mapped(f));
}

// A FIFO named like a plugin: refused at once, never opened (opening it would block).
TEST_F(PluginFiles, AFifoIsRefusedWithoutBlocking) {
  const std::string f = (dir_ / "opspace_fifo.so").string();
  ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0);
  EXPECT_EQ(findError({dir_.string()}, "fifo"),
            f + ": not a regular file, expected a plugin library");
  const PluginIndex index = PluginHost({dir_.string()}).index();
  ASSERT_EQ(index.refused.size(), 1u);
  EXPECT_EQ(index.refused[0].file, f);
}

TEST(PluginName, PathsAreResolvedAgainstTheFilesFolder) {
  EXPECT_EQ(resolvePluginName("osc_plain", "/some/dir"), "osc_plain");
  EXPECT_EQ(resolvePluginName("lib/opspace_x.so", "/some/dir"), "/some/dir/lib/opspace_x.so");
  EXPECT_EQ(resolvePluginName("../p/opspace_x.so", "/some/dir"), "/some/p/opspace_x.so");
  EXPECT_EQ(resolvePluginName("/abs/opspace_x.so", "/some/dir"), "/abs/opspace_x.so");
  EXPECT_EQ(resolvePluginName("opspace_x.so", "/d"), "/d/opspace_x.so");
  EXPECT_EQ(resolvePluginName("opspace_x.so", ""),
            (fs::current_path() / "opspace_x.so").lexically_normal().string());
}

}  // namespace
}  // namespace opspace
