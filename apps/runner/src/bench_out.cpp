#include "opspace/runner/bench_out.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "opspace/config/json_writer.hpp"
#include "opspace/math/error.hpp"
#include "run_files.hpp"

namespace opspace {

namespace fs = std::filesystem;

namespace {

constexpr const char* kWrittenBy = "opspace bench";
constexpr const char* kLockFile = ".lock";

/// Every entry under `dir` (symbolic links not followed), relative, folders ending in '/',
/// sorted; the top-level marker left out. `odd` gets the first entry that is neither a regular
/// file nor a folder (a bench writes none).
std::vector<std::string> listTree(const fs::path& dir, std::string& odd) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    std::string rel = it->path().lexically_relative(dir).generic_string();
    const fs::file_status st = it->symlink_status();
    if (fs::is_directory(st))
      rel += "/";
    else if (!fs::is_regular_file(st) && odd.empty())
      odd = rel;
    if (rel != kBenchMarker) out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The entries a marker lists; throws ConfigError if it is not a bench's marker.
std::set<std::string> readMarker(const std::string& path) {
  std::set<std::string> files;
  bool ok = false;
  try {
    const YAML::Node n = YAML::LoadFile(path);
    ok = n.IsMap() && n["written_by"] && n["written_by"].as<std::string>() == kWrittenBy &&
         n["files"] && n["files"].IsSequence();
    if (ok)
      for (const auto& f : n["files"]) files.insert(f.as<std::string>());
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok)
    throw ConfigError("option --out: " + path + ": expected the marker of a bench's output (" +
                      "written_by: " + kWrittenBy + ", files: [...]), got a file that is not");
  return files;
}

void writeMarker(const std::string& dir) {
  std::string odd;
  const std::vector<std::string> files = listTree(dir, odd);
  JsonWriter w;
  w.beginObject();
  w.key("written_by").value(kWrittenBy);
  w.key("files").beginArray();
  for (const auto& f : files) w.value(f);
  w.endArray();
  w.endObject();
  writeFileAtomically(dir + "/" + kBenchMarker, w.str());
}

/// The first entry of `dir` that no bench wrote, and why; "" if there is none.
std::string foreignEntry(const std::string& dir) {
  std::string odd;
  const std::vector<std::string> entries = listTree(dir, odd);
  const std::string marker = dir + "/" + kBenchMarker;
  if (!odd.empty()) return "'" + odd + "' (not a file or folder a bench writes)";
  if (!fs::exists(fs::symlink_status(marker)))
    return entries.empty() ? "" : "'" + entries.front() + "' and no bench marker " + kBenchMarker;
  if (!fs::is_regular_file(fs::symlink_status(marker)))
    return std::string("a ") + kBenchMarker + " that is not a file";
  const std::set<std::string> listed = readMarker(marker);
  for (const auto& e : entries)
    if (!listed.count(e)) return "'" + e + "', not in its marker " + kBenchMarker;
  return "";
}

/// Removes `path` (a staging folder) if it holds a lock file that no process holds.
void removeIfStale(const fs::path& path) {
  const int fd = ::open((path / kLockFile).c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return;  // not a staging folder of this program: not ours to remove
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ::close(fd);
}

void removeStaleStaging(const fs::path& out) {
  const std::string prefix = out.filename().string() + ".partial-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    if (!std::all_of(name.begin() + static_cast<long>(prefix.size()), name.end(),
                     [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    if (fs::is_directory(e.symlink_status())) removeIfStale(e.path());
  }
}

/// Swaps the folders `from` and `to` (both exist) in one step; falls back to two renames on a
/// file system without RENAME_EXCHANGE, the old output moved to `aside`.
void swapIn(const std::string& from, const std::string& to, const std::string& aside) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) return;
  const int err = errno;
  if (err != EINVAL && err != ENOSYS && err != EOPNOTSUPP)
    throw ConfigError("option --out: cannot move the new output into " + to + ": " +
                      std::strerror(err));
  if (std::rename(to.c_str(), aside.c_str()) != 0 || std::rename(from.c_str(), to.c_str()) != 0) {
    const int err2 = errno;
    std::rename(aside.c_str(), to.c_str());
    throw ConfigError("option --out: cannot move the new output into " + to + ": " +
                      std::strerror(err2));
  }
}

}  // namespace

std::string benchOutDir(const std::string& out) {
  if (out.empty()) throw ConfigError("option --out: expected a folder, got an empty string");
  fs::path p;
  fs::path cwd;
  try {
    p = fs::weakly_canonical(fs::absolute(out));
    cwd = fs::current_path();
  } catch (const fs::filesystem_error& e) {
    throw ConfigError("option --out: " + out + ": " + e.code().message());
  }
  if (!p.has_filename()) p = p.parent_path();  // "T2/" is T2
  const fs::path rel = cwd.lexically_relative(p);
  if (!rel.empty() && *rel.begin() != "..")
    throw ConfigError(
        "option --out: expected a folder that does not hold the working directory "
        "(a bench replaces its whole output folder), got '" +
        out + "' (" + p.string() + ")");
  return p.string();
}

void checkBenchOutDir(const std::string& dir) {
  std::string why;
  try {
    const fs::file_status st = fs::symlink_status(dir);
    if (!fs::exists(st)) return;
    if (!fs::is_directory(st))
      throw ConfigError("option --out: expected a folder, got a file that is not one: " + dir);
    why = foreignEntry(dir);
  } catch (const fs::filesystem_error& e) {
    throw ConfigError("option --out: " + dir + ": cannot read it: " + e.code().message());
  }
  if (!why.empty())
    throw ConfigError("option --out: expected an empty folder or one a bench wrote, got " + dir +
                      " holding " + why +
                      "; a bench replaces only what a bench wrote: move it or choose another "
                      "folder");
}

BenchStaging::BenchStaging(const std::string& out_dir) : out_(out_dir) {
  const fs::path out(out_);
  std::error_code ec;
  fs::create_directories(out.parent_path(), ec);
  if (ec)
    throw ConfigError("option --out: cannot create " + out.parent_path().string() + ": " +
                      ec.message());
  removeStaleStaging(out);
  // Made under a name no bench cleans, locked, then renamed: a bench that sees OUT.partial-PID
  // always finds its lock taken while this bench lives.
  root_ = out_ + ".partial-" + std::to_string(::getpid());
  const std::string init = root_ + ".init";
  fs::remove_all(init, ec);
  if (fs::exists(fs::symlink_status(root_)) || !fs::create_directory(init, ec))
    throw ConfigError("option --out: cannot make the staging folder " + root_ +
                      (ec ? ": " + ec.message() : ": it exists and no bench of ours holds it"));
  lock_fd_ = ::open((init + "/" + kLockFile).c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX) != 0 ||
      std::rename(init.c_str(), root_.c_str()) != 0) {
    const int err = errno;
    fs::remove_all(init, ec);
    if (lock_fd_ >= 0) ::close(lock_fd_);
    throw ConfigError("option --out: cannot make the staging folder " + root_ + ": " +
                      std::strerror(err));
  }
  dir_ = root_ + "/out";
  fs::create_directory(dir_);
}

BenchStaging::~BenchStaging() {
  std::error_code ec;
  fs::remove_all(root_, ec);  // the lock is held until it is gone
  ::close(lock_fd_);
}

void BenchStaging::commit() {
  writeMarker(dir_);
  // No signal between the last check of the output folder and the swap.
  sigset_t set, old;
  sigemptyset(&set);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  ::sigprocmask(SIG_BLOCK, &set, &old);
  try {
    checkBenchOutDir(out_);  // the folder may have changed during the bench
    if (fs::exists(fs::symlink_status(out_)))
      swapIn(dir_, out_, root_ + "/old");
    else if (std::rename(dir_.c_str(), out_.c_str()) != 0)
      throw ConfigError("option --out: cannot move the new output into " + out_ + ": " +
                        std::strerror(errno));
  } catch (const ConfigError& e) {
    // Keep the new results where no bench removes them, and say where.
    const std::string kept = out_ + ".new-" + std::to_string(::getpid());
    const bool moved = std::rename(dir_.c_str(), kept.c_str()) == 0;
    ::sigprocmask(SIG_SETMASK, &old, nullptr);
    throw ConfigError(std::string(e.what()) +
                      (moved ? "; the new results are in " + kept : std::string()));
  }
  ::sigprocmask(SIG_SETMASK, &old, nullptr);
}

}  // namespace opspace
