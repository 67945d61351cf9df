#include "log_options.hpp"

#include <memory>

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace opspace::cli {

void setUpLogging() {
  // A sink each: a logger's formatter is its sinks' (stderr's sinks share one lock).
  auto logger = std::make_shared<spdlog::logger>("opspace",
                                                 std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("%v");
  logger->flush_on(spdlog::level::trace);  // each message at once, in order with the children's
  spdlog::set_default_logger(logger);
  auto progress = std::make_shared<spdlog::logger>(
      "progress", std::make_shared<spdlog::sinks::stderr_sink_mt>());
  progress->set_formatter(std::make_unique<spdlog::pattern_formatter>(
      "\r%v", spdlog::pattern_time_type::local, std::string()));
  progress->flush_on(spdlog::level::trace);
  spdlog::register_logger(progress);
  spdlog::set_level(spdlog::level::info);
}

CLI::Option* quietFlag(CLI::App& cmd, bool& quiet, const std::string& help) {
  return cmd
      .add_flag_callback(
          "-q,--quiet",
          [&quiet] {
            quiet = true;
            spdlog::set_level(spdlog::level::err);
          },
          help)
      ->trigger_on_parse();
}

void addLogLevelFlags(CLI::App& app) {
  if (app.get_option_no_throw("--verbose") == nullptr)
    app.add_flag_callback(
           "-v,--verbose", [] { spdlog::set_level(spdlog::level::debug); },
           "Log debug messages too (stderr)")
        ->trigger_on_parse();
  if (app.get_option_no_throw("--quiet") == nullptr)
    app.add_flag_callback(
           "-q,--quiet", [] { spdlog::set_level(spdlog::level::err); },
           "Log errors only (stderr); results still go to stdout")
        ->trigger_on_parse();
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) addLogLevelFlags(*sub);
}

}  // namespace opspace::cli
