#include "opspace/runner/progress.hpp"

#include <spdlog/spdlog.h>

namespace opspace {

void progressLine(const std::string& text) {
  if (const auto p = spdlog::get("progress")) p->info(text);
}

void endProgressLine() {
  if (const auto p = spdlog::get("progress"); p && p->should_log(spdlog::level::info))
    spdlog::info("");  // the default logger's line end
}

}  // namespace opspace
