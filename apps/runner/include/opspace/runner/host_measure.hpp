// The measure the host's singularity detector reads on the true state, the same for every
// strategy: the PUMA's eq. 6 measures (HostDetector, metrics.hpp) on an arm that meets
// puma_geometry, else the singular values of the homogeneous task Jacobian, as svd_collapse's and
// joint_fallback's sigma_min detectors read them (their defaults: L = 0.5 m, enter 0.04).
#pragma once

#include "opspace/math/singular_values.hpp"
#include "opspace/math/types.hpp"

namespace opspace {

/// The host's detector on an arm without the PUMA geometry: sigma_min of diag(I/L, I) J_0 below
/// kSigma, with L = kLength_m (the sigma_enter and length_m defaults of svd_collapse).
struct HostSigmaDetector {
  static constexpr double kLength_m = 0.5;
  static constexpr double kSigma = 0.04;
};

enum class HostMeasure {
  kPumaEq6,   ///< head_m, elbow_m, wrist (computeSingularityMeasures): pumaGeometryMismatch "".
  kSigmaMin,  ///< sigma_4, sigma_5, sigma_6 of diag(I/L, I) J_0, L = HostSigmaDetector.
};

/// kPumaEq6 when the model meets puma_geometry (pumaGeometryMismatch), else kSigmaMin.
HostMeasure hostMeasureOf(const Model& model);
/// "puma_eq6" or "sigma_min" (summary.json's windows.host_measure).
const char* hostMeasureName(HostMeasure m);
/// The names of the three measure columns of trace.csv: "head_m,elbow_m,wrist" or
/// "sigma_4,sigma_5,sigma_6".
const char* hostMeasureColumns(HostMeasure m);

/// What the host's detector reads at one state.
struct HostReading {
  double values[3] = {0, 0, 0};  ///< The measures of hostMeasureColumns, in that order.
  unsigned flags = 0;     ///< SingularityFlag bits (PUMA locks); 0 on another arm: no lock type.
  bool singular = false;  ///< Any lock flagged, or sigma_6 < HostSigmaDetector::kSigma.
};

/// The reading at q; data: forward kinematics and J_0 at q. No allocation.
HostReading readHostMeasure(HostMeasure m, const Model& model, const Data& data, const Vec6& q);

}  // namespace opspace
