// A scenario from a parsed YAML node (the loader's steps, used by the benchmark and the sweep to
// build variants with their files' lines and keys in messages), and a scenario written as YAML.
#pragma once

#include <string>

#include "opspace/config/scenario.hpp"
#include "opspace/config/yaml_node.hpp"

namespace opspace {

/// A scenario from an already parsed node (as loadScenario reads a file); `dir` is the
/// folder that relative paths in it are resolved against.
Scenario parseScenario(const YamlNode& root, const std::string& dir);

/// Applies the keys of a scenario map over `s`, each top-level block whole (what `base:` does).
/// The benchmark applies its overrides and controller blocks with it, so that their errors carry
/// the bench file's lines and keys.
void applyScenarioKeys(const YamlNode& keys, const std::string& dir, Scenario& s);
/// The checks that need the merged scenario (1 to 1e6 control periods); messages name `root`'s
/// duration_s or control.rate_hz when it has them.
void checkMergedScenario(const Scenario& s, const YamlNode& root);

/// The resolved scenario whole as a YAML scenario file (no `base`): every key the table has, each
/// custom key by its own writer, every path absolute, every number in the shortest form that
/// reads back exactly. Parsing it gives a scenario with the same canonicalText and the same
/// paths, description and plugin params (the bench writes each run's config.yaml with it).
std::string writeScenarioYaml(const Scenario& scenario);

}  // namespace opspace
