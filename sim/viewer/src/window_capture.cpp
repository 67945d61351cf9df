#include "window_capture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace opspace::sim {

namespace {

// Xlib's default error handler ends the process: a window that went away (the visualizer
// closed) must be an exception instead. Errors are counted, and read after XSync.
int g_x_errors = 0;
int countError(Display*, XErrorEvent*) {
  ++g_x_errors;
  return 0;
}

/// The shift that brings `mask`'s lowest set bit to bit 0, and the mask's width in bits.
void maskShape(unsigned long mask, int& shift, int& bits) {
  shift = 0;
  bits = 0;
  if (mask == 0) return;
  while (!(mask & 1ul)) {
    mask >>= 1;
    ++shift;
  }
  while (mask & 1ul) {
    mask >>= 1;
    ++bits;
  }
}

std::uint8_t channel(unsigned long pixel, int shift, int bits) {
  if (bits <= 0) return 0;
  const unsigned long v = (pixel >> shift) & ((1ul << bits) - 1ul);
  return static_cast<std::uint8_t>(bits >= 8 ? v >> (bits - 8) : v * 255ul / ((1ul << bits) - 1ul));
}

/// The pixels of `img` into `out` (sized): bytes directly in the usual 32-bit BGRX layout (Xvfb
/// at depth 24), else through each pixel's masks.
void toRgb(XImage& img, RgbImage& out) {
  std::size_t k = 0;
  if (img.bits_per_pixel == 32 && img.byte_order == LSBFirst && img.red_mask == 0xff0000ul &&
      img.green_mask == 0xff00ul && img.blue_mask == 0xfful) {
    for (int y = 0; y < out.height; ++y) {
      const auto* row = reinterpret_cast<const std::uint8_t*>(img.data) +
                        static_cast<std::size_t>(y) * static_cast<std::size_t>(img.bytes_per_line);
      for (int x = 0; x < out.width; ++x, row += 4) {
        out.rgb[k++] = row[2];
        out.rgb[k++] = row[1];
        out.rgb[k++] = row[0];
      }
    }
    return;
  }
  int rs = 0, rb = 0, gs = 0, gb = 0, bs = 0, bb = 0;
  maskShape(img.red_mask, rs, rb);
  maskShape(img.green_mask, gs, gb);
  maskShape(img.blue_mask, bs, bb);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const unsigned long p = XGetPixel(&img, x, y);
      out.rgb[k++] = channel(p, rs, rb);
      out.rgb[k++] = channel(p, gs, gb);
      out.rgb[k++] = channel(p, bs, bb);
    }
}

}  // namespace

double RgbImage::standardDeviation() const {
  if (rgb.empty()) return 0.0;
  std::uint64_t sum = 0, sum2 = 0;  // exact: 255^2 * 3 * 8192^2 fits
  for (const std::uint8_t c : rgb) {
    sum += c;
    sum2 += static_cast<std::uint64_t>(c) * c;
  }
  const double n = static_cast<double>(rgb.size());
  const double mean = static_cast<double>(sum) / n;
  return std::sqrt(std::max(0.0, static_cast<double>(sum2) / n - mean * mean)) / 255.0;
}

bool RgbImage::operator==(const RgbImage& o) const {
  return width == o.width && height == o.height && rgb == o.rgb;
}

RgbImage RgbImage::scaled(int w, int h) const {
  RgbImage out;
  out.width = w;
  out.height = h;
  out.rgb.resize(static_cast<std::size_t>(3 * w * h));
  if (width <= 0 || height <= 0) return out;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto src = static_cast<std::size_t>(3 * ((y * height / h) * width + x * width / w));
      const auto dst = static_cast<std::size_t>(3 * (y * w + x));
      for (int c = 0; c < 3; ++c) out.rgb[dst + c] = rgb[src + c];
    }
  return out;
}

struct WindowCapture::Impl {
  Display* display = nullptr;

  /// Depth-first search below `w` (a window manager puts the window inside its frame).
  Window find(Window w, const std::string& title, int depth) {
    char* name = nullptr;
    if (XFetchName(display, w, &name) != 0 && name != nullptr) {
      const bool match = title == name;
      XFree(name);
      if (match) return w;
    }
    if (depth == 0) return 0;
    Window root = 0, parent = 0, *children = nullptr;
    unsigned int n = 0;
    if (XQueryTree(display, w, &root, &parent, &children, &n) == 0) return 0;
    Window found = 0;
    for (unsigned int i = n; i-- > 0 && found == 0;) found = find(children[i], title, depth - 1);
    if (children != nullptr) XFree(children);
    return found;
  }
};

WindowCapture::WindowCapture() : impl_(std::make_unique<Impl>()) {
  XSetErrorHandler(countError);
  impl_->display = XOpenDisplay(nullptr);
  if (impl_->display == nullptr) {
    const char* d = std::getenv("DISPLAY");
    throw std::runtime_error(std::string("cannot open the X display DISPLAY=") + (d ? d : ""));
  }
}

WindowCapture::~WindowCapture() {
  if (impl_->display != nullptr) XCloseDisplay(impl_->display);
}

unsigned long WindowCapture::findWindow(const std::string& title) {
  const int errors = g_x_errors;
  const Window w = impl_->find(DefaultRootWindow(impl_->display), title, 3);
  XSync(impl_->display, False);
  return g_x_errors == errors ? w : 0;  // a window destroyed during the search: look again
}

void WindowCapture::moveResize(unsigned long window, int w, int h) {
  XMoveResizeWindow(impl_->display, window, 0, 0, static_cast<unsigned>(w),
                    static_cast<unsigned>(h));
  XSync(impl_->display, False);  // the server has resized it (and told the visualizer)
}

RgbImage WindowCapture::grab(unsigned long window) {
  Display* d = impl_->display;
  const int errors = g_x_errors;
  XWindowAttributes a{};
  if (XGetWindowAttributes(d, window, &a) == 0 || a.width <= 0 || a.height <= 0)
    throw std::runtime_error("the visualizer's window has gone");
  XImage* img = XGetImage(d, window, 0, 0, static_cast<unsigned>(a.width),
                          static_cast<unsigned>(a.height), AllPlanes, ZPixmap);
  XSync(d, False);
  if (img == nullptr || g_x_errors != errors) {
    if (img != nullptr) XDestroyImage(img);
    throw std::runtime_error("cannot read the visualizer's window (XGetImage)");
  }
  RgbImage out;
  out.width = a.width;
  out.height = a.height;
  out.rgb.resize(static_cast<std::size_t>(3 * a.width * a.height));
  toRgb(*img, out);
  XDestroyImage(img);
  return out;
}

}  // namespace opspace::sim
