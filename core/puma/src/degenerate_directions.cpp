// The degenerate directions of the PUMA's singularities (paper eq. 10-11).
#include <cmath>

#include "opspace/puma/puma_geometry.hpp"
#include "opspace/puma/singularity_set.hpp"

namespace opspace {

void computeDegenerateDirections(const Model& model, const Data& data, SingularitySet& set) {
  set.head_dir = data.T_0[1].linear().col(1);
  // Eq. 11: beta = atan((d2 + d3) / (a2 + a3 C3 + d4 S3)); {B} is {2} turned about y_2.
  const double q3 = data.q[2];
  const PumaLengths l = pumaLengths(model);
  const double beta = std::atan2(l.d2 + l.d3, l.a2 + l.a3 * std::cos(q3) + l.d4 * std::sin(q3));
  const Mat3& R_02 = data.T_0[2].linear();
  set.elbow_dir = std::cos(beta) * R_02.col(0) + std::sin(beta) * R_02.col(2);
  set.wrist_dir = data.T_0[4].linear().col(0);
}

}  // namespace opspace
