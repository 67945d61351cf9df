// A window's pixels, read from its X server in this process (Xlib's XGetImage): the viewer's
// pictures without a program started per picture. Xlib stays inside window_capture.cpp (its
// macros, Bool, Status and None, clash with Eigen and SimTK).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace opspace::sim {

/// 8-bit RGB pixels, row by row from the top.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 * width * height bytes.
  /// The standard deviation of all channel values, 0..1 (as ImageMagick's
  /// %[fx:standard_deviation]: a blank window is 0, a drawn scene about 0.2-0.3).
  double standardDeviation() const;
  /// The same size and pixels.
  bool operator==(const RgbImage& o) const;
  /// Scaled (nearest pixel) to w x h.
  RgbImage scaled(int w, int h) const;
};

/// A connection to the X server of $DISPLAY.
class WindowCapture {
 public:
  /// Throws std::runtime_error when no X server answers on $DISPLAY.
  WindowCapture();
  ~WindowCapture();
  WindowCapture(const WindowCapture&) = delete;
  WindowCapture& operator=(const WindowCapture&) = delete;

  /// The id of the top-level window named exactly `title`, or 0.
  unsigned long findWindow(const std::string& title);
  /// Moves the window to (0, 0) and resizes it to w x h, and waits until the server did.
  void moveResize(unsigned long window, int w, int h);
  /// The window's pixels as the X server holds them (its whole size). Throws on failure.
  RgbImage grab(unsigned long window);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace opspace::sim
