// `opspace validate CONFIG`: checks a scenario or a bench file, and every plugin parameter in it,
// without running anything. The checks are those `run` and `bench` make before they start
// (opspace/runner/validate.hpp), so a bad file fails here with the message they would give.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "opspace/runner/validate.hpp"

namespace opspace::cli {

void registerValidateCommand(CLI::App& app) {
  auto config = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Check a scenario or bench file and its plugins' parameters, without running");
  cmd->add_option("config", *config, "Scenario or bench file (YAML)")->required();
  cmd->callback([config] {
    validateConfigFile(*config);
    std::printf("ok: %s\n", config->c_str());
  });
}

}  // namespace opspace::cli
