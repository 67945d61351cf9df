// The singularity detector's parameters (opspace/puma/singularity_detector.hpp) as a plugin
// parameter table, declared once for the strategies that detect with it.
#pragma once

#include "opspace/plugin/param_table.hpp"
#include "opspace/puma/singularity_detector.hpp"

namespace opspace {

/// The detector's parameters, for a plugin's table (include(&Config::detector, ...)):
/// detect_head, detect_elbow, detect_wrist (bool), head_enter_m, head_exit_m, elbow_enter_m,
/// elbow_exit_m (m), wrist_enter, wrist_exit (|S5|), with the defaults of
/// SingularityDetectorConfig; the check 0 < enter < exit (ConfigError).
const ParamTable<SingularityDetectorConfig>& singularityDetectorParams();
/// The same added to a schema, and read back.
void addSingularityDetectorParams(ParamSchema& schema);
SingularityDetectorConfig singularityDetectorConfig(const Params& params);

}  // namespace opspace
