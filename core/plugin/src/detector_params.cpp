// The singularity detector's parameters, declared once for every strategy that uses it.
#include "opspace/plugin/detector_params.hpp"

namespace opspace {

namespace {

using DetectorTable = ParamTable<SingularityDetectorConfig>;

auto enables(unsigned bit) {
  return [bit](SingularityDetectorConfig& c, bool on) {
    c.enabled = on ? c.enabled | bit : c.enabled & ~bit;
  };
}

template <double SingularityThresholds::*bound>
auto threshold(SingularityThresholds SingularityDetectorConfig::*lock) {
  return [lock](SingularityDetectorConfig& c, double v) { (c.*lock).*bound = v; };
}

DetectorTable makeDetectorTable() {
  using C = SingularityDetectorConfig;
  const C d;
  constexpr auto enter = &SingularityThresholds::enter;
  constexpr auto exit = &SingularityThresholds::exit;
  DetectorTable t;
  t.flag("detect_head", true, "Watch the head lock (a2 C2 + a3 C23 + d4 S23 = 0, eq. 6)",
         enables(kHeadLock))
      .flag("detect_elbow", true, "Watch the elbow lock (d4 C3 - a3 S3 = 0, eq. 6)",
            enables(kElbowLock))
      .flag("detect_wrist", true, "Watch the wrist lock (S5 = 0, eq. 6)", enables(kWristLock))
      .real("head_enter_m", d.head.enter, "m", 0.0, 1.0, "Head lock active below this |head_m|",
            threshold<enter>(&C::head))
      .real("head_exit_m", d.head.exit, "m", 0.0, 1.0, "Head lock released above this |head_m|",
            threshold<exit>(&C::head))
      .real("elbow_enter_m", d.elbow.enter, "m", 0.0, 1.0,
            "Elbow lock active below this |d4 C3 - a3 S3|", threshold<enter>(&C::elbow))
      .real("elbow_exit_m", d.elbow.exit, "m", 0.0, 1.0,
            "Elbow lock released above this |d4 C3 - a3 S3|", threshold<exit>(&C::elbow))
      .real("wrist_enter", d.wrist.enter, "", 0.0, 1.0, "Wrist lock active below this |S5|",
            threshold<enter>(&C::wrist))
      .real("wrist_exit", d.wrist.exit, "", 0.0, 1.0, "Wrist lock released above this |S5|",
            threshold<exit>(&C::wrist))
      .check([](const C& c) { const SingularityDetector check_only(c); });  // 0 < enter < exit
  return t;
}

}  // namespace

const ParamTable<SingularityDetectorConfig>& singularityDetectorParams() {
  static const DetectorTable t = makeDetectorTable();
  return t;
}

void addSingularityDetectorParams(ParamSchema& s) {
  for (const auto& spec : singularityDetectorParams().schema().specs()) s.add(spec);
}

SingularityDetectorConfig singularityDetectorConfig(const Params& p) {
  return singularityDetectorParams().read(p);
}

}  // namespace opspace
