// Viewer in the program: the Simbody viewer of the module opspace_simbody_viewer.so, loaded at
// the first Viewer, so that a run without one never loads Simbody for it.
#include <stdexcept>

#include "opspace/modules/module.hpp"
#include "opspace/viewer/viewer.hpp"
#include "viewer_backend.hpp"

namespace opspace::sim {

struct Viewer::Impl {
  std::unique_ptr<ViewerBackend> backend;
};

Viewer::Viewer(const RobotDescription& description, const ViewerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  MakeViewerEntry make = nullptr;
  try {
    make = reinterpret_cast<MakeViewerEntry>(moduleEntry("simbody_viewer", kMakeViewerEntry));
  } catch (const std::runtime_error& e) {
    throw ViewerUnavailable(e.what());
  }
  impl_->backend.reset(make(description, options));
}

Viewer::~Viewer() = default;

void Viewer::observe(const ViewFrame& frame) {
  impl_->backend->observe(frame);
}

void Viewer::draw(const ViewFrame& frame) {
  impl_->backend->draw(frame);
}

void Viewer::setTrail(const std::vector<Vec3>& positions) {
  impl_->backend->setTrail(positions);
}

void Viewer::finish(double hold_s) {
  impl_->backend->finish(hold_s);
}

void Viewer::setScene(const std::string& title, const std::vector<Vec3>& desired_path) {
  impl_->backend->setScene(title, desired_path);
}

void Viewer::saveImage(const std::string& png_path) {
  impl_->backend->saveImage(png_path);
}

}  // namespace opspace::sim
