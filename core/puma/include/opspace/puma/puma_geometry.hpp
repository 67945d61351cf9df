// The PUMA's lengths and singularity measures (paper eq. 6-11), read from a generic Model: what
// the PUMA layer adds to the generic kinematics. docs/notation.md gives the frames.
#pragma once

#include <string>

#include "opspace/math/robot_model.hpp"

namespace opspace {

/// The lengths of eq. 6-11 (m). In the modified DH table a_{i-1} is joint i's a and d_i its d:
/// a2 = joints[2].a_m, a3 = joints[3].a_m, d2 = joints[1].d_m, d3 = joints[2].d_m,
/// d4 = joints[3].d_m of the description (joint i at index i - 1).
struct PumaLengths {
  double a2 = 0.0, a3 = 0.0;
  double d2 = 0.0, d3 = 0.0, d4 = 0.0;
};

PumaLengths pumaLengths(const Model& model);

/// What the PUMA layer assumes of an arm (the closed-form IK, the eq. 6 measures, the degenerate
/// directions, the analytic collapse frame): AKB's twists alpha_{i-1} = 0, -90, 0, 90, -90, 90
/// deg; intersecting shoulder axes at the base origin (a_0 = a_1 = 0, d_1 = 0) and a_2 != 0; a
/// spherical wrist whose centre is the origin of {4} (a_4 = a_5 = 0, d_5 = 0). "" when the
/// model meets it, else the first entry that does not, as "joints[4].a_m: expected 0, got 0.1".
std::string pumaGeometryMismatch(const Model& model);

/// The paper's singularity measures (eq. 6 with the erratum of docs/robot-description.md):
/// det(J11) = -a2 * elbow_m * head_m, det(J22) = -wrist, for J_0 of the wrist centre.
struct SingularityMeasures {
  double head_m = 0.0;   ///< a2 C2 + a3 C23 + d4 S23: head lock at 0 (degenerate: y of {1}).
  double elbow_m = 0.0;  ///< d4 C3 - a3 S3: elbow lock at 0 (degenerate: x of {B}).
  double wrist = 0.0;    ///< S5: wrist lock at 0 (degenerate: rotation about x of {4}).
};

/// The measures at q (rad, 6); a few sines and cosines, no allocation.
SingularityMeasures computeSingularityMeasures(const Model& model, const Vec6& q);

}  // namespace opspace
