#include "opspace/runner/validate.hpp"

#include "opspace/config/param_block.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/runner/bench.hpp"

namespace opspace {

namespace {

template <class T, class Create>
PluginHandle<T> located(const PluginConfig& p, Create&& create) {
  try {
    return create();
  } catch (const PluginError& e) {
    if (p.location.empty()) throw;
    throw PluginError(p.location + ": " + e.what());
  } catch (const ConfigError& e) {
    // Parameter errors carry their own location; a plugin refusing its defaults does not.
    if (p.location.empty() || p.params) throw;
    throw ConfigError(p.location + ": " + e.what());
  }
}

}  // namespace

std::vector<std::string> scenarioPluginDirs(const Scenario& s,
                                            const std::vector<std::string>& extra) {
  std::vector<std::string> dirs = extra;
  dirs.insert(dirs.end(), s.plugin_dirs.begin(), s.plugin_dirs.end());
  return dirs;
}

ScenarioPlugins createScenarioPlugins(const Scenario& s, const PluginHost& host,
                                      const Model& model) {
  ScenarioPlugins out;
  const PluginConfig& st = s.strategy;
  out.strategy = located<Strategy>(st, [&] {
    const ParamBlockSource params(st.params ? &*st.params : nullptr);
    return host.createStrategy(st.name, &params, model);
  });
  for (const PluginConfig& p : s.potentials)
    out.potentials.push_back(located<NullSpacePotential>(p, [&] {
      const ParamBlockSource params(p.params ? &*p.params : nullptr);
      return host.createPotential(p.name, &params, model);
    }));
  return out;
}

void validateScenario(const Scenario& s, const std::vector<std::string>& extra_plugin_dirs) {
  const PluginHost host(scenarioPluginDirs(s, extra_plugin_dirs));
  const Model model(perturbedModel(s, s.seed));
  (void)createScenarioPlugins(s, host, model);
  if (!s.metrics.window_from.empty()) (void)loadWindowSibling(s);
}

ConfigKind configKind(const YamlNode& root) {
  return root.has("bench") ? ConfigKind::kBench : ConfigKind::kScenario;
}

ConfigKind validateConfigFile(const std::string& path) {
  const ConfigKind kind = configKind(YamlNode::loadFile(path));
  if (kind == ConfigKind::kBench) {
    (void)loadBench(path);  // validates every run
  } else {
    validateScenario(loadScenario(path));
  }
  return kind;
}

}  // namespace opspace
