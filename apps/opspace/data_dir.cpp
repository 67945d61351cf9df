#include "data_dir.hpp"

#include <climits>
#include <filesystem>

#include <unistd.h>

#include "opspace/math/error.hpp"

namespace opspace::cli {

namespace {

namespace fs = std::filesystem;

bool hasData(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "robots", ec) && fs::is_directory(dir / "configs", ec);
}

std::string findDataDir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n > 0) {
    buf[n] = '\0';
    const fs::path installed = fs::path(buf).parent_path().parent_path() / "share" / "opspace";
    if (hasData(installed)) return installed.lexically_normal().string();
  }
  if (hasData(OPSPACE_SOURCE_DIR)) return OPSPACE_SOURCE_DIR;
  return OPSPACE_INSTALL_DATA_DIR;
}

}  // namespace

const std::string& dataDir() {
  static const std::string dir = findDataDir();
  return dir;
}

std::string selfExe() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw ConfigError("cannot find the opspace program (/proc/self/exe)");
  buf[n] = '\0';
  return buf;
}

std::string dataPath(const std::string& relative) {
  return dataDir() + "/" + relative;
}

}  // namespace opspace::cli
