#include "error_exit.hpp"

#include <exception>

#include <spdlog/spdlog.h>

#include "opspace/math/error.hpp"
#include "opspace/process/children.hpp"

namespace opspace::cli {

int logCurrentError() {
  try {
    throw;
  } catch (const ConfigError& e) {
    spdlog::error("opspace: error: {}", e.what());
    return 2;
  } catch (const ChildProcessError& e) {
    spdlog::error("opspace: error: {}", e.what());
    return 2;
  } catch (const PluginError& e) {
    spdlog::error("opspace: plugin error: {}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("opspace: error: {}", e.what());
    return 1;
  }
}

}  // namespace opspace::cli
