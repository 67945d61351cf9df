// `opspace validate CONFIG`: checks a scenario, a bench or a sweep file, and every plugin parameter
// in it, without running anything. The checks are those `run`, `bench` and `sweep plan` make
// before they start (opspace/runner/validate.hpp, opspace/sweep/sweep_file.hpp), so a bad file
// fails here with the message they would give.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/runner/validate.hpp"
#include "opspace/sweep/sweep_file.hpp"

namespace opspace::cli {

void registerValidateCommand(CLI::App& app) {
  auto config = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Check a scenario, bench or sweep file and its plugins' parameters, without running");
  cmd->add_option("config", *config, "Scenario, bench or sweep file (YAML)")->required();
  cmd->callback([config] {
    // A sweep file names itself with `sweep:` (docs/sweeps.md); its loader checks every axis
    // value on every scenario x controller of its base bench.
    if (YamlNode::loadFile(*config).has("sweep"))
      (void)sweep::loadSweep(*config);
    else
      validateConfigFile(*config);
    std::printf("ok: %s\n", config->c_str());
  });
}

}  // namespace opspace::cli
