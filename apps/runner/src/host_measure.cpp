#include "opspace/runner/host_measure.hpp"

#include "opspace/puma/puma_geometry.hpp"
#include "opspace/runner/metrics.hpp"

namespace opspace {

HostMeasure hostMeasureOf(const Model& model) {
  return pumaGeometryMismatch(model).empty() ? HostMeasure::kPumaEq6 : HostMeasure::kSigmaMin;
}

const char* hostMeasureName(HostMeasure m) {
  return m == HostMeasure::kPumaEq6 ? "puma_eq6" : "sigma_min";
}

const char* hostMeasureColumns(HostMeasure m) {
  return m == HostMeasure::kPumaEq6 ? "head_m,elbow_m,wrist" : "sigma_4,sigma_5,sigma_6";
}

HostReading readHostMeasure(HostMeasure m, const Model& model, const Data& data, const Vec6& q) {
  HostReading r;
  if (m == HostMeasure::kPumaEq6) {
    const SingularityMeasures sm = computeSingularityMeasures(model, q);
    r.values[0] = sm.head_m;
    r.values[1] = sm.elbow_m;
    r.values[2] = sm.wrist;
    r.flags = HostDetector::activeFlags(sm);
    r.singular = r.flags != 0;
    return r;
  }
  const Vec6 sigma = computeJacobianSingularValues(data, HostSigmaDetector::kLength_m);
  for (int i = 0; i < 3; ++i) r.values[i] = sigma[3 + i];
  r.singular = sigma[5] < HostSigmaDetector::kSigma;
  return r;
}

}  // namespace opspace
