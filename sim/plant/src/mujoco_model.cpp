#include "mujoco_model.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "link_mass.hpp"

namespace opspace::sim {
namespace {

// Shortest text that reads back to the same double (17 significant digits).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec(double a, double b, double c) {
  return num(a) + " " + num(b) + " " + num(c);
}

std::string bodyXml(const JointDescription& j, const LinkDescription& link, int i,
                    double armature) {
  double m = link.mass_kg;
  Vec3 r = link.com_m;
  if (m < 0.0)
    throw std::invalid_argument("plant: link " + std::to_string(i + 1) + " has negative mass");
  if (m == 0.0) {  // MuJoCo refuses a massless moving body
    m = kTinyMassKg;
    r = Vec3(0.0, 0.0, r.z());
  }
  const Mat3 ic = 0.5 * (link.inertia_com_kgm2 + link.inertia_com_kgm2.transpose());
  // Rx(alpha) Tx(a) Tz(d): origin (a, 0, 0) + Rx(alpha) (0, 0, d); rotation Rx(alpha). A
  // generic joint: its origin (quaternion w x y z).
  const double ca = std::cos(j.alpha_rad), sa = std::sin(j.alpha_rad);
  std::string pos = vec(j.a_m, -sa * j.d_m, ca * j.d_m);
  std::string quat =
      num(std::cos(0.5 * j.alpha_rad)) + " " + num(std::sin(0.5 * j.alpha_rad)) + " 0 0";
  if (j.origin) {
    const Vec3& p = j.origin->translation();
    const Eigen::Quaterniond q(j.origin->linear());
    pos = vec(p.x(), p.y(), p.z());
    quat = num(q.w()) + " " + vec(q.x(), q.y(), q.z());
  }
  return "<body name=\"link" + std::to_string(i + 1) + "\" pos=\"" + pos + "\" quat=\"" + quat +
         "\">\n<inertial pos=\"" + vec(r.x(), r.y(), r.z()) + "\" mass=\"" + num(m) +
         "\" fullinertia=\"" + vec(ic(0, 0), ic(1, 1), ic(2, 2)) + " " +
         vec(ic(0, 1), ic(0, 2), ic(1, 2)) + "\"/>\n<joint name=\"joint" + std::to_string(i + 1) +
         "\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\" damping=\"0\" armature=\"" +
         num(armature) + "\"/>\n";
}

}  // namespace

std::string mujocoModelXml(const RobotDescription& d, const PlantOptions& o, double timestep_s) {
  const Vec3& g = d.gravity_mps2;
  std::string xml =
      "<mujoco model=\"opspace\">\n"
      "<compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\"/>\n"
      "<size nstack=\"" +
      std::to_string(kMujocoStack) +
      "\" njmax=\"1\" nconmax=\"1\"/>\n"
      "<option timestep=\"" +
      num(timestep_s) + "\" integrator=\"RK4\" gravity=\"" + vec(g.x(), g.y(), g.z()) +
      "\">\n<flag contact=\"disable\"/>\n</option>\n<worldbody>\n";
  // Armature: the joint-space diagonal G^2 Jm (RotorMount::kGround and its body-based reference
  // kGroundBodies have the same dynamics); kParent is refused by the plant before this.
  const bool armature = d.reflected_motor_inertia && o.rotor_mount != RotorMount::kParent;
  for (std::size_t i = 0; i < kDof; ++i) {
    const JointDescription& j = d.joints[i];
    xml += bodyXml(j, d.links[i], static_cast<int>(i),
                   armature && j.motor_inertia_kgm2 > 0.0 ? j.reflectedInertia() : 0.0);
  }
  for (std::size_t i = 0; i < kDof; ++i) xml += "</body>\n";
  return xml + "</worldbody>\n</mujoco>\n";
}

mjModel* compileMujocoModel(const std::string& xml) {
  // About 2 MB (2000 names of 1000 bytes): not on the stack, and not zeroed (mj_defaultVFS's
  // memset cost 2.5 ms): nfile = 0 is what makes it empty, the entries past nfile are never read.
  std::unique_ptr<mjVFS> vfs(new mjVFS);
  vfs->nfile = 0;
  const char* name = "opspace_plant.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("plant: cannot make MuJoCo's in-memory model file");
  const int k = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[k], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteFileVFS(vfs.get(), name);  // not mj_deleteVFS: it zeroes all 2 MB
  if (!m) throw std::invalid_argument(std::string("plant: MuJoCo refused the model: ") + error);
  return m;
}

}  // namespace opspace::sim
