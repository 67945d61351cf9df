#include "opspace/modules/module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

namespace opspace {

namespace fs = std::filesystem;

namespace {

/// dlerror()'s text on one line, without the file name it starts with.
std::string reason(const std::string& file) {
  const char* e = ::dlerror();
  std::string r = e ? e : "unknown error";
  if (r.compare(0, file.size() + 2, file + ": ") == 0) r.erase(0, file.size() + 2);
  for (char& c : r)
    if (c == '\n') c = ' ';
  return r;
}

}  // namespace

std::string moduleDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "lib/opspace/modules";
  return (exe.parent_path().parent_path() / "lib" / "opspace" / "modules").string();
}

void* moduleEntry(const std::string& name, const char* entry) {
  static std::mutex mutex;
  static std::map<std::string, void*> loaded;  // never closed: their objects live to the end
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string dir = moduleDir(), base = "opspace_" + name + ".so";
  const std::string file = dir + "/" + base;
  void*& handle = loaded[name];
  if (!handle) handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw std::runtime_error("cannot load module " + base + " (searched " + dir +
                             "): " + reason(file));
  ::dlerror();
  void* address = ::dlsym(handle, entry);
  if (!address)
    throw std::runtime_error(file + ": not an opspace module (no " + entry + "): " + reason(file));
  return address;
}

}  // namespace opspace
