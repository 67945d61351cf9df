#include "run_files.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include <unistd.h>

#include "opspace/config/json_writer.hpp"
#include "opspace/math/error.hpp"
#include "opspace/runner/host_measure.hpp"
#include "opspace/runner/singular_window.hpp"

namespace opspace {

namespace {
std::string tempName(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw ConfigError(path + ": cannot write file");
}
}  // namespace

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = tempName(path);
  writeFile(tmp, text);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw ConfigError(path + ": cannot rename the temporary file into place");
  }
}

std::string summaryJson(const Scenario& s, const RunResult& r) {
  const RunMetrics& m = r.metrics;
  JsonWriter w(10);
  w.beginObject();
  w.key("scenario").value(s.name);
  writeSummaryFields(w, m, FlagsFormat::kList);
  if (!m.failure.empty()) w.key("failure").value(m.failure);
  // The values the goal and the windows were judged with (goal.hpp, metrics.hpp).
  w.key("goal").beginObject();
  w.key("pos_floor_mm").value(s.goal.pos_floor_mm);
  w.key("ori_floor_deg").value(s.goal.ori_floor_deg);
  w.key("settle_s").value(goalSettleTime(s.goal, s.gains));
  w.key("settle_from").value(s.goal.settle_s ? "scenario" : "gains");
  w.key("reference_end_s").value(m.reference_end_s);
  w.key("deadline_s").value(m.goal_deadline_s);
  w.endObject();
  w.key("windows").beginObject();
  // The file name of metrics.window_from, or null: the run's own path. Not the path: a bench
  // run's config.yaml names it absolute, and the bytes must not depend on the checkout's place.
  if (!s.metrics.window_from.empty()) {
    w.key("singular_from").value(std::filesystem::path(s.metrics.window_from).filename().string());
  } else {
    w.key("singular_from").nullValue();
  }
  w.key("singular_margin_s").value(kSingularWindowMargin_s);
  w.key("exit_s").value(static_cast<double>(exitWindowCycles(s.gains, s.dt())) * s.dt());
  // Named only off the PUMA (whose files keep their bytes): what the host detector read.
  const HostMeasure measure = hostMeasureOf(Model(s.robot));
  if (measure != HostMeasure::kPumaEq6) {
    w.key("host_measure").value(hostMeasureName(measure));
    w.key("host_sigma_length_m").value(HostSigmaDetector::kLength_m);
    w.key("host_sigma_enter").value(HostSigmaDetector::kSigma);
  }
  w.endObject();
  w.key("provenance").beginObject();
  w.key("opspace_revision").value(opspaceRevision());
  w.key("config_hash").value(r.config_hash);
  w.key("seed").value(static_cast<long>(s.seed));
  w.key("plugins").beginArray();
  for (const PluginProvenance& p : r.plugins) {
    w.beginObject();
    w.key("kind").value(p.kind);
    w.key("name").value(p.name);
    w.key("version").value(p.version);
    w.endObject();
  }
  w.endArray();
  w.endObject();
  w.endObject();
  return w.str();
}

std::string timingJson(const RunResult& r) {
  JsonWriter w(6);
  w.beginObject();
  w.key("cycle_us_median").value(r.timing.cycle_us_median);
  w.key("cycle_us_p99").value(r.timing.cycle_us_p99);
  w.key("heap_allocs_per_cycle").value(r.timing.heap_allocs_per_cycle);
  w.key("wall_s").value(r.timing.wall_s);
  w.key("plant_s").value(r.timing.plant_s);
  w.key("plant_steps").value(r.timing.plant_steps);
  w.key("plant_rejected_steps").value(r.timing.plant_rejected_steps);
  w.endObject();
  return w.str();
}

void writeRunFiles(const Scenario& s, const RunResult& r, const std::string* trace,
                   const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError(dir + ": cannot create output folder: " + ec.message());
  std::vector<std::pair<std::string, std::string>> files = {
      {dir + "/summary.json", summaryJson(s, r)}, {dir + "/timing.json", timingJson(r)}};
  if (trace) files.emplace_back(dir + "/trace.csv", *trace);
  for (const auto& [path, text] : files) writeFile(tempName(path), text);
  for (const auto& [path, text] : files) {
    (void)text;
    if (std::rename(tempName(path).c_str(), path.c_str()) != 0)
      throw ConfigError(path + ": cannot rename the temporary file into place");
  }
}

}  // namespace opspace
