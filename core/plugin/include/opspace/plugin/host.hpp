// The plugin host: finds plugin libraries by name, checks their info record, and creates
// instances that keep their library loaded for as long as they live.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "opspace/plugin/plugin_info.hpp"
#include "opspace/plugin/potential.hpp"
#include "opspace/plugin/strategy.hpp"

namespace opspace {

/// A plugin library found on disk, its info record read and checked.
struct PluginRecord {
  PluginKind kind;
  std::string name, version, description;
  std::string file;  ///< Absolute path of the library.
  /// Names of opspace/plugin/requirements.hpp the robot must meet (checked before configure).
  std::vector<std::string> requirements;
};

/// An instance and the library it came from. Members are declared so that the object dies
/// before the library handle (reverse declaration order).
template <class T>
struct PluginHandle {
  std::shared_ptr<void> library;  ///< Keeps the shared library loaded.
  PluginRecord record;
  ParamSchema schema;
  Params params;
  std::unique_ptr<T> object;

  PluginHandle() = default;
  PluginHandle(PluginHandle&&) noexcept = default;
  PluginHandle& operator=(PluginHandle&& other) noexcept {
    object.reset();  // destroy ours before our library may go
    object = std::move(other.object);
    params = std::move(other.params);
    schema = std::move(other.schema);
    record = std::move(other.record);
    library = std::move(other.library);
    return *this;
  }
  ~PluginHandle() { object.reset(); }
  T* operator->() const { return object.get(); }
  T& operator*() const { return *object; }
};

/// A library file of the search path that the host refuses, and why (one line).
struct RefusedPlugin {
  std::string file, reason;
};

/// A folder of the search path, and whether it exists (is a folder).
struct SearchDir {
  std::string path;
  bool exists = false;
};

/// What the search path holds: its folders, the plugins found, and the library files refused.
/// One index for every caller (`opspace plugins` prints it as it is).
struct PluginIndex {
  std::vector<SearchDir> search_path;
  std::vector<PluginRecord> plugins;
  std::vector<RefusedPlugin> refused;
};

/// True when a config's plugin `name:` is a path (contains '/' or ends in .so), not a name.
bool isPluginPath(const std::string& name_or_path);

/// A config's plugin `name:` as the host should see it: a name unchanged, a path made absolute
/// against `dir` (the folder of the file that names it), lexically normalised.
std::string resolvePluginName(const std::string& name_or_path, const std::string& dir);

/// One rule for a plugin file, by name or by path: it is a regular ELF shared object named
/// opspace_<name>.so whose dynamic symbols hold the entry points of the registration line
/// (read from the file, before anything of it is loaded), and its info record declares <name>.
class PluginHost {
 public:
  /// Search folders, in order: `extra_dirs`, then OPSPACE_PLUGIN_PATH (':'-separated), then this
  /// copy's own plugin folder (the build's plugin folder for the build tree's libopspace_plugin,
  /// lib/opspace/plugins beside an installed one), then the running program's
  /// ../lib/opspace/plugins (from /proc/self/exe) when that folder exists. Never a folder fixed
  /// at configure time: an installed prefix may be moved.
  explicit PluginHost(std::vector<std::string> extra_dirs = {});

  const std::vector<std::string>& searchPath() const { return dirs_; }

  /// Every library file opspace_<name>.so of the search path, the first of each file name (like
  /// PATH), loaded and checked: the plugins, and the files refused with why.
  PluginIndex index() const;

  /// index().plugins; with !skip_bad, the first refusal throws its PluginError instead.
  std::vector<PluginRecord> list(bool skip_bad = false) const;

  /// Finds `name_or_path`: a path (isPluginPath) is loaded as it is; a name is looked up as
  /// opspace_<name>.so in the search path, the first folder holding it wins and no other file
  /// is opened. Throws PluginError naming the plugin and file: not found, not a regular file,
  /// not an ELF shared library, no plugin entry points, file name not opspace_<declared>.so,
  /// other interface version or ABI tag (both values named), wrong kind.
  PluginRecord find(const std::string& name_or_path, PluginKind kind) const;
  /// The same, whatever the plugin's kind.
  PluginRecord find(const std::string& name_or_path) const;

  /// The schema a plugin declares.
  ParamSchema schema(const PluginRecord& record) const;

  /// Loads, checks the plugin's requirements against `model` (a robot that does not meet one
  /// throws PluginError naming the plugin, the requirement, the robot and the entry at fault),
  /// resolves `params` (a scenario's params block, opspace/config/param_block.hpp, or nullptr for
  /// defaults) against the plugin's schema, creates and configures an instance. Errors name the
  /// plugin, file, key and value.
  PluginHandle<Strategy> createStrategy(const std::string& name_or_path, const ParamSource* params,
                                        const Model& model) const;
  PluginHandle<NullSpacePotential> createPotential(const std::string& name_or_path,
                                                   const ParamSource* params,
                                                   const Model& model) const;

 private:
  std::vector<std::string> dirs_;
};

const char* pluginKindName(PluginKind kind);

}  // namespace opspace
