// Progress lines on stderr, rewritten in place ("\r" before each, no line end), through the
// "progress" logger the CLI sets up (log_options.hpp) at level info: --quiet hides them; without
// that logger (a test, a library user) there are none.
#pragma once

#include <string>

namespace opspace {

/// Shows `text` in place of the last progress line.
void progressLine(const std::string& text);

/// Ends the progress line (a line break), if progress lines are shown.
void endProgressLine();

}  // namespace opspace
