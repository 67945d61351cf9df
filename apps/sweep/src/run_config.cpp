#include "opspace/sweep/run_config.hpp"

#include <algorithm>
#include <filesystem>

#include "opspace/config/scenario_yaml.hpp"
#include "opspace/math/error.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/runner/metrics.hpp"
#include "opspace/runner/validate.hpp"
#include "opspace/sweep/json_line.hpp"

namespace opspace::sweep {

namespace fs = std::filesystem;

const std::vector<std::string>& fixedColumns() {
  static const std::vector<std::string> c = {"run_id",     "idx",        "point",
                                             "scenario",   "controller", "strategy",
                                             "potentials", "repeat",     "seed"};
  return c;
}

bool isReservedColumn(const std::string& name) {
  for (const auto& c : fixedColumns())
    if (c == name) return true;
  for (const SummaryField& f : summaryFields())
    if (name == f.name) return true;
  for (const char* c : {"failure", "sweep", "revision", "wall_s", "trace"})
    if (name == c) return true;
  return false;
}

std::string benchDir(const SweepConfig& s) {
  return fs::path(s.bench_file).parent_path().string();
}

namespace {

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (std::size_t e; (e = path.find('.', b)) != std::string::npos; b = e + 1)
    out.push_back(path.substr(b, e - b));
  out.push_back(path.substr(b));
  return out;
}

}  // namespace

RunBuilder::RunBuilder(const SweepConfig& s) : sweep_(s), bench_dir_(benchDir(s)) {
  for (const BenchScenario& sc : s.bench.scenarios) {
    base_.emplace_back();
    for (const BenchController& c : s.bench.controllers) {
      // The run's resolved scenario, whole: an axis writes into its block, the other keys stay.
      YAML::Node n = YAML::Load(runConfigText(s.bench, sc, c, 0));
      n.remove("seed");
      base_.back().push_back(n);
    }
  }
  for (const Axis& a : s.axes) {
    const std::string top = split(a.path).front();
    if (std::find(tops_.begin(), tops_.end(), top) == tops_.end()) tops_.push_back(top);
  }
  for (const auto& row : base_) {
    resolved_.emplace_back();
    for (const YAML::Node& n : row) resolved_.back().push_back(resolve(n));
  }
}

YAML::Node RunBuilder::config(std::size_t si, std::size_t ci,
                              const std::vector<YAML::Node>& point) const {
  YAML::Node n = YAML::Clone(base_[si][ci]);
  for (std::size_t a = 0; a < sweep_.axes.size(); ++a) {
    const std::vector<std::string> keys = split(sweep_.axes[a].path);
    YAML::Node cur = n;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      if (!cur[keys[k]] || !cur[keys[k]].IsMap()) cur[keys[k]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[keys[k]];
      cur.reset(next);
    }
    cur[keys.back()] = point[a];  // the sweep file's node: its line stays with it
  }
  return n;
}

Scenario RunBuilder::resolve(const YAML::Node& config) const {
  return parseScenario(YamlNode(config, sweep_.file, ""), bench_dir_);
}

Scenario RunBuilder::resolve(std::size_t si, std::size_t ci, const YAML::Node& config) const {
  Scenario s = resolved_[si][ci];
  YAML::Node keys(YAML::NodeType::Map);
  for (const std::string& top : tops_) keys[top] = config[top];
  const YamlNode root(keys, sweep_.file, "");
  applyScenarioKeys(root, bench_dir_, s);
  checkMergedScenario(s, root);
  return s;
}

const std::string& RunBuilder::fileHash(const std::string& path) {
  auto it = file_hash_.find(path);
  if (it == file_hash_.end()) it = file_hash_.emplace(path, hashFile(path)).first;
  return it->second;
}

const std::string& RunBuilder::pluginId(const Scenario& s, const std::string& name) {
  std::string key = name;
  for (const auto& d : s.plugin_dirs) key += "|" + d;
  auto it = plugin_id_.find(key);
  if (it == plugin_id_.end()) {
    const PluginHost host(scenarioPluginDirs(s));
    const PluginRecord r = host.find(name);
    it = plugin_id_.emplace(key, r.name + " " + r.version + " " + fileHash(r.file)).first;
  }
  return it->second;
}

std::string RunBuilder::runId(const Scenario& s) {
  Scenario c = s;
  c.metrics.window_from.clear();
  c.strategy.name = pluginId(s, s.strategy.name);
  for (auto& p : c.potentials) p.name = pluginId(s, p.name);
  std::string text = canonicalText(c) + "robot_file=" + fileHash(s.robot_file) + "\n";
  if (!s.robot.sidecar_file.empty())  // a URDF's sidecar (opspace/config/urdf_file.hpp)
    text += "robot_sidecar=" + fileHash(s.robot.sidecar_file) + "\n";
  if (!s.metrics.window_from.empty())
    text += "window_file=" + fileHash(s.metrics.window_from) + "\n";
  return hashText(text);
}

std::string configText(const YAML::Node& config) {
  YAML::Node flow = YAML::Clone(config);
  flow.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Emitter e;
  e << flow;
  return e.c_str();
}

namespace {

/// A message without a line (a key the scenario does not know, made in code) gets the axis's.
ConfigError atAxis(const Axis& a, const std::string& file, const std::string& what) {
  const std::string prefix = file + ": ";
  if (what.compare(0, prefix.size(), prefix) != 0) return ConfigError(what);
  std::string rest = what.substr(prefix.size());
  const std::size_t q = rest.find("': ");
  if (rest.compare(0, 5, "key '") == 0 && q != std::string::npos) rest = rest.substr(q + 3);
  return ConfigError(a.node.location() + ": " + rest);
}

}  // namespace

void checkAxisValues(const SweepConfig& s) {
  RunBuilder b(s);
  std::vector<YAML::Node> first;
  for (const Axis& a : s.axes) first.push_back(a.values.front());
  for (std::size_t si = 0; si < s.bench.scenarios.size(); ++si)
    for (std::size_t ci = 0; ci < s.bench.controllers.size(); ++ci)
      for (std::size_t a = 0; a < s.axes.size(); ++a)
        for (const YAML::Node& v : s.axes[a].values) {
          std::vector<YAML::Node> p = first;
          p[a].reset(v);  // rebinds the handle (operator= would write into first[a])
          try {
            validateScenario(b.resolve(b.config(si, ci, p)));
          } catch (const ConfigError& e) {
            throw atAxis(s.axes[a], s.file, e.what());
          } catch (const PluginError& e) {
            throw PluginError(atAxis(s.axes[a], s.file, e.what()).what());
          }
        }
}

}  // namespace opspace::sweep
