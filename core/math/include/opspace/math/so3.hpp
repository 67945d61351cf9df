// SO(3) helpers on rotation vectors (axis * angle): the exp and log maps, the skew matrix and the
// coefficients of the left Jacobian. Eigen only; no allocation.
#pragma once

#include "opspace/math/types.hpp"

namespace opspace {

/// Log map of a rotation: axis * angle (rad), angle in [0, pi].
Vec3 rotationLog(const Mat3& R);
/// Exp map: rotation of angle |w| about w.
Mat3 rotationExp(const Vec3& w);
/// [w]x, the matrix of w x (.).
Mat3 skew(const Vec3& w);

/// Coefficients of the left Jacobian of SO(3), J_l(theta) = I + A K + B K^2 (K = [theta]x,
/// a = |theta|): A = (1 - cos a) / a^2, B = (a - sin a) / a^3, and A'(a) / a, B'(a) / a.
struct JlCoefficients {
  double A, B, dA_over_a, dB_over_a;
};
/// Accurate to about 1e-16 for every a >= 0 (a Taylor series below 0.2).
JlCoefficients leftJacobianCoefficients(double a);

}  // namespace opspace
