// The PUMA's lengths and eq. 6 measures.
#include "opspace/puma/puma_geometry.hpp"

#include <cmath>

namespace opspace {

PumaLengths pumaLengths(const Model& model) {
  const auto& j = model.description.joints;
  PumaLengths l;
  l.a2 = j[2].a_m;
  l.a3 = j[3].a_m;
  l.d2 = j[1].d_m;
  l.d3 = j[2].d_m;
  l.d4 = j[3].d_m;
  return l;
}

SingularityMeasures computeSingularityMeasures(const Model& model, const Vec6& q) {
  const PumaLengths l = pumaLengths(model);
  // Eq. 6 factors (erratum: the head-lock factor is the expression of Section 5).
  const double c2 = std::cos(q[1]), c3 = std::cos(q[2]), s3 = std::sin(q[2]);
  const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
  SingularityMeasures m;
  m.head_m = l.a2 * c2 + l.a3 * c23 + l.d4 * s23;
  m.elbow_m = l.d4 * c3 - l.a3 * s3;
  m.wrist = std::sin(q[4]);
  return m;
}

}  // namespace opspace
