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

class YamlNode;

/// A plugin library found on disk, its info record read and checked.
struct PluginRecord {
  PluginKind kind;
  std::string name, version, description;
  std::string file;  ///< Absolute path of the library.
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

class PluginHost {
 public:
  /// Search folders, in order: `extra_dirs`, then OPSPACE_PLUGIN_PATH (':'-separated), then this
  /// copy's own plugin folder (the build's plugin folder for the build tree's libopspace_core,
  /// lib/opspace/plugins beside an installed one), then the configured install prefix's
  /// lib/opspace/plugins.
  explicit PluginHost(std::vector<std::string> extra_dirs = {});

  const std::vector<std::string>& searchPath() const { return dirs_; }

  /// Every plugin in the search path (files named opspace_<name>.so). A library that fails its
  /// checks throws PluginError, unless skip_bad, when it is left out of the list.
  std::vector<PluginRecord> list(bool skip_bad = false) const;

  /// Finds `name_or_path`: a path (contains '/' or ends in .so) is loaded as it is; a name is
  /// looked up as opspace_<name>.so in the search path. Throws PluginError naming the plugin
  /// and file: not found, not a shared library, not a plugin (no info record), other interface
  /// version or ABI tag (both values named), wrong kind, duplicate name in two files.
  PluginRecord find(const std::string& name_or_path, PluginKind kind) const;

  /// The schema a plugin declares.
  ParamSchema schema(const PluginRecord& record) const;

  /// Loads, resolves `params` (a YAML map, or nullptr for defaults) against the plugin's schema,
  /// creates and configures an instance. Errors name the plugin, file, key and value.
  PluginHandle<Strategy> createStrategy(const std::string& name_or_path, const YamlNode* params,
                                        const Model& model) const;
  PluginHandle<NullSpacePotential> createPotential(const std::string& name_or_path,
                                                   const YamlNode* params,
                                                   const Model& model) const;

 private:
  std::vector<std::string> dirs_;
};

const char* pluginKindName(PluginKind kind);

}  // namespace opspace
