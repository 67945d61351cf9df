// URDF test helpers: a random 6R arm written as URDF text (random joint origins and axes, fixed
// joints with inertia on and off the chain, a tool frame on joint 6's axis), for checks of the
// loader against independent implementations (KDL from urdfdom's own parse, Simbody).
#pragma once

#include <random>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

namespace opspace::test {

/// URDF rpy (roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation.
inline Eigen::Vector3d rpyOf(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);
  return {ypr[2], ypr[1], ypr[0]};
}

class RandomUrdf {
 public:
  explicit RandomUrdf(unsigned seed) : rng_(seed) {}

  /// Six revolute joints with random origins and axes; a fixed "mount" before joint 1 (its
  /// inertia is the base's, ignored), a fixed "spacer" link between joints 3 and 4 and a
  /// "sensor" branch on link 5 (both folded into their moving link), tool0 on joint 6's axis.
  std::string text() {
    std::ostringstream x;
    x.precision(17);
    x << "<robot name=\"random_arm\">\n<link name=\"base_link\"/>\n";
    fixed(x, "base_link", "mount", true);
    std::string parent = "mount";
    Eigen::Vector3d axis6;
    for (int i = 1; i <= 6; ++i) {
      const std::string child = "link" + std::to_string(i);
      const Eigen::Vector3d axis = unit();
      x << "<joint name=\"joint" << i << "\" type=\"revolute\"><parent link=\"" << parent
        << "\"/><child link=\"" << child << "\"/>" << origin(0.3) << "<axis xyz=\"" << axis.x()
        << " " << axis.y() << " " << axis.z()
        << "\"/><limit lower=\"-3\" upper=\"3\" effort=\"50\" velocity=\"1\"/></joint>\n";
      link(x, child);
      parent = child;
      if (i == 3) parent = fixed(x, "link3", "spacer", true);
      if (i == 5) fixed(x, "link5", "sensor", true);
      axis6 = axis;
    }
    // tool0: 0.1 m along joint 6's axis, z along it, turned 0.4 rad about it.
    const Eigen::Matrix3d R =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis6).toRotationMatrix() *
        Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d p = 0.1 * axis6, rpy = rpyOf(R);
    x << "<joint name=\"tool_joint\" type=\"fixed\"><parent link=\"link6\"/><child "
         "link=\"tool0\"/><origin xyz=\""
      << p.x() << " " << p.y() << " " << p.z() << "\" rpy=\"" << rpy.x() << " " << rpy.y() << " "
      << rpy.z() << "\"/></joint>\n<link name=\"tool0\"/>\n</robot>\n";
    return x.str();
  }

 private:
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  Eigen::Vector3d unit() { return Eigen::Vector3d(u(-1, 1), u(-1, 1), u(-1, 1)).normalized(); }

  std::string origin(double reach) {
    std::ostringstream o;
    o.precision(17);
    o << "<origin xyz=\"" << u(-reach, reach) << " " << u(-reach, reach) << " " << u(-reach, reach)
      << "\" rpy=\"" << u(-3, 3) << " " << u(-1.5, 1.5) << " " << u(-3, 3) << "\"/>";
    return o.str();
  }

  /// A link with a random inertial: principal moments that satisfy the triangle inequality,
  /// turned by the inertial origin's rpy.
  void link(std::ostringstream& x, const std::string& name) {
    const double a = u(0.04, 0.1), b = u(0.04, 0.1), c = u(0.5, 1.0) * (a + b);  // triangle ok
    x << "<link name=\"" << name << "\"><inertial>" << origin(0.15) << "<mass value=\""
      << u(0.5, 5.0) << "\"/><inertia ixx=\"" << a << "\" iyy=\"" << b << "\" izz=\"" << c
      << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  }

  std::string fixed(std::ostringstream& x, const std::string& parent, const std::string& child,
                    bool with_inertia) {
    x << "<joint name=\"" << child << "_joint\" type=\"fixed\"><parent link=\"" << parent
      << "\"/><child link=\"" << child << "\"/>" << origin(0.2) << "</joint>\n";
    if (with_inertia) link(x, child);
    return child;
  }

  std::mt19937 rng_;
};

}  // namespace opspace::test
