// The singular values of the homogeneous task Jacobian: the generic measure of how singular an
// arm is (the host's detector off the PUMA, opspace/runner/host_measure.hpp; `opspace model`).
#pragma once

#include "opspace/math/robot_model.hpp"

namespace opspace {

/// All six singular values of diag(I/L, I) J_0, largest first (needs computeJacobian): the
/// linear rows divided by a characteristic length L (m). The last is computeJacobianSigmaMin's,
/// computed the same way (eigenvalues of J J^T). Fixed size, no allocation.
Vec6 computeJacobianSingularValues(const Data& data, double length_m);

/// S = J_h J_h^T, J_h = diag(I/L, I) J_0 (6 x 6; needs computeJacobian): the matrix whose
/// eigenvalues are the squares of those singular values (also SigmaMinTracker's).
Mat6 computeHomogeneousGram(const Data& data, double length_m);

}  // namespace opspace
