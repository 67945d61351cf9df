// One run of a sweep: its config (the bench's run config, the run's resolved scenario written
// whole, with the point's axis values written at their key paths), its resolved scenario and its
// run_id, the hash of its content (never of paths).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "opspace/config/scenario.hpp"
#include "opspace/sweep/sweep_file.hpp"

namespace opspace::sweep {

/// The columns of summary.csv and the runs table that are not axes or metrics, in order.
const std::vector<std::string>& fixedColumns();
/// A fixed column, a summary metric or the failure column (an axis must be named otherwise).
bool isReservedColumn(const std::string& name);

class RunBuilder {
 public:
  explicit RunBuilder(const SweepConfig& s);

  /// The config of (scenario si, controller ci) at a point, without the seed. Axis values keep
  /// the sweep file's nodes, so that a bad value is reported at its line.
  YAML::Node config(std::size_t si, std::size_t ci, const std::vector<YAML::Node>& point) const;
  /// The resolved scenario of a config; errors name the sweep file (and the value's line).
  Scenario resolve(const YAML::Node& config) const;
  /// The same for a config of (si, ci): the axes' blocks applied over that pair's resolved
  /// scenario, each whole, as parsing the config does (without reading its base files again).
  Scenario resolve(std::size_t si, std::size_t ci, const YAML::Node& config) const;
  /// hashText of the run's content: every resolved value (canonicalText without paths), the
  /// robot file's bytes, each plugin's name, version and library bytes, the window sibling's.
  std::string runId(const Scenario& s);

 private:
  const SweepConfig& sweep_;
  std::string bench_dir_;
  std::vector<std::vector<YAML::Node>> base_;    ///< [si][ci]: the bench's run config, parsed.
  std::vector<std::vector<Scenario>> resolved_;  ///< [si][ci]: base_ resolved.
  std::vector<std::string> tops_;                ///< The axes' top-level keys.
  std::map<std::string, std::string> file_hash_;
  std::map<std::string, std::string> plugin_id_;
  const std::string& fileHash(const std::string& path);
  const std::string& pluginId(const Scenario& s, const std::string& name);
};

/// A config as one line of flow YAML (the manifest's `config`).
std::string configText(const YAML::Node& config);
/// The folder relative paths of a run's config are read against (the bench file's).
std::string benchDir(const SweepConfig& s);

/// Every (scenario, controller) with every value of every axis, resolved and validated as a run
/// would be (plugins created). Throws ConfigError naming the sweep file, line and axis key.
void checkAxisValues(const SweepConfig& s);

}  // namespace opspace::sweep
