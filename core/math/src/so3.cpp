// SO(3) helpers (rotation vectors): log and exp maps, the skew matrix and the coefficients of
// the left Jacobian, used by the trajectories and the restart of the paper's Section 8.
#include "opspace/math/so3.hpp"

#include <algorithm>
#include <cmath>

namespace opspace {

Mat3 skew(const Vec3& w) {
  Mat3 k;
  k << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return k;
}

JlCoefficients leftJacobianCoefficients(double a) {
  if (a < 0.2) {
    // Taylor series A = sum (-1)^k a^2k / (2k+2)!, B = sum (-1)^k a^2k / (2k+3)! and their
    // derivatives over a; the first omitted terms are below 1e-19. (The closed forms lose up
    // to 1e-8 to cancellation at a = 1e-2.)
    const double a2 = a * a;
    JlCoefficients c{0.0, 0.0, 0.0, 0.0};
    double p = 1.0, p_prev = 0.0;           // a^2k, a^(2k-2)
    double sign = 1.0, fA = 2.0, fB = 6.0;  // (-1)^k, (2k+2)!, (2k+3)!
    for (int k = 0; k <= 6; ++k) {
      c.A += sign * p / fA;
      c.B += sign * p / fB;
      c.dA_over_a += sign * 2.0 * k * p_prev / fA;  // d/da (a^2k) / a = 2k a^(2k-2)
      c.dB_over_a += sign * 2.0 * k * p_prev / fB;
      p_prev = p;
      p *= a2;
      sign = -sign;
      fA *= (2.0 * k + 3.0) * (2.0 * k + 4.0);
      fB *= (2.0 * k + 4.0) * (2.0 * k + 5.0);
    }
    return c;
  }
  const double s = std::sin(a), a2 = a * a, a3 = a2 * a, a4 = a3 * a;
  const double one_minus_c = 2.0 * std::sin(0.5 * a) * std::sin(0.5 * a);
  const double A = one_minus_c / a2, B = (a - s) / a3;
  const double dA = (a * s - 2.0 * one_minus_c) / a3;  // d/da of (1 - cos a) / a^2
  const double dB = one_minus_c / a3 - 3.0 * (a - s) / a4;
  return {A, B, dA / a, dB / a};
}

Vec3 rotationLog(const Mat3& R) {
  // v = vee(R - R^T) / 2 = sin(a) n; cos(a) = (tr R - 1) / 2.
  const Vec3 v(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)), 0.5 * (R(1, 0) - R(0, 1)));
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const double s = v.norm();
  const double a = std::atan2(s, c);
  if (c >= 0.0) {
    // a in [0, pi/2]: the axis from the antisymmetric part is accurate.
    if (s < 1e-4) return v * (1.0 + s * s / 6.0);  // a / sin a, error below 1e-17
    return v * (a / s);
  }
  // a in (pi/2, pi]: sin a may vanish, take the axis from the symmetric part
  // (R + R^T) / 2 = c I + (1 - c) n n^T, the column of the largest diagonal entry.
  const Mat3 S = 0.5 * (R + R.transpose());
  int i = 0;
  S.diagonal().maxCoeff(&i);
  const double one_minus_c = 1.0 - c;
  const double ni = std::sqrt(std::max(0.0, (S(i, i) - c) / one_minus_c));
  Vec3 n = S.col(i) / (one_minus_c * ni);
  n[i] = ni;
  n.normalize();
  if (n.dot(v) < 0.0) n = -n;  // sin a >= 0: n along v
  return a * n;
}

Mat3 rotationExp(const Vec3& w) {
  const double a = w.norm();
  double A, B;  // R = I + A K + B K^2, A = sin a / a, B = (1 - cos a) / a^2
  if (a < 1e-4) {
    const double a2 = a * a;
    A = 1.0 - a2 / 6.0;
    B = 0.5 - a2 / 24.0;
  } else {
    const double h = std::sin(0.5 * a);
    A = std::sin(a) / a;
    B = 2.0 * h * h / (a * a);
  }
  const Mat3 K = skew(w);
  return Mat3::Identity() + A * K + B * (K * K);
}

}  // namespace opspace
