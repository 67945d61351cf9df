#include "run_files.hpp"

#include <cstdio>
#include <fstream>
#include <utility>
#include <vector>

#include <unistd.h>

#include <boost/filesystem.hpp>

#include "opspace/error.hpp"
#include "opspace/json_writer.hpp"

#ifndef OPSPACE_GIT_REVISION
#define OPSPACE_GIT_REVISION "unknown"
#endif

namespace opspace {

const char* opspaceRevision() { return OPSPACE_GIT_REVISION; }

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
  w.key("status").value(m.status);
  if (!m.failed_plugin.empty()) {
    w.key("failed_plugin").value(m.failed_plugin);
    w.key("failure").value(m.failure);
  }
  w.key("rms_pos_err_mm").value(m.rms_pos_err_mm);
  w.key("max_pos_err_mm").value(m.max_pos_err_mm);
  w.key("final_pos_err_mm").value(m.final_pos_err_mm);
  w.key("rms_ori_err_deg").value(m.rms_ori_err_deg);
  w.key("max_ori_err_deg").value(m.max_ori_err_deg);
  w.key("final_ori_err_deg").value(m.final_ori_err_deg);
  w.key("peak_cmd_torque_ratio").value(m.peak_cmd_torque_ratio);
  w.key("saturated_fraction").value(m.saturated_fraction);
  w.key("peak_torque_rate_Nm_s").value(m.peak_torque_rate_Nm_s);
  w.key("peak_joint_speed_rad_s").value(m.peak_joint_speed_rad_s);
  w.key("time_singular_s").value(m.time_singular_s);
  w.key("restarts").value(m.restarts);
  w.key("cycles").value(m.cycles);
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
  w.endObject();
  return w.str();
}

void writeRunFiles(const Scenario& s, const RunResult& r, const std::string* trace,
                   const std::string& dir) {
  boost::system::error_code ec;
  boost::filesystem::create_directories(dir, ec);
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
