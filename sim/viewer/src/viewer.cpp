// The viewer: the PUMA drawn with Simbody decorations on a kinematic copy of the plant's
// multibody system, shown by Simbody's Visualizer (simbody-visualizer).
//
// Sizes are derived from the DH lengths of the description: s = the largest |a| or |d|. Each
// link i (frame {i}) carries its joint housing (a cylinder about z_i at the origin of {i}), the
// offset d_i along z_i as a cylinder, the length a_i to the next joint along x_i as a box, and
// the joint axis as a line; the wrist joints (those whose frame origin is the wrist centre)
// are drawn thinner and translucent so that the wrist-centre sphere shows through.
#include "opspace/viewer/viewer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <spdlog/spdlog.h>
#include <Eigen/Geometry>

#include "opspace/process/children.hpp"
#include "png_file.hpp"
#include "puma_system.hpp"
#include "viewer_backend.hpp"
#include "window_capture.hpp"

namespace opspace::sim {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kFieldOfView = 0.75;  // rad, vertical

SimTK::Vec3 toSim(const Vec3& v) {
  return SimTK::Vec3(v.x(), v.y(), v.z());
}
Vec3 toEigen(const SimTK::Vec3& v) {
  return Vec3(v[0], v[1], v[2]);
}

SimTK::Transform toSim(const Iso3& x) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = x.linear()(r, c);
  return SimTK::Transform(SimTK::Rotation(m, true), toSim(Vec3(x.translation())));
}

const SimTK::Vec3 kLinkColor(0.88, 0.86, 0.80);     // cream, like the PUMA's covers
const SimTK::Vec3 kHousingColor(0.30, 0.31, 0.36);  // dark grey joint housings
const SimTK::Vec3 kBaseColor(0.55, 0.56, 0.60);
const SimTK::Vec3 kAxisColor(0.95, 0.80, 0.10);      // joint axes
const SimTK::Vec3 kWristColor(0.85, 0.10, 0.10);     // the wrist centre
const SimTK::Vec3 kDesiredColor(0.85, 0.15, 0.85);   // magenta: desired frame and path
const SimTK::Vec3 kTrailColor(1.00, 0.55, 0.05);     // orange: the path so far
const SimTK::Vec3 kStrategyArrow(0.90, 0.05, 0.05);  // red: a singularity the strategy handles
const SimTK::Vec3 kHostArrow(1.00, 0.60, 0.00);      // orange-yellow: host detector only

/// A cylinder from p0 to p1 (body frame).
SimTK::DecorativeCylinder cylinder(const SimTK::Vec3& p0, const SimTK::Vec3& p1, double radius) {
  const SimTK::Vec3 d = p1 - p0;
  SimTK::DecorativeCylinder c(radius, 0.5 * d.norm());
  c.setTransform(
      SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(d), SimTK::YAxis), 0.5 * (p0 + p1)));
  c.setResolution(3.0);
  return c;
}

/// A unit cone along +y (base radius 1 at y = 0, apex at y = 1), for arrow heads: the
/// visualizer draws meshes but not DecorativeArrow or DecorativeCone.
SimTK::PolygonalMesh unitCone() {
  SimTK::PolygonalMesh mesh;
  const int n = 20;
  const int apex = mesh.addVertex(SimTK::Vec3(0, 1, 0));
  const int centre = mesh.addVertex(SimTK::Vec3(0, 0, 0));
  std::vector<int> rim;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    rim.push_back(mesh.addVertex(SimTK::Vec3(std::cos(a), 0, -std::sin(a))));
  }
  for (int i = 0; i < n; ++i) {
    const int a = rim[static_cast<std::size_t>(i)], b = rim[static_cast<std::size_t>((i + 1) % n)];
    SimTK::Array_<int> side;
    side.push_back(a);
    side.push_back(b);
    side.push_back(apex);
    mesh.addFace(side);
    SimTK::Array_<int> base;
    base.push_back(b);
    base.push_back(a);
    base.push_back(centre);
    mesh.addFace(base);
  }
  return mesh;
}

std::string singularityText(unsigned flags) {
  std::string s;
  if (flags & kHeadLock) s += "head ";
  if (flags & kElbowLock) s += "elbow ";
  if (flags & kWristLock) s += "wrist ";
  if (s.empty()) return "none";
  s.pop_back();
  return s;
}

std::string titleSafe(const std::string& s) {  // the window title is matched as a regex
  std::string o;
  for (char c : s)
    o += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return o;
}

struct Sizes {
  double s = 0.4;      // the largest DH length
  double reach = 1.0;  // sum of the DH lengths
  double trunk_r = 0, trunk_bottom = 0, link_w = 0, hand_len = 0, frame_len = 0, arrow_len = 0;
  std::array<double, kDof> housing_r{};
  std::array<bool, kDof> wrist{};
  double floor_z = 0;
};

Sizes sizesOf(const RobotDescription& d) {
  Sizes z;
  z.s = 0.0;
  z.reach = 0.0;
  for (const auto& j : d.joints) {
    const double len = j.origin ? j.origin->translation().norm() : 0.0;  // a generic joint
    z.s = std::max({z.s, std::abs(j.a_m), std::abs(j.d_m), len});
    z.reach += std::abs(j.a_m) + std::abs(j.d_m) + len;
  }
  if (!(z.s > 1e-6)) z.s = 0.4;  // a description without lengths: anything visible
  if (!(z.reach > 1e-6)) z.reach = z.s;
  // Wrist joints: 4, and each later one that adds no length (its frame origin stays at {4}'s).
  bool at_centre = true;
  for (int i = 0; i < kDof; ++i) {
    const auto& j = d.joints[static_cast<std::size_t>(i)];
    if (i > 3) at_centre = at_centre && j.placementAtZero().translation().norm() < 1e-9;
    z.wrist[static_cast<std::size_t>(i)] = i >= 3 && at_centre;
  }
  const double wrist_r[] = {0.085, 0.075, 0.06};
  for (int i = 0; i < kDof; ++i)
    z.housing_r[static_cast<std::size_t>(i)] =
        z.s * (z.wrist[static_cast<std::size_t>(i)] ? wrist_r[std::min(i - 3, 2)] : 0.14);
  z.trunk_r = 0.16 * z.s;
  z.trunk_bottom = -0.6 * z.s;
  z.link_w = 0.09 * z.s;
  z.hand_len = 0.22 * z.s;
  z.frame_len = 0.4 * z.s;
  z.arrow_len = 0.6 * z.s;
  z.floor_z = d.visual.pedestal_height_m > 0.0 ? -d.visual.pedestal_height_m : -z.reach;
  return z;
}

/// What the decoration generator draws for the current frame.
struct Overlay {
  ViewFrame frame;
  bool have_frame = false;
  std::vector<Vec3> trail;
  std::string title;
  std::vector<Vec3> desired_path;
  int padding = 0;  // blank screen-text lines that make a scene outgrow the pipe (saveImage)
};

class OverlayGenerator : public SimTK::DecorationGenerator {
 public:
  OverlayGenerator(const Overlay* overlay, const PumaSystem* ps, const Sizes& sizes)
      : o_(overlay), ps_(ps), z_(sizes), cone_(unitCone()) {}

  void generateDecorations(const SimTK::State& state,
                           SimTK::Array_<SimTK::DecorativeGeometry>& geometry) override {
    const Overlay& o = *o_;
    // Actual control point: origin of {4} (the wrist centre), orientation of {6}; RGB axes.
    const SimTK::Vec3 p = ps_->links[3].getBodyOriginLocation(state);
    const SimTK::Rotation& r6 = ps_->links[5].getBodyRotation(state);
    const SimTK::Vec3 rgb[3] = {SimTK::Vec3(0.9, 0.1, 0.1), SimTK::Vec3(0.1, 0.75, 0.1),
                                SimTK::Vec3(0.1, 0.2, 0.95)};
    for (int a = 0; a < 3; ++a)
      geometry.push_back(SimTK::DecorativeLine(p, p + z_.frame_len * SimTK::Vec3(r6.col(a)))
                             .setColor(rgb[a])
                             .setLineThickness(4));
    if (o.have_frame) {
      const ViewFrame& f = o.frame;
      // Desired control point: magenta axes (x longest), a small sphere at its origin.
      const SimTK::Transform xd = toSim(f.desired);
      for (int a = 0; a < 3; ++a)
        geometry.push_back(
            SimTK::DecorativeLine(
                xd.p(), xd.p() + (a == 0 ? 1.3 : 1.0) * z_.frame_len * SimTK::Vec3(xd.R().col(a)))
                .setColor(kDesiredColor)
                .setLineThickness(2));
      geometry.push_back(SimTK::DecorativeSphere(0.03 * z_.s)
                             .setTransform(SimTK::Transform(xd.p()))
                             .setColor(kDesiredColor)
                             .setOpacity(0.6));
      // Degenerate directions of the active singularities, as arrows at the wrist centre.
      struct Dir {
        unsigned flag;
        const Vec3* dir;
        const char* name;
      };
      const Dir dirs[] = {{kHeadLock, &f.directions.head_dir, "head"},
                          {kElbowLock, &f.directions.elbow_dir, "elbow"},
                          {kWristLock, &f.directions.wrist_dir, "wrist (rotation axis)"}};
      for (const Dir& d : dirs) {
        if (!((f.strategy_active | f.host_active) & d.flag)) continue;
        const Vec3 u = d.dir->normalized();
        if (!u.allFinite()) continue;
        const SimTK::Vec3 colour = (f.strategy_active & d.flag) ? kStrategyArrow : kHostArrow;
        arrow(geometry, p, p + z_.arrow_len * toSim(u), colour);
        geometry.push_back(SimTK::DecorativeText(d.name)
                               .setTransform(SimTK::Transform(p + 1.08 * z_.arrow_len * toSim(u)))
                               .setScale(0.07 * z_.s)
                               .setColor(colour));
      }
      // Screen text: what, when, the mode and the singularities.
      char line[256];
      std::snprintf(line, sizeof line, "%s   t = %.3f s", o.title.c_str(), f.t);
      geometry.push_back(SimTK::DecorativeText(line).setIsScreenText(true));
      std::snprintf(line, sizeof line, "mode: %s", f.mode.empty() ? "-" : f.mode.c_str());
      geometry.push_back(SimTK::DecorativeText(line).setIsScreenText(true));
      std::snprintf(line, sizeof line, "singular (strategy): %s   host detector: %s",
                    singularityText(f.strategy_active).c_str(),
                    singularityText(f.host_active).c_str());
      geometry.push_back(SimTK::DecorativeText(line).setIsScreenText(true));
      geometry.push_back(
          SimTK::DecorativeText("magenta: desired frame and path; orange: path so far")
              .setIsScreenText(true));
      geometry.push_back(
          SimTK::DecorativeText("RGB: actual frame (x y z); arrows: degenerate directions")
              .setIsScreenText(true));
    }
    // The desired path and the path so far.
    for (std::size_t i = 1; i < o.desired_path.size(); ++i)
      geometry.push_back(
          SimTK::DecorativeLine(toSim(o.desired_path[i - 1]), toSim(o.desired_path[i]))
              .setColor(kDesiredColor)
              .setLineThickness(2));
    for (std::size_t i = 1; i < o.trail.size(); ++i)
      geometry.push_back(SimTK::DecorativeLine(toSim(o.trail[i - 1]), toSim(o.trail[i]))
                             .setColor(kTrailColor)
                             .setLineThickness(2));
    for (int i = 0; i < o.padding; ++i)  // below the window's last line: nothing shows
      geometry.push_back(SimTK::DecorativeText(" ").setIsScreenText(true));
  }

 private:
  void arrow(SimTK::Array_<SimTK::DecorativeGeometry>& g, const SimTK::Vec3& a,
             const SimTK::Vec3& b, const SimTK::Vec3& colour) const {
    const double tip = 0.25 * (b - a).norm();
    const SimTK::UnitVec3 u(b - a);
    const SimTK::Vec3 base = b - tip * SimTK::Vec3(u);
    g.push_back(cylinder(a, base, 0.012 * z_.s * 1.5).setColor(colour));
    SimTK::DecorativeMesh head(cone_);
    head.setTransform(SimTK::Transform(SimTK::Rotation(u, SimTK::YAxis), base));
    head.setScaleFactors(SimTK::Vec3(0.05 * z_.s, tip, 0.05 * z_.s));
    head.setColor(colour);
    g.push_back(head);
  }

  const Overlay* o_;
  const PumaSystem* ps_;
  Sizes z_;
  SimTK::PolygonalMesh cone_;
};

/// The folder of the running program.
std::string selfDir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string p(buf, static_cast<std::size_t>(n));
  return p.substr(0, p.rfind('/'));
}

bool fileExists(const std::string& p) {
  return ::access(p.c_str(), X_OK) == 0;
}

/// The newest child process of this one whose command name starts like `program`, or -1.
pid_t childRunning(const std::string& program) {
  const std::string comm_prefix = program.substr(0, 15);  // the kernel keeps 15 characters
  pid_t found = -1;
  DIR* dir = ::opendir("/proc");
  if (dir == nullptr) return -1;
  while (const dirent* e = ::readdir(dir)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream in(std::string("/proc/") + e->d_name + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto open = stat.find('('), close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    const std::string comm = stat.substr(open + 1, close - open - 1);
    std::istringstream rest(stat.substr(close + 1));
    std::string state;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid == ::getpid() && comm_prefix.compare(0, comm.size(), comm) == 0 && pid > found)
      found = pid;
  }
  ::closedir(dir);
  return found;
}

}  // namespace

/// Viewer's implementation, which the program reaches through the module's entry point (below).
class SimbodyViewer final : public ViewerBackend {
 public:
  SimbodyViewer(const RobotDescription& description, const ViewerOptions& options);
  ~SimbodyViewer() override;
  void observe(const ViewFrame& frame) override;
  void draw(const ViewFrame& frame) override;
  void setTrail(const std::vector<Vec3>& positions) override;
  void finish(double hold_s) override;
  void setScene(const std::string& title, const std::vector<Vec3>& desired_path) override;
  void saveImage(const std::string& png_path) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct SimbodyViewer::Impl {
  RobotDescription description;
  ViewerOptions options;
  Sizes sizes;
  std::unique_ptr<PumaSystem> ps;
  SimTK::State state;
  Overlay overlay;  // read by the generator, which the Visualizer owns: declared before it
  std::unique_ptr<SimTK::Visualizer> viz;
  std::string window_title;
  bool alive = true;
  std::unique_ptr<WindowCapture> capture;  // pictures: the X server's copy of the window
  unsigned long window = 0;                // the window's id, once found
  RgbImage shown;                          // what the window showed at the last picture
  bool camera_placed = false;
  bool camera_moved = false;  // since the last picture
  pid_t gui_pid = -1;         // the simbody-visualizer process (a child of this one)
  // Pacing of observe().
  bool started = false;
  Clock::time_point wall0;
  double t0 = 0.0, next_t = 0.0;
  void (*old_sigpipe)(int) = SIG_DFL;

  void setQ(const Vec6& q) {
    for (int i = 0; i < kDof; ++i) ps->links[static_cast<std::size_t>(i)].setOneQ(state, 0, q[i]);
    ps->system.realize(state, SimTK::Stage::Position);
  }

  /// Waits up to timeout_s for the visualizer process to end (then ends it), and reaps it.
  void reapGui(double timeout_s) {
    if (gui_pid <= 0) return;
    waitChildFor(gui_pid, std::chrono::milliseconds(static_cast<long>(1e3 * timeout_s)), SIGTERM);
    gui_pid = -1;
  }

  void lost(const char* what) {
    if (!alive) return;
    alive = false;
    spdlog::warn("opspace: visualizer: stopped drawing ({}); the run goes on", what);
  }

  /// A three-quarter view from the front right that frames the arm at this state (the base,
  /// each frame origin, the hand) and the desired path. Set once, at the first frame, so that
  /// every frame of a run (and every snapshot of a scenario) has the same view.
  void placeCamera() {
    Eigen::AlignedBox3d box;
    box.extend(Vec3(0, 0, sizes.trunk_bottom));
    for (const auto& l : ps->links) box.extend(toEigen(l.getBodyOriginLocation(state)));
    box.extend(toEigen(ps->links[5].getBodyTransform(state) * SimTK::Vec3(0, 0, sizes.hand_len)));
    for (const Vec3& p : overlay.desired_path) box.extend(p);
    const Vec3 target = box.center();
    const double radius = std::max(0.5 * box.diagonal().norm(), 0.5 * sizes.s);
    const Vec3 eye =
        target + 1.15 * radius / std::tan(0.5 * kFieldOfView) * Vec3(1.05, -0.95, 0.5).normalized();
    const Vec3 zc = (eye - target).normalized();
    const Vec3 xc = Vec3::UnitZ().cross(zc).normalized();
    const Vec3 yc = zc.cross(xc);
    SimTK::Mat33 m;
    for (int r = 0; r < 3; ++r) {
      m(r, 0) = xc[r];
      m(r, 1) = yc[r];
      m(r, 2) = zc[r];
    }
    viz->setCameraTransform(SimTK::Transform(SimTK::Rotation(m, true), toSim(eye)));
    camera_placed = true;
    camera_moved = true;
  }

  void drawNow(const ViewFrame& f) {
    if (!alive) return;
    try {
      setQ(f.q);
      if (!camera_placed) placeCamera();
      overlay.frame = f;
      overlay.have_frame = true;
      overlay.trail.push_back(toEigen(ps->links[3].getBodyOriginLocation(state)));
      viz->drawFrameNow(state);
    } catch (const std::exception& e) {
      lost(e.what());
    }
  }

  void addBodyGeometry();
  void sendAndWaitDrawn();
  unsigned long pictureWindow();
  RgbImage drawnPicture();
};

void SimbodyViewer::Impl::addBodyGeometry() {
  const Sizes& z = sizes;
  SimTK::Visualizer& v = *viz;
  const SimTK::MobilizedBodyIndex ground = ps->matter.Ground().getMobilizedBodyIndex();
  // Pedestal from the floor to the trunk of link 1, and a base plate.
  if (z.floor_z < z.trunk_bottom - 1e-3) {
    v.addDecoration(
        ground, SimTK::Transform(),
        cylinder(SimTK::Vec3(0, 0, z.floor_z), SimTK::Vec3(0, 0, z.trunk_bottom), 1.1 * z.trunk_r)
            .setColor(kBaseColor));
    v.addDecoration(ground, SimTK::Transform(SimTK::Vec3(0, 0, z.floor_z + 0.02 * z.s)),
                    SimTK::DecorativeBrick(SimTK::Vec3(0.45 * z.s, 0.45 * z.s, 0.02 * z.s))
                        .setColor(kHousingColor));
  }
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const SimTK::MobilizedBodyIndex b = ps->links[k].getMobilizedBodyIndex();
    const JointDescription& j = description.joints[k];
    const double r = z.housing_r[k];
    const bool wrist = z.wrist[k];
    const double w = wrist ? z.housing_r[3] : z.link_w;
    if (i == 0)  // the trunk turning with joint 1
      v.addDecoration(
          b, SimTK::Transform(),
          cylinder(SimTK::Vec3(0, 0, z.trunk_bottom), SimTK::Vec3(0, 0, 0.5 * z.trunk_r), z.trunk_r)
              .setColor(kBaseColor));
    // Offset d_i along z_i (from the joint's frame on the parent to the origin of {i}).
    if (std::abs(j.d_m) > 1e-9)
      v.addDecoration(
          b, SimTK::Transform(),
          cylinder(SimTK::Vec3(0, 0, -j.d_m), SimTK::Vec3(0, 0, 0), w).setColor(kLinkColor));
    // A generic next joint: the segment from the origin of {i} to the next joint's frame.
    if (i + 1 < kDof && description.joints[k + 1].origin) {
      const Vec3 p = description.joints[k + 1].origin->translation();
      if (p.norm() > 1e-9)
        v.addDecoration(
            b, SimTK::Transform(),
            cylinder(SimTK::Vec3(0), SimTK::Vec3(p.x(), p.y(), p.z()), w).setColor(kLinkColor));
    }
    // Length a_i along x_i to the next joint.
    if (i + 1 < kDof) {
      const double a = description.joints[k + 1].a_m;
      if (std::abs(a) > 1e-9)
        v.addDecoration(
            b, SimTK::Transform(SimTK::Vec3(0.5 * a, 0, 0)),
            SimTK::DecorativeBrick(SimTK::Vec3(0.5 * std::abs(a) + 0.5 * w, 1.25 * w, 0.8 * w))
                .setColor(kLinkColor));
    }
    // The joint housing about z_i and the joint axis.
    v.addDecoration(b, SimTK::Transform(),
                    cylinder(SimTK::Vec3(0, 0, -r), SimTK::Vec3(0, 0, r), r)
                        .setColor(kHousingColor)
                        .setOpacity(wrist ? 0.45 : 1.0));
    v.addDecoration(b, SimTK::Transform(),
                    SimTK::DecorativeLine(SimTK::Vec3(0, 0, -1.9 * r), SimTK::Vec3(0, 0, 1.9 * r))
                        .setColor(kAxisColor)
                        .setLineThickness(3));
  }
  // The wrist centre (origin of {4}).
  v.addDecoration(ps->links[3].getMobilizedBodyIndex(), SimTK::Transform(),
                  SimTK::DecorativeSphere(0.045 * z.s).setColor(kWristColor));
  // The hand on {6}: flange disc and a stub along z_6.
  const SimTK::MobilizedBodyIndex b6 = ps->links[5].getMobilizedBodyIndex();
  v.addDecoration(b6, SimTK::Transform(),
                  cylinder(SimTK::Vec3(0, 0, 0.5 * z.hand_len),
                           SimTK::Vec3(0, 0, 0.58 * z.hand_len), 0.07 * z.s)
                      .setColor(kHousingColor));
  v.addDecoration(b6, SimTK::Transform(SimTK::Vec3(0, 0, 0.79 * z.hand_len)),
                  SimTK::DecorativeBrick(SimTK::Vec3(0.05 * z.s, 0.025 * z.s, 0.21 * z.hand_len))
                      .setColor(kLinkColor));
}

SimbodyViewer::SimbodyViewer(const RobotDescription& description, const ViewerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  const std::string problem = displayProblem();
  if (!problem.empty()) throw ViewerUnavailable(problem);
  // The program: Debian's SimTKsimbody was built without NDEBUG, so it looks for
  // "simbody-visualizer_d", first in this program's folder, where the build (and the install)
  // links that name to the real program. Elsewhere, name the real program explicitly.
  const std::string real = visualizerProgram();
  const std::string self = selfDir();
  SimTK::Array_<SimTK::String> search;
  if (!real.empty()) search.push_back(real.substr(0, real.rfind('/') + 1));
  const char* env_name = std::getenv("SIMBODY_VISUALIZER_NAME");
  if (env_name == nullptr && !fileExists(self + "/simbody-visualizer_d")) {
    if (real.empty() || !fileExists(real))
      throw ViewerUnavailable("simbody-visualizer not found (install libsimbody3.7)");
    ::setenv("SIMBODY_VISUALIZER_NAME", real.substr(real.rfind('/') + 1).c_str(), 1);
  }

  d.description = description;
  d.description.reflected_motor_inertia = false;  // kinematics only: no rotor bodies
  d.options = options;
  d.sizes = sizesOf(description);
  d.ps = buildPumaSystem(d.description, PlantOptions{});
  d.ps->matter.setShowDefaultGeometry(false);
  d.ps->system.setUpDirection(SimTK::ZAxis);
  d.state = d.ps->system.realizeTopology();
  d.ps->system.realizeModel(d.state);
  d.overlay.title = options.title;
  d.overlay.desired_path = options.desired_path;
  static int counter = 0;
  d.window_title = "opspace " + titleSafe(options.title) + " #" + std::to_string(::getpid()) + "-" +
                   std::to_string(++counter);

  d.old_sigpipe = std::signal(SIGPIPE, SIG_IGN);  // a closed window must not kill the run
  const pid_t parent = ::getpid();
  try {
    d.viz = std::make_unique<SimTK::Visualizer>(d.ps->system, search);
  } catch (const std::exception& e) {
    // Simbody forks and execs the GUI; if every exec fails the child throws here: end it.
    if (::getpid() != parent) ::_exit(127);
    std::signal(SIGPIPE, d.old_sigpipe);
    std::string what = e.what();
    if (what == "std::exception")  // the handshake read end-of-file: the program ended
      what = env_name != nullptr
                 ? std::string("no program named SIMBODY_VISUALIZER_NAME=") + env_name + " ran"
                 : "it closed at start-up (can it open DISPLAY=" +
                       std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") + "?)";
    for (char& c : what)
      if (c == '\n') c = ' ';
    throw ViewerUnavailable("simbody-visualizer did not start: " + what);
  }
  d.gui_pid = childRunning(real.substr(real.rfind('/') + 1));
  SimTK::Visualizer& v = *d.viz;
  v.setShutdownWhenDestructed(true);
  v.setWindowTitle(d.window_title);
  v.setSystemUpDirection(SimTK::ZAxis);
  v.setGroundHeight(d.sizes.floor_z);
  v.setShowFrameRate(false);
  v.setShowSimTime(false);
  v.setShowFrameNumber(false);
  v.setDesiredFrameRate(std::max(1.0, options.frames_per_s));
  v.setCameraFieldOfView(kFieldOfView);
  d.addBodyGeometry();
  v.addDecorationGenerator(new OverlayGenerator(&d.overlay, d.ps.get(), d.sizes));
}

SimbodyViewer::~SimbodyViewer() {
  if (impl_->viz) {
    try {
      impl_->viz.reset();  // asks the program to shut down
    } catch (...) {
    }
  }
  // Reaped before anything (an Xvfb of ours) goes away under it. Ended at once: Debian's
  // simbody-visualizer does not end on its own when the Visualizer goes (still there 5 s later),
  // and every picture is taken by then; waiting 0.5 s for it cost each bench 0.5 s at its end.
  impl_->reapGui(0.0);
  std::signal(SIGPIPE, impl_->old_sigpipe);
}

void SimbodyViewer::observe(const ViewFrame& frame) {
  Impl& d = *impl_;
  if (!d.alive) return;
  if (!d.started) {
    d.started = true;
    d.wall0 = Clock::now();
    d.t0 = frame.t;
    d.next_t = frame.t;
  }
  if (frame.t < d.next_t) return;
  const double rate = d.options.rate > 0.0 ? d.options.rate : 1.0;
  d.next_t = frame.t + rate / std::max(1.0, d.options.frames_per_s);
  std::this_thread::sleep_until(d.wall0 +
                                std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>((frame.t - d.t0) / rate)));
  d.drawNow(frame);
}

void SimbodyViewer::draw(const ViewFrame& frame) {
  impl_->drawNow(frame);
}

void SimbodyViewer::setTrail(const std::vector<Vec3>& positions) {
  impl_->overlay.trail = positions;
  if (!positions.empty()) impl_->overlay.trail.pop_back();  // drawNow appends the frame's own
}

void SimbodyViewer::finish(double hold_s) {
  Impl& d = *impl_;
  if (!d.alive || !d.overlay.have_frame) return;
  const ViewFrame last = d.overlay.frame;
  if (!d.overlay.trail.empty()) d.overlay.trail.pop_back();
  d.drawNow(last);
  std::this_thread::sleep_for(std::chrono::duration<double>(hold_s));
}

void SimbodyViewer::setScene(const std::string& title, const std::vector<Vec3>& desired_path) {
  Impl& d = *impl_;
  d.overlay = Overlay{};
  d.overlay.title = title;
  d.overlay.desired_path = desired_path;
  d.camera_placed = false;  // framed again at the scene's first frame
  d.started = false;
}

namespace {

constexpr double kMinSpread = 0.05;       // pixel standard deviation: blank 0.017, drawn 0.2-0.3
constexpr double kPictureTimeout = 60.0;  // s, for a picture on a loaded machine
constexpr double kChangeWait = 1.0;       // s without a change before the sure way (below)

/// Blank screen-text lines that make one scene larger than the pipe to the visualizer holds
/// (pipe(7): 16 pages by default). One " " line is 56 bytes on the pipe (the AddText command:
/// 1 + 12 floats + 3 shorts + 1 character), drawn below the window's last line.
int paddingLines() {
  const long page = ::sysconf(_SC_PAGESIZE);
  const long capacity = 16 * (page > 0 ? page : 4096);
  return static_cast<int>(capacity / 56 + 64);
}

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

/// The sure way to have the overlay's frame on the window, without a clock: the visualizer reads
/// a scene whole, then waits until the one it shows has been drawn before it takes the next
/// (simbody-visualizer's listener: sceneHasBeenDrawn); a scene larger than the pipe cannot be
/// sent while it waits. So when the k-th copy of one scene has been sent, copy k-2 has been
/// drawn and every draw before it swapped onto the window: with 5 copies, copy 2 (or a later
/// one, the same pixels) is on the window, drawn after any resize the first one missed.
void SimbodyViewer::Impl::sendAndWaitDrawn() {
  constexpr int kCopies = 5;
  overlay.padding = paddingLines();
  try {
    for (int i = 0; i < kCopies; ++i) viz->drawFrameNow(state);
  } catch (const std::exception& e) {
    overlay.padding = 0;
    lost(e.what());
    throw std::runtime_error(std::string("the visualizer stopped: ") + e.what());
  }
  overlay.padding = 0;
}

/// The visualizer's window, found by its title (set at its first drawn scene) and sized.
unsigned long SimbodyViewer::Impl::pictureWindow() {
  if (window != 0) return window;
  if (!capture) capture = std::make_unique<WindowCapture>();
  const auto start = Clock::now();
  while ((window = capture->findWindow(window_title)) == 0) {
    if (since(start) > kPictureTimeout)
      throw std::runtime_error("the visualizer's window did not appear");
    viz->drawFrameNow(state);  // the title comes with a drawn scene
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (options.width > 0 && options.height > 0)
    capture->moveResize(window, options.width, options.height);
  return window;
}

/// The window's pixels once the overlay's frame is drawn there. Usually the frame is sent and
/// the window read until it changes: only this scene is in flight, so the first change is its
/// picture. The sure way (sendAndWaitDrawn) when there is nothing to compare with (the first
/// picture, after the resize), when the camera moved (a new scene: the camera command travels
/// apart from the frame, and the previous frame may be drawn again from the new camera first),
/// or when no change came within kChangeWait (the same pixels again, or a slow machine). A blank
/// window (an empty scene, its "View" menu on white) is sent again, for up to kPictureTimeout; then
/// a one-line error says what was seen.
RgbImage SimbodyViewer::Impl::drawnPicture() {
  const auto start = Clock::now();
  bool sure = shown.rgb.empty() || camera_moved;
  camera_moved = false;
  if (!sure) viz->drawFrameNow(state);
  const auto sent = Clock::now();
  for (;; std::this_thread::sleep_for(std::chrono::milliseconds(8))) {
    if (sure) sendAndWaitDrawn();
    RgbImage image = capture->grab(window);
    const int w = options.width, h = options.height;
    if (w > 0 && h > 0 && (image.width != w || image.height != h)) image = image.scaled(w, h);
    if (!sure && image == shown) {  // not drawn yet
      if (since(sent) > kChangeWait) sure = true;
      continue;
    }
    const double spread = image.standardDeviation();
    if (spread > kMinSpread) return image;
    if (since(start) > kPictureTimeout)
      throw std::runtime_error("the scene stayed empty (pixel standard deviation " +
                               std::to_string(spread) + ")");
    sure = true;  // blank: send it again, the sure way
  }
}

void SimbodyViewer::saveImage(const std::string& png_path) {
  Impl& d = *impl_;
  try {
    if (!d.alive) throw std::runtime_error("the visualizer is not running");
    d.pictureWindow();
    d.shown = d.drawnPicture();
    const std::string tmp = png_path + ".tmp.png";
    writePng(tmp, d.shown);
    if (std::rename(tmp.c_str(), png_path.c_str()) != 0)
      throw std::runtime_error("cannot write the picture");
  } catch (const std::runtime_error& e) {
    std::string why = e.what();
    for (char& ch : why)
      if (ch == '\n') ch = ' ';
    throw std::runtime_error(png_path + ": " + why);
  }
}

}  // namespace opspace::sim

extern "C" __attribute__((visibility("default"))) opspace::sim::ViewerBackend* opspace_make_viewer(
    const opspace::RobotDescription& description, const opspace::sim::ViewerOptions& options) {
  return new opspace::sim::SimbodyViewer(description, options);
}
