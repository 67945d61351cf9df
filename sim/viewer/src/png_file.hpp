// Writes 8-bit RGB pixels as a PNG file (libpng), with no time or text chunks: the file depends
// on the pixels only.
#pragma once

#include <string>

#include "window_capture.hpp"

namespace opspace::sim {

/// zlib level: 1 (fastest) to 9. The scenes are mostly flat colours, where a low level costs
/// little size.
constexpr int kPngCompressionLevel = 2;

/// Writes `image` to `path`. Throws std::runtime_error on failure (the file may be partial).
void writePng(const std::string& path, const RgbImage& image);

}  // namespace opspace::sim
