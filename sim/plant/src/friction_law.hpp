// The joint friction law both plants apply: viscous plus smoothed, direction-dependent Coulomb
// friction, and optionally a breakaway (Stribeck) term that the controller's compensation does
// not model. Engine-free (the MuJoCo plant uses it without Simbody).
#pragma once

#include <array>

#include "opspace/math/robot_description.hpp"
#include "opspace/math/types.hpp"
#include "opspace/plant/plant.hpp"

namespace opspace::sim {

/// The friction law's shape (the levels are the description's, per joint).
struct FrictionLaw {
  double coulomb_v = 0.01;       ///< Coulomb smoothing speed v (rad/s), > 0.
  double breakaway_ratio = 1.0;  ///< Static peak / Coulomb level (1: no stiction).
  double stribeck_v = 0.1;       ///< Stribeck speed v_s (rad/s), > 0.
};

/// The law of the options: breakaway_ratio 1 unless options.stiction.
FrictionLaw frictionLaw(const PlantOptions& options);

/// Friction torque on the joints at speeds qd:
///   tau_f,i = -(b_i qd_i + c_i(qd_i) (1 + (r - 1) exp(-(qd_i / v_s)^2)) tanh(qd_i / v)),
///   c_i = coulomb_pos if qd_i >= 0 else coulomb_neg, r = breakaway_ratio.
/// Continuous (zero at qd = 0); only the slope jumps at 0 when pos != neg (pos/v against neg/v).
/// With r > 1 the magnitude peaks near 3 v (about r c when v_s >> v) and falls to c above v_s.
Vec6 jointFrictionTorque(const std::array<JointDescription, kDof>& joints, const FrictionLaw& law,
                         const Vec6& qd);

}  // namespace opspace::sim
