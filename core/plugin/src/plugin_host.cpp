// PluginHost: search path, the file checks (ELF entry points, file name), loading through
// Boost.DLL, info-record checks, instance creation.
#include "opspace/plugin/host.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <dlfcn.h>

#include <boost/dll/shared_library.hpp>

#include "elf_symbols.hpp"
#include "opspace/math/error.hpp"
#include "opspace/plugin/requirements.hpp"

namespace opspace {

namespace fs = std::filesystem;
using Library = boost::dll::shared_library;

namespace {

/// A loaded and checked library. The record's strings are copies: nothing points into the
/// library once it is unloaded.
struct Loaded {
  std::shared_ptr<Library> lib;
  PluginRecord record;
};

std::string str(const char* s) {
  return s ? s : "";
}

std::string normalDir(const std::string& d) {
  fs::path p = fs::absolute(fs::path(d)).lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p.string();
}

/// "opspace_x.so" -> "x"; "" for other names.
std::string nameFromFile(const fs::path& file) {
  const std::string f = file.filename().string();
  const std::string pre = "opspace_", suf = ".so";
  if (f.size() <= pre.size() + suf.size() || f.compare(0, pre.size(), pre) != 0 ||
      f.compare(f.size() - suf.size(), suf.size(), suf) != 0)
    return "";
  return f.substr(pre.size(), f.size() - pre.size() - suf.size());
}

/// Boost.DLL wraps dlerror() in a long message: keep dlerror's text, without the file name.
std::string loadReason(const std::exception& e, const std::string& file) {
  std::string w = e.what();
  const std::string tag = "(dlerror system message: ";
  const auto p = w.find(tag);
  if (p == std::string::npos) return w;
  w = w.substr(p + tag.size());
  const auto close = w.rfind(')');
  if (close != std::string::npos) w.erase(close);
  if (w.compare(0, file.size() + 2, file + ": ") == 0) w.erase(0, file.size() + 2);
  return w;
}

/// The plugin folder of this copy of opspace: the build's plugin folder when this library is the
/// build tree's libopspace_plugin, else lib/opspace/plugins beside the installed library (so that
/// a prefix given at `cmake --install --prefix` time works). The build folder when unknown.
std::string ownPluginDir() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&ownPluginDir), &info) == 0 || !info.dli_fname)
    return OPSPACE_BUILD_PLUGIN_DIR;
  std::error_code ec, ec_build;
  const fs::path self_dir = fs::canonical(info.dli_fname, ec).parent_path();
  if (ec) return OPSPACE_BUILD_PLUGIN_DIR;
  const fs::path build_dir = fs::canonical(OPSPACE_BUILD_CORE_DIR, ec_build);
  if (!ec_build && self_dir == build_dir) return OPSPACE_BUILD_PLUGIN_DIR;
  return (self_dir / "opspace" / "plugins").string();
}

/// ../lib/opspace/plugins beside the running program (/proc/self/exe), or "" when it does not
/// exist (a test program, a build tree's bin/).
std::string programPluginDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path d = exe.parent_path().parent_path() / "lib" / "opspace" / "plugins";
  return fs::is_directory(d, ec) ? d.string() : "";
}

std::optional<PluginKind> kindFromText(const std::string& k) {
  if (k == "strategy") return PluginKind::kStrategy;
  if (k == "potential") return PluginKind::kPotential;
  return std::nullopt;
}

std::string unknownRequirement(const std::string& name) {
  std::string known;
  for (const RobotRequirement& r : robotRequirements())
    known += (known.empty() ? "" : ", ") + std::string(r.name);
  return "requires '" + name + "', which this host does not know (known: " + known + ")";
}

/// Throws PluginError for the first of the plugin's requirements that `model` does not meet.
void checkRequirements(const PluginRecord& r, const Model& model) {
  for (const std::string& q : r.requirements) {
    const RobotRequirement* req = findRobotRequirement(q);
    const std::string why = req->mismatch(model);
    if (why.empty()) continue;
    const RobotDescription& d = model.description;
    throw PluginError("plugin '" + r.name + "' requires " + q + " (" + req->description +
                      "); robot '" + d.name + "'" + (d.file.empty() ? "" : " (" + d.file + ")") +
                      " does not meet it: " + why);
  }
}

std::string nameMismatch(const PluginRecord& r) {
  return r.file + ": declares plugin name '" + r.name + "', expected '" + nameFromFile(r.file) +
         "' (from its file name)";
}

const char* const kEntryPoints[] = {"opspace_plugin_info", "opspace_plugin_schema"};
const char* const kFactories[] = {"opspace_create_strategy", "opspace_create_potential"};

/// The checks made on the file alone, before dlopen runs any of its code: a regular file, an
/// ELF shared object with the registration line's entry points, named opspace_<name>.so.
void checkFile(const std::string& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw PluginError(file + ": is a directory, expected a plugin library");
  if (!fs::exists(file, ec)) throw PluginError(file + ": no such plugin library");
  if (!fs::is_regular_file(file, ec))
    throw PluginError(file + ": not a regular file, expected a plugin library");
  const std::vector<std::string> syms = definedDynamicSymbols(file);
  auto has = [&](const char* s) { return std::find(syms.begin(), syms.end(), s) != syms.end(); };
  for (const char* s : kEntryPoints)
    if (!has(s)) throw PluginError(file + ": not an opspace plugin (no " + s + ")");
  if (!has(kFactories[0]) && !has(kFactories[1]))
    throw PluginError(file + ": not an opspace plugin (no " + kFactories[0] + " or " +
                      kFactories[1] + ")");
  if (nameFromFile(file).empty())
    throw PluginError(file + ": expected a plugin file named opspace_<name>.so, got '" +
                      fs::path(file).filename().string() + "'");
}

/// Loads `file` (absolute) and checks it, in the order the checks become meaningful: the file
/// (checkFile), its info record, the kind when `kind` is given, the declared name against the
/// file name, the requirements it declares (known to this host).
Loaded loadChecked(const std::string& file, const PluginKind* kind) {
  checkFile(file);
  Loaded out;
  try {
    // rtld_now: an unresolved symbol fails here rather than in the middle of a run.
    out.lib = std::make_shared<Library>(
        file, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError(file + ": not a loadable shared library: " + loadReason(e, file));
  }
  if (!out.lib->has("opspace_plugin_info"))
    throw PluginError(file + ": not an opspace plugin (no opspace_plugin_info)");
  const PluginInfo* info = out.lib->get_alias<const PluginInfo*()>("opspace_plugin_info")();
  if (!info) throw PluginError(file + ": not an opspace plugin (null opspace_plugin_info)");

  PluginRecord& r = out.record;
  r.kind = PluginKind::kStrategy;
  r.file = file;
  r.name = str(info->name);
  const std::string who =
      "plugin '" + (r.name.empty() ? nameFromFile(file) : r.name) + "' (" + file + ")";
  if (info->interface_version != hostInterfaceVersion())
    throw PluginError(who + ": interface version " + std::to_string(info->interface_version) +
                      ", host expects " + std::to_string(hostInterfaceVersion()));
  if (str(info->abi_tag) != hostAbiTag())
    throw PluginError(who + ": ABI tag '" + str(info->abi_tag) + "', host '" + hostAbiTag() + "'");
  if (str(info->fingerprint) != hostFingerprint())
    throw PluginError(who + ": SDK fingerprint '" + str(info->fingerprint) + "', host expects '" +
                      hostFingerprint() + "' (built against other opspace headers or compiler)");
  const std::optional<PluginKind> k = kindFromText(str(info->kind));
  if (!k)
    throw PluginError(who + ": unknown kind '" + str(info->kind) +
                      "', expected strategy or potential");
  if (kind && *k != *kind)
    throw PluginError(who + ": expected a " + pluginKindName(*kind) + ", got a " +
                      pluginKindName(*k));
  if (r.name.empty()) throw PluginError(file + ": plugin with an empty name");
  if (r.name != nameFromFile(file)) throw PluginError(nameMismatch(r));
  r.kind = *k;
  r.version = str(info->version);
  r.description = str(info->description);
  r.requirements = splitRequirements(info->requirements);
  for (const std::string& q : r.requirements)
    if (!findRobotRequirement(q)) throw PluginError(who + ": " + unknownRequirement(q));
  return out;
}

/// The first entry of each name opspace_*.so across `dirs`, in search order (like PATH): what a
/// lookup by name opens (a directory or FIFO so named included, to be refused).
std::vector<std::string> candidates(const std::vector<std::string>& dirs) {
  std::vector<std::string> out, seen;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) continue;
    std::vector<std::string> here;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (!nameFromFile(e.path()).empty()) here.push_back(e.path().string());
    std::sort(here.begin(), here.end());
    for (const auto& f : here) {
      const std::string base = fs::path(f).filename().string();
      if (std::find(seen.begin(), seen.end(), base) != seen.end()) continue;
      seen.push_back(base);
      out.push_back(f);
    }
  }
  return out;
}

Loaded findLoaded(const std::vector<std::string>& dirs, const std::string& name_or_path,
                  const PluginKind* kind) {
  if (isPluginPath(name_or_path))
    return loadChecked(fs::absolute(name_or_path).lexically_normal().string(), kind);
  for (const auto& d : dirs) {
    std::error_code ec;
    const fs::path f = fs::path(d) / ("opspace_" + name_or_path + ".so");
    if (fs::exists(f, ec)) return loadChecked(f.string(), kind);  // first folder wins, like PATH
  }
  std::string where;
  for (const auto& d : dirs) where += (where.empty() ? "" : ", ") + d;
  throw PluginError("plugin '" + name_or_path + "' not found in: " + where);
}

ParamSchema loadSchema(const Loaded& l) {
  const std::string who = "plugin '" + l.record.name + "' (" + l.record.file + ")";
  if (!l.lib->has("opspace_plugin_schema")) throw PluginError(who + ": no opspace_plugin_schema");
  // A schema is plain data (strings, numbers); the copy returned does not depend on the library.
  try {
    return l.lib->get_alias<ParamSchema()>("opspace_plugin_schema")();
  } catch (const std::exception& e) {
    throw PluginError(who + ": schema failed: " + e.what());
  } catch (...) {
    throw PluginError(who + ": schema failed: unknown exception");
  }
}

template <class T>
PluginHandle<T> create(const std::vector<std::string>& dirs, const std::string& name_or_path,
                       PluginKind kind, const char* factory, const ParamSource* params,
                       const Model& model) {
  Loaded l = findLoaded(dirs, name_or_path, &kind);
  const std::string& name = l.record.name;
  checkRequirements(l.record, model);
  PluginHandle<T> h;
  h.library = l.lib;  // shared_ptr<void> keeps the typed deleter: dlclose when the last goes
  h.record = l.record;
  h.schema = loadSchema(l);
  h.params = params ? params->resolve(h.schema, name) : defaultParams(h.schema);
  if (!l.lib->has(factory))
    throw PluginError("plugin '" + name + "' (" + l.record.file + "): no " + factory);
  // Exceptions thrown by plugin code are rethrown as copies made here: the originals (their
  // vtables) live in the library, which may be unloaded while the exception propagates.
  try {
    h.object = l.lib->get_alias<std::unique_ptr<T>()>(factory)();
  } catch (const std::exception& e) {
    throw PluginError("plugin '" + name + "': create failed: " + e.what());
  }
  if (!h.object) throw PluginError("plugin '" + name + "': create returned nothing");
  try {
    h.object->configure(h.params, model);
  } catch (const ConfigError& e) {
    // A plugin's own check of its parameters: it cannot know the file, the params block can.
    const std::optional<std::string> where = params ? params->location() : std::nullopt;
    if (where) throw ConfigError(*where + ": plugin '" + name + "': " + e.what());
    throw ConfigError(e.what());
  } catch (const std::exception& e) {
    throw PluginError("plugin '" + name + "': configure failed: " + e.what());
  } catch (...) {
    throw PluginError("plugin '" + name + "': configure failed: unknown exception");
  }
  return h;
}

}  // namespace

bool isPluginPath(const std::string& s) {
  return s.find('/') != std::string::npos ||
         (s.size() >= 3 && s.compare(s.size() - 3, 3, ".so") == 0);
}

std::string resolvePluginName(const std::string& name_or_path, const std::string& dir) {
  if (!isPluginPath(name_or_path)) return name_or_path;
  return fs::absolute(fs::path(dir) / name_or_path).lexically_normal().string();
}

const char* pluginKindName(PluginKind kind) {
  return kind == PluginKind::kStrategy ? "strategy" : "potential";
}

PluginHost::PluginHost(std::vector<std::string> extra_dirs) {
  std::vector<std::string> all = std::move(extra_dirs);
  if (const char* env = std::getenv("OPSPACE_PLUGIN_PATH")) {
    const std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = std::min(s.find(':', start), s.size());
      if (end > start) all.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  all.push_back(ownPluginDir());
  all.push_back(programPluginDir());
  for (const auto& d : all) {
    if (d.empty()) continue;
    const std::string n = normalDir(d);
    if (std::find(dirs_.begin(), dirs_.end(), n) == dirs_.end()) dirs_.push_back(n);
  }
}

PluginIndex PluginHost::index() const {
  PluginIndex out;
  for (const auto& d : dirs_) {
    std::error_code ec;
    out.search_path.push_back({d, fs::is_directory(d, ec)});
  }
  for (const auto& f : candidates(dirs_)) {
    try {
      out.plugins.push_back(loadChecked(f, nullptr).record);
    } catch (const PluginError& e) {
      out.refused.push_back({f, e.what()});
    }
  }
  return out;
}

std::vector<PluginRecord> PluginHost::list(bool skip_bad) const {
  PluginIndex i = index();
  if (!skip_bad && !i.refused.empty()) throw PluginError(i.refused.front().reason);
  return std::move(i.plugins);
}

PluginRecord PluginHost::find(const std::string& name_or_path, PluginKind kind) const {
  return findLoaded(dirs_, name_or_path, &kind).record;
}

PluginRecord PluginHost::find(const std::string& name_or_path) const {
  return findLoaded(dirs_, name_or_path, nullptr).record;
}

ParamSchema PluginHost::schema(const PluginRecord& record) const {
  return loadSchema(loadChecked(record.file, &record.kind));
}

PluginHandle<Strategy> PluginHost::createStrategy(const std::string& name_or_path,
                                                  const ParamSource* params,
                                                  const Model& model) const {
  return create<Strategy>(dirs_, name_or_path, PluginKind::kStrategy, "opspace_create_strategy",
                          params, model);
}

PluginHandle<NullSpacePotential> PluginHost::createPotential(const std::string& name_or_path,
                                                             const ParamSource* params,
                                                             const Model& model) const {
  return create<NullSpacePotential>(dirs_, name_or_path, PluginKind::kPotential,
                                    "opspace_create_potential", params, model);
}

}  // namespace opspace
