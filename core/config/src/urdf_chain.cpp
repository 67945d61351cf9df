#include "urdf_chain.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace opspace::urdf_chain {

namespace {

constexpr double kOnAxisTol = 1e-9;  // tip frame on joint 6's axis, z along it (m, cos)

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

Iso3 poseOf(const urdf::Pose& p) {
  Iso3 t = Iso3::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return t;
}

bool moves(const urdf::Joint& j) {
  return j.type != urdf::Joint::FIXED;
}

const char* typeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

/// The least rotation taking z to the unit axis a (Rx(pi) for a = -z).
Mat3 alignZ(const Vec3& a) {
  if (a.z() < -1.0 + 1e-15) return Eigen::AngleAxisd(M_PI, Vec3::UnitX()).toRotationMatrix();
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), a).toRotationMatrix();
}

/// Mass, first moment and inertia about the origin of the body's frame, summed over its links.
struct Accumulator {
  double m = 0.0;
  Vec3 h = Vec3::Zero();
  Mat3 I_o = Mat3::Zero();
  int parts = 0;
  std::string name;  // the first link: the one the joint moves
  Body single;       // the one part, exactly as transformed (no round trip through I_o)

  /// Adds a link whose frame is T_bl in the body's frame.
  void add(const std::string& link, const Iso3& T_bl, const urdf::Inertial* in) {
    if (name.empty()) name = link;
    if (!in) return;
    const Iso3 T = T_bl * poseOf(in->origin);
    Mat3 Ic;
    Ic << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
    const Mat3 R = T.linear();
    const Vec3 c = T.translation();
    const Mat3 I_c = R * Ic * R.transpose();
    single.mass_kg = in->mass;
    single.com_m = c;
    single.inertia_com_kgm2 = I_c;
    m += in->mass;
    h += in->mass * c;
    I_o += I_c + in->mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    ++parts;
  }

  /// The body in its frame, re-expressed in a frame at T_new (from the old frame).
  Body body(const Iso3& T_new) const {
    Body b;
    b.name = name;
    if (parts == 1) {
      b.mass_kg = single.mass_kg;
      b.com_m = T_new.inverse() * single.com_m;
      b.inertia_com_kgm2 = T_new.linear().transpose() * single.inertia_com_kgm2 * T_new.linear();
    } else if (m > 0.0) {
      const Vec3 c = h / m;
      const Mat3 Ic = I_o - m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
      b.mass_kg = m;
      b.com_m = T_new.inverse() * c;
      b.inertia_com_kgm2 = T_new.linear().transpose() * Ic * T_new.linear();
    }
    return b;
  }
};

class Walker {
 public:
  Walker(const urdf::ModelInterface& model, const Fault& fault) : model_(model), fault_(fault) {}

  urdf::LinkConstSharedPtr link(const std::string& name, const char* role) const {
    const urdf::LinkConstSharedPtr l = model_.getLink(name);
    if (!l) fault_("", "", std::string(role) + ": expected a link of the URDF, got '" + name + "'");
    return l;
  }

  /// The leaves of the tree below `l` (links without children) with kDof moving joints above
  /// them (a sensor fixed on link 5 is a leaf, not a tip). `moving`: the count above `l`.
  void tips(const urdf::LinkConstSharedPtr& l, int moving, std::vector<std::string>& out) const {
    if (l->child_links.empty() && moving == kDof) out.push_back(l->name);
    for (const auto& j : l->child_joints)
      tips(model_.getLink(j->child_link_name), moving + (moves(*j) ? 1 : 0), out);
  }

  /// The joints from base to tip, base first.
  std::vector<urdf::JointConstSharedPtr> path(const urdf::LinkConstSharedPtr& base,
                                              const urdf::LinkConstSharedPtr& tip) const {
    std::vector<urdf::JointConstSharedPtr> p;
    for (urdf::LinkConstSharedPtr l = tip; l->name != base->name;) {
      if (!l->parent_joint)
        fault_("link", tip->name, "expected a link below base link '" + base->name + "'");
      p.insert(p.begin(), l->parent_joint);
      l = model_.getLink(l->parent_joint->parent_link_name);
    }
    return p;
  }

  /// Adds the links rigidly attached to `l` off the chain (through fixed joints) to `acc`; a
  /// moving joint there is refused.
  void foldBranches(const urdf::LinkConstSharedPtr& l, const Iso3& T_bl, const std::string& next,
                    Accumulator* acc) const {
    for (const auto& j : l->child_joints) {
      if (j->child_link_name == next) continue;
      if (moves(*j))
        fault_("joint", j->name,
               "expected a serial chain: this " + std::string(typeName(j->type)) +
                   " joint moves a branch off it");
      const urdf::LinkConstSharedPtr c = model_.getLink(j->child_link_name);
      const Iso3 T = T_bl * poseOf(j->parent_to_joint_origin_transform);
      if (acc) acc->add(c->name, T, c->inertial.get());
      foldBranches(c, T, "", acc);
    }
  }

 private:
  const urdf::ModelInterface& model_;
  const Fault& fault_;
};

void checkJoint(const urdf::Joint& j, const Fault& fault) {
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS &&
      j.type != urdf::Joint::FIXED)
    fault("joint", j.name,
          std::string("expected type revolute, continuous or fixed, got ") + typeName(j.type));
  if (moves(j) && j.mimic) fault("joint", j.name, "expected an independent joint, got a mimic");
  if (moves(j) && !(Vec3(j.axis.x, j.axis.y, j.axis.z).norm() > 1e-12))
    fault("joint", j.name, "expected a nonzero axis, got 0 0 0");
}

/// Frame {6} moved to the tip frame (T_6t in the old {6}): it must turn with joint 6.
void checkTip(const Iso3& T_6t, const std::string& tip, const Fault& fault) {
  const Vec3 p = T_6t.translation();
  if (std::hypot(p.x(), p.y()) > kOnAxisTol || T_6t.linear()(2, 2) < 1.0 - kOnAxisTol)
    fault("link", tip,
          "expected a tip frame on joint 6's axis with its z along the axis (a flange or tool "
          "frame), got an offset of " +
              num(std::hypot(p.x(), p.y())) + " m from the axis and z at " +
              num(std::acos(std::max(-1.0, std::min(1.0, T_6t.linear()(2, 2)))) * 180.0 / M_PI) +
              " deg to it");
}

}  // namespace

Chain extractChain(const urdf::ModelInterface& model, const std::string& base_link,
                   const std::string& tip_link, const Fault& fault) {
  const Walker w(model, fault);
  const urdf::LinkConstSharedPtr base =
      base_link.empty() ? model.getRoot() : w.link(base_link, "chain.base_link");
  urdf::LinkConstSharedPtr tip;
  if (tip_link.empty()) {
    std::vector<std::string> tips;
    w.tips(base, 0, tips);
    if (tips.size() != 1) {
      std::string names;
      for (const auto& n : tips) names += (names.empty() ? "" : ", ") + n;
      fault("", "",
            "expected chain.tip_link in the sidecar or a single leaf link " + std::to_string(kDof) +
                " moving joints below '" + base->name + "', got " + std::to_string(tips.size()) +
                (names.empty() ? "" : ": " + names));
    }
    tip = model.getLink(tips.front());
  } else {
    tip = w.link(tip_link, "chain.tip_link");
  }
  const std::vector<urdf::JointConstSharedPtr> path = w.path(base, tip);
  std::string moving;
  int n = 0;
  for (const auto& j : path) {
    checkJoint(*j, fault);
    if (moves(*j)) moving += (n++ ? ", " : "") + j->name;
  }
  if (n != kDof)
    fault("", "",
          "expected " + std::to_string(kDof) + " revolute joints from '" + base->name + "' to '" +
              tip->name + "', got " + std::to_string(n) + (n ? ": " + moving : std::string()));

  Chain chain;
  std::array<Accumulator, kDof> acc;
  int b = -1;                 // the moving body index (joint b + 1), -1 on the fixed base
  Iso3 T = Iso3::Identity();  // the current URDF link's frame in frame {b + 1} (or {0})
  w.foldBranches(base, T, path.front()->child_link_name, nullptr);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const urdf::Joint& j = *path[k];
    T = T * poseOf(j.parent_to_joint_origin_transform);
    if (moves(j)) {
      const Mat3 R = alignZ(Vec3(j.axis.x, j.axis.y, j.axis.z).normalized());
      chain.joints[static_cast<std::size_t>(++b)] = {path[k], T * Iso3(R)};
      T = Iso3(R.transpose());
    }
    const urdf::LinkConstSharedPtr child = model.getLink(j.child_link_name);
    const std::string next = k + 1 < path.size() ? path[k + 1]->child_link_name : "";
    Accumulator* a = b >= 0 ? &acc[static_cast<std::size_t>(b)] : nullptr;
    if (a) a->add(child->name, T, child->inertial.get());
    w.foldBranches(child, T, next, a);
  }
  checkTip(T, tip->name, fault);
  chain.joints[kDof - 1].placement = chain.joints[kDof - 1].placement * T;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i)
    chain.bodies[i] = acc[i].body(i + 1 == kDof ? T : Iso3::Identity());
  return chain;
}

}  // namespace opspace::urdf_chain
