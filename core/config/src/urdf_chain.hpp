// The serial chain of a parsed URDF (urdfdom): the 6 moving joints from a base link to a tip
// link, each joint frame {i} with z along its axis, fixed joints folded, and the rigid bodies
// they move. Used by urdf_file.cpp only.
#pragma once

#include <array>
#include <functional>
#include <string>

#include <urdf_model/model.h>

#include "opspace/math/types.hpp"

namespace opspace::urdf_chain {

/// Reports a fault at a URDF element: kind ("joint", "link" or "" for the file), its name and the
/// message. Must throw.
using Fault = std::function<void(const char* kind, const std::string& name, const std::string&)>;

struct Joint {
  urdf::JointConstSharedPtr urdf;     ///< The URDF joint (limits, dynamics, name).
  Iso3 placement = Iso3::Identity();  ///< Frame {i} at q_i = 0 in frame {i-1}.
};

struct Body {        ///< The rigid body joint i moves, in frame {i}.
  std::string name;  ///< The URDF link the joint moves.
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();
  Mat3 inertia_com_kgm2 = Mat3::Zero();
};

struct Chain {
  std::array<Joint, kDof> joints;
  std::array<Body, kDof> bodies;
};

/// The chain from `base_link` ("" = the URDF root) to `tip_link` ("" = the only leaf link kDof
/// moving joints below the base: a sensor fixed on link 5 is not a tip). Frame {0} is the base
/// link's frame; frame {6} is the tip link's frame, which must lie on joint 6's axis with its z
/// along it (it then turns with joint 6). Each joint frame {i} is the joint's URDF frame turned by
/// the least rotation that takes z to the joint axis (none for axis +z). Every fault goes to
/// `fault`.
Chain extractChain(const urdf::ModelInterface& model, const std::string& base_link,
                   const std::string& tip_link, const Fault& fault);

}  // namespace opspace::urdf_chain
