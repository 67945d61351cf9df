// Every input file (scenario, base, bench, robot description) is read through readInputFile: at
// most kMaxInputBytes, without blocking on a FIFO or device for longer than kInputTimeout_s, and
// "-" is standard input. Errors are one line naming the file and the limit.
#pragma once

#include <cstddef>
#include <string>

namespace opspace {

/// 16 MiB: far beyond any real config (the largest shipped file is a few kB); a larger input
/// (/dev/zero, a 3 GiB sparse file) is refused after reading at most this plus one byte.
constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;
/// A FIFO, device or standard input that delivers no end of input in this time is refused
/// instead of waited on forever (a FIFO nobody writes).
constexpr double kInputTimeout_s = 5.0;
/// The path that names standard input.
constexpr const char* kStdinPath = "-";
/// How standard input is named in messages.
constexpr const char* kStdinName = "<stdin>";

/// The whole text of `path` ("-": standard input, read once and kept, so that a second read in
/// the same process sees the same text). Throws ConfigError "<file>: ..." for a missing file, a
/// directory, a read error, more than kMaxInputBytes, or no end of input within kInputTimeout_s.
std::string readInputFile(const std::string& path);

/// `path` as messages name it: kStdinName for "-", else the path itself.
std::string inputName(const std::string& path);

}  // namespace opspace
