// trace.csv: one row per control cycle, formatted deterministically into a buffer reserved once.
#pragma once

#include <string>

#include "opspace/math/types.hpp"
#include "opspace/plugin/strategy.hpp"
#include "opspace/runner/host_measure.hpp"

namespace opspace {

struct TraceRow {
  double t = 0;
  Vec6 q = Vec6::Zero(), qd = Vec6::Zero(), tau_cmd = Vec6::Zero(), tau_applied = Vec6::Zero();
  Vec3 pos = Vec3::Zero(), pos_des = Vec3::Zero();
  Vec3 rot = Vec3::Zero(), rot_des = Vec3::Zero();  ///< Rotation vectors (log of R_06) in {0}.
  double pos_err_mm = 0, ori_err_deg = 0;           ///< Against the original path.
  double pos_err_ref_mm = 0, ori_err_ref_deg = 0;   ///< Against the reference in use.
  /// Host-computed, true state: the three measures of the writer's HostMeasure
  /// (hostMeasureColumns) and sigma_min of diag(I/L, I) J_0 with L = 1 m.
  double measures[3] = {0, 0, 0};
  double sigma_min = 0;
  bool host_singular = false;
  const char* mode = "";
  unsigned active = 0;  ///< Strategy's SingularityFlag bits.
  int rows_removed = 0;
  bool restart = false;
};

class TraceWriter {
 public:
  /// The header names the measure columns of `measure` (hostMeasureColumns).
  explicit TraceWriter(long expected_rows, HostMeasure measure = HostMeasure::kPumaEq6);
  void add(const TraceRow& row);
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// "none", "head", "elbow+wrist", ... from SingularityFlag bits.
const char* singularityName(unsigned flags);

}  // namespace opspace
