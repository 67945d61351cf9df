#include "opspace/sweep/sweep_dir.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "opspace/config/json_writer.hpp"
#include "opspace/math/error.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/sweep/run_config.hpp"

namespace opspace::sweep {

namespace fs = std::filesystem;

std::string sweepDir(const std::string& dir, bool must_exist) {
  if (dir.empty()) throw ConfigError("--out: expected a folder, got an empty path");
  const fs::path p = fs::weakly_canonical(fs::absolute(dir));
  const fs::path cwd = fs::current_path();
  for (fs::path c = cwd; !c.empty(); c = c.parent_path()) {
    if (c == p)
      throw ConfigError(dir +
                        ": expected a sweep folder, got the working folder or one of its parents");
    if (c == c.parent_path()) break;
  }
  const bool is_sweep = fs::exists(p / "sweep.json");
  if (must_exist && !is_sweep)
    throw ConfigError(
        dir + ": expected a sweep folder (with sweep.json, made by `opspace sweep plan`), got " +
        (fs::exists(p) ? "a folder without sweep.json" : "no such folder"));
  if (fs::exists(p) && !fs::is_directory(p))
    throw ConfigError(dir + ": expected a folder, got a file");
  if (fs::exists(p) && !is_sweep && !fs::is_empty(p))
    throw ConfigError(dir +
                      ": expected a new or empty folder or a sweep's (with sweep.json), got a "
                      "folder holding other files");
  return p.string();
}

void writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw ConfigError(tmp + ": cannot write file");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw ConfigError(path + ": cannot rename the temporary file into place");
  }
}

long shardOf(const std::string& run_id, long of) {
  return static_cast<long>(std::stoull(run_id, nullptr, 16) % static_cast<unsigned long long>(of));
}

namespace {

void axisValue(JsonWriter& w, const Axis& a, const YAML::Node& v) {
  const std::string s = v.Scalar();
  if (a.type == AxisType::kText) {
    w.value(s);
  } else if (a.type == AxisType::kBool) {
    w.value(s == "true");
  } else if (a.type == AxisType::kInteger) {
    w.value(std::stol(s));
  } else {
    w.value(std::stod(s));
  }
}

std::string runLine(const SweepConfig& s, long idx, std::size_t point,
                    const std::vector<YAML::Node>& values, std::size_t si, std::size_t ci, int rep,
                    const std::string& id, const std::string& config) {
  JsonWriter w(17, false);
  w.beginObject();
  w.key("run_id").value(id);
  w.key("idx").value(idx);
  w.key("point").value(static_cast<long>(point));
  w.key("scenario").value(s.bench.scenarios[si].name);
  w.key("controller").value(s.bench.controllers[ci].label);
  w.key("repeat").value(rep);
  w.key("seed").value(static_cast<long>(runSeed(s.bench, s.bench.scenarios[si], rep)));
  w.key("axes").beginObject();
  for (std::size_t a = 0; a < s.axes.size(); ++a) {
    w.key(s.axes[a].column);
    axisValue(w, s.axes[a], values[a]);
  }
  w.endObject();
  w.key("config").value(config);
  w.endObject();
  return w.str() + "\n";
}

std::string potentialsText(const BenchController& c) {
  std::string out;
  if (c.potentials)
    for (std::size_t i = 0; i < c.potentials->size(); ++i)
      out += (out.empty() ? "" : "+") + c.potentials->at(i).at("name").asString();
  return out;
}

std::string metaJson(const SweepConfig& s, const std::string& manifest_hash, long runs) {
  JsonWriter w(17);
  w.beginObject();
  w.key("sweep").value(s.name);
  w.key("description").value(s.description);
  w.key("file").value(s.file);
  w.key("file_hash").value(hashFile(s.file));
  w.key("bench_file").value(s.bench_file);
  w.key("bench_dir").value(benchDir(s));
  w.key("design").value(s.design);
  w.key("samples").value(s.samples);
  w.key("repeats").value(s.bench.repeats);
  w.key("seed").value(static_cast<long>(s.bench.seed));
  w.key("axes").beginArray();
  for (const Axis& a : s.axes) {
    w.beginObject();
    w.key("path").value(a.path).key("column").value(a.column).key("type").value(
        axisTypeName(a.type));
    w.key("kind").value(a.type == AxisType::kBool ? "bool" : a.is_range ? "range" : "list");
    w.key("values").beginArray();
    for (const auto& v : a.values) axisValue(w, a, v);
    w.endArray();
    w.endObject();
  }
  w.endArray();
  w.key("scenarios").beginArray();
  for (const auto& sc : s.bench.scenarios) w.value(sc.name);
  w.endArray();
  w.key("controllers").beginArray();
  for (const auto& c : s.bench.controllers) {
    w.beginObject();
    w.key("label").value(c.label).key("strategy").value(c.strategy.at("name").asString());
    w.key("potentials").value(potentialsText(c)).key("description").value(c.description);
    w.key("parameters")
        .value(configText(c.strategy.has("params") ? c.strategy.at("params").raw()
                                                   : YAML::Node(YAML::NodeType::Map)));
    w.endObject();
  }
  w.endArray();
  w.key("claims");
  writeClaimsJson(w, s.bench.claims);
  w.key("runs").value(runs);
  w.key("manifest_hash").value(manifest_hash);
  w.endObject();
  return w.str() + "\n";
}

}  // namespace

long planSweep(const SweepConfig& s, const std::string& dir) {
  fs::create_directories(dir);
  const std::string path = dir + "/manifest.jsonl";
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::FILE* out = std::fopen(tmp.c_str(), "wb");
  if (!out) throw ConfigError(tmp + ": cannot write file");
  Fnv1a hash;
  long idx = 0;
  try {
    RunBuilder b(s);
    const auto points = sweepPoints(s);
    for (std::size_t p = 0; p < points.size(); ++p)
      for (std::size_t si = 0; si < s.bench.scenarios.size(); ++si)
        for (std::size_t ci = 0; ci < s.bench.controllers.size(); ++ci) {
          YAML::Node config = b.config(si, ci, points[p]);
          Scenario sc = b.resolve(si, ci, config);
          if (p == 0 && canonicalText(sc) != canonicalText(b.resolve(config)))
            throw std::logic_error("sweep plan: the resolved scenario of " + configText(config) +
                                   " differs from its config's");
          for (int r = 0; r < s.bench.repeats; ++r) {
            sc.seed = runSeed(s.bench, s.bench.scenarios[si], r);
            config["seed"] = sc.seed;
            const std::string line =
                runLine(s, idx++, p, points[p], si, ci, r, b.runId(sc), configText(config));
            hash.add(line);
            if (std::fwrite(line.data(), 1, line.size(), out) != line.size())
              throw ConfigError(tmp + ": cannot write file");
          }
        }
  } catch (...) {
    std::fclose(out);
    std::remove(tmp.c_str());
    throw;
  }
  if (std::fclose(out) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw ConfigError(path + ": cannot write file");
  }
  writeAtomically(dir + "/sweep.json", metaJson(s, hash.hex(), idx));
  return idx;
}

SweepMeta readMeta(const std::string& dir) {
  SweepMeta m;
  m.dir = dir;
  const std::string path = dir + "/sweep.json";
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    m.json = parseJson(text);
  } catch (const std::exception& e) {
    throw ConfigError(path + ": expected the sweep.json of `opspace sweep plan`, got " + e.what());
  }
  m.name = m.json.str("sweep");
  m.manifest_hash = m.json.str("manifest_hash");
  m.bench_dir = m.json.str("bench_dir");
  m.runs = std::stol(m.json.str("runs").empty() ? "0" : m.json.str("runs"));
  if (const Json* axes = m.json.find("axes"))
    for (const Json& a : axes->items)
      m.axes.push_back({a.str("path"), a.str("column"), a.str("type")});
  return m;
}

void checkManifest(const SweepMeta& m) {
  const std::string path = m.dir + "/manifest.jsonl";
  const std::string h = hashFile(path);
  if (h != m.manifest_hash)
    throw ConfigError(path + ": expected the manifest planned (hash " + m.manifest_hash +
                      "), got " +
                      (h.empty() ? std::string("no manifest") : "a changed one (hash " + h + ")") +
                      ": plan again (`opspace sweep plan SWEEP --out DIR`)");
}

void forEachRun(const SweepMeta& m, const std::function<bool(const Json&, long)>& f) {
  const std::string path = m.dir + "/manifest.jsonl";
  std::ifstream in(path);
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    Json j;
    try {
      j = parseJson(line);
    } catch (const std::exception& e) {
      throw ConfigError(path + ":" + std::to_string(n) + ": " + e.what());
    }
    if (!f(j, n)) return;
  }
}

}  // namespace opspace::sweep
