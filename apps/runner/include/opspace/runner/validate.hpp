// The checks made before anything runs: a scenario's plugins created through the host (their
// parameters validated against the schemas they declare), a bench's every run. `opspace run`,
// `opspace bench` and `opspace validate` all go through these, so they fail with one message.
#pragma once

#include <string>
#include <vector>

#include "opspace/config/scenario.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/plugin/host.hpp"

namespace opspace {

struct ScenarioPlugins {
  PluginHandle<Strategy> strategy;
  std::vector<PluginHandle<NullSpacePotential>> potentials;
};

/// The plugin search path of a scenario's run: `extra` first, then its plugin_dirs.
std::vector<std::string> scenarioPluginDirs(const Scenario& s,
                                            const std::vector<std::string>& extra = {});

/// Creates and configures the scenario's strategy and potentials for `model`. A plugin that
/// cannot be found or loaded throws PluginError, a bad parameter ConfigError; both messages start
/// with the config file, line and key of the plugin's block ("x.yaml:17: key 'strategy.name'").
ScenarioPlugins createScenarioPlugins(const Scenario& s, const PluginHost& host,
                                      const Model& model);

/// Everything `opspace run` checks before its first cycle, without simulating: the plugins are
/// created against the run's controller model (perturbedModel) as the run does.
void validateScenario(const Scenario& s, const std::vector<std::string>& extra_plugin_dirs = {});

enum class ConfigKind { kScenario, kBench };

/// A bench file has the top-level key `bench`; any other file is read as a scenario (`scenario`
/// or `base`), so that a file that is neither gets the message `opspace run` gives.
ConfigKind configKind(const YamlNode& root);

/// Loads and checks a scenario (loadScenario + validateScenario) or a bench file (loadBench).
/// Throws exactly what `opspace run` or `opspace bench` would throw for the file.
ConfigKind validateConfigFile(const std::string& path);

}  // namespace opspace
