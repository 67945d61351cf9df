// Fixed-size Eigen types shared by every opspace module. Frame notation: docs/notation.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace opspace {

/// Number of joints of the arms opspace models (the PUMA 560 and other 6R arms).
inline constexpr int kDof = 6;

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Iso3 = Eigen::Isometry3d;

}  // namespace opspace
