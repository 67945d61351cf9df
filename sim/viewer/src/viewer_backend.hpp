// The viewer as its module (opspace_simbody_viewer.so, viewer.cpp) gives it to the program,
// which holds it behind Viewer (viewer_proxy.cpp): Viewer's members, one for one.
#pragma once

#include <string>
#include <vector>

#include "opspace/viewer/viewer.hpp"

namespace opspace::sim {

class ViewerBackend {
 public:
  virtual ~ViewerBackend() = default;
  virtual void observe(const ViewFrame& frame) = 0;
  virtual void draw(const ViewFrame& frame) = 0;
  virtual void setTrail(const std::vector<Vec3>& positions) = 0;
  virtual void finish(double hold_s) = 0;
  virtual void setScene(const std::string& title, const std::vector<Vec3>& desired_path) = 0;
  virtual void saveImage(const std::string& png_path) = 0;
};

/// The module's entry point: a new viewer (the caller owns it), or ViewerUnavailable.
using MakeViewerEntry = ViewerBackend* (*)(const RobotDescription&, const ViewerOptions&);
inline constexpr const char* kMakeViewerEntry = "opspace_make_viewer";

}  // namespace opspace::sim
