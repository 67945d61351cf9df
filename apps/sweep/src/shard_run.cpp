#include "opspace/sweep/shard_run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "opspace/config/json_writer.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/math/error.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/runner/metrics.hpp"
#include "opspace/runner/singular_window.hpp"

namespace opspace::sweep {

namespace fs = std::filesystem;

std::string shardFile(const std::string& dir, long shard, long of, const char* ext) {
  return dir + "/results/shard-" + std::to_string(shard) + "-of-" + std::to_string(of) + ext;
}

ResultSet readResults(const std::string& dir) {
  ResultSet r;
  const fs::path results = fs::path(dir) / "results";
  if (!fs::is_directory(results)) return r;
  for (const auto& e : fs::directory_iterator(results)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".jsonl" && ext != ".attempts") continue;
    std::ifstream in(e.path().string());
    std::string line;
    while (std::getline(in, line)) {
      if (in.eof()) break;  // no newline: a torn last line
      if (ext == ".attempts") {
        ++r.starts[line];
        continue;
      }
      try {
        const Json j = parseJson(line);
        r.status.emplace(j.str("run_id"), j.str("status"));
        r.revisions.insert(j.str("revision"));
      } catch (const std::exception&) {  // a torn line followed by later records
      }
    }
  }
  return r;
}

namespace {

/// One result record; `metrics` null for a run that never ran to its end.
std::string record(const Json& run, const RunMetrics* metrics, const std::string& status,
                   const std::string& failure, double wall_s, const std::string& trace) {
  JsonWriter w(12, false);
  w.beginObject();
  w.key("run_id").value(run.str("run_id"));
  w.key("idx").value(std::stol(run.str("idx")));
  w.key("status").value(status);
  w.key("failure").value(failure);
  w.key("revision").value(opspaceRevision());
  w.key("wall_s").value(wall_s);
  w.key("trace");
  trace.empty() ? w.nullValue() : w.value(trace);
  w.key("metrics");
  if (!metrics) {
    w.nullValue();
  } else {
    w.beginObject();
    writeSummaryFields(w, *metrics, FlagsFormat::kJoined);  // SQLite's flags column is text
    w.endObject();
  }
  w.endObject();
  return w.str() + "\n";
}

class Appender {
 public:
  explicit Appender(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "ab")) {
    if (!f_) throw ConfigError(path + ": cannot open for appending");
    // A record torn by a crash: end its line, so the next record starts on its own.
    if (std::ftell(f_) > 0) {
      std::ifstream in(path, std::ios::binary | std::ios::ate);
      in.seekg(-1, std::ios::end);
      if (in.get() != '\n') put("\n");
    }
  }
  ~Appender() { std::fclose(f_); }
  Appender(const Appender&) = delete;
  Appender& operator=(const Appender&) = delete;
  void put(const std::string& s) {
    if (std::fwrite(s.data(), 1, s.size(), f_) != s.size() || std::fflush(f_) != 0)
      throw ConfigError(path_ + ": cannot write");
  }

 private:
  std::string path_;
  std::FILE* f_;
};

std::string runOne(const SweepMeta& m, const Json& run, long line, bool traces,
                   SingularWindowCache& windows) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string id = run.str("run_id");
  const std::string trace = traces ? "traces/" + id + "/trace.csv" : "";
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  try {
    const Scenario s = parseScenario(
        YamlNode::loadString(run.str("config"), m.dir + "/manifest.jsonl:" + std::to_string(line)),
        m.bench_dir);
    RunOptions o;
    o.write_trace = traces;
    o.window_cache = &windows;  // a shard's runs share their scenarios' paths
    if (traces) {
      o.out_dir = m.dir + "/traces/" + id;
      fs::create_directories(o.out_dir);
    }
    const RunResult r = runScenario(s, o);
    return record(run, &r.metrics, statusText(r.metrics.status), r.metrics.failure, wall(), trace);
  } catch (const std::exception& e) {  // a run that fails is a result
    return record(run, nullptr, "failed", e.what(), wall(), "");
  }
}

}  // namespace

void runShardWorker(const SweepMeta& m, const SweepRunOptions& o) {
  checkManifest(m);
  const ResultSet done = readResults(m.dir);
  for (const std::string& rev : done.revisions)
    if (rev != opspaceRevision() && !o.allow_mixed_revisions)
      throw ConfigError(m.dir + "/results: expected results of opspace " + opspaceRevision() +
                        " only, got results of " + rev + " (--allow-mixed-revisions to mix them)");
  fs::create_directories(m.dir + "/results");
  Appender results(shardFile(m.dir, o.shard, o.of, ".jsonl"));
  Appender attempts(shardFile(m.dir, o.shard, o.of, ".attempts"));
  SingularWindowCache windows;
  forEachRun(m, [&](const Json& run, long line) {
    const std::string id = run.str("run_id");
    if (shardOf(id, o.of) != o.shard || done.status.count(id)) return true;
    const auto st = done.starts.find(id);
    if (st != done.starts.end() && st->second >= 2) {
      results.put(record(run, nullptr, "failed", "crashed its shard twice", 0.0, ""));
      return true;
    }
    attempts.put(id + "\n");
    results.put(runOne(m, run, line, o.traces, windows));
    return true;
  });
}

SweepStatus sweepStatus(const SweepMeta& m, long of) {
  const ResultSet r = readResults(m.dir);
  SweepStatus s;
  s.revisions = r.revisions;
  forEachRun(m, [&](const Json& run, long) {
    const auto it = r.status.find(run.str("run_id"));
    if (it == r.status.end()) {
      ++s.missing;
      s.missing_shards.insert(shardOf(run.str("run_id"), of));
    } else if (it->second == "failed") {
      ++s.failed;
    } else {
      ++s.done;
    }
    return true;
  });
  return s;
}

std::string arraySpec(const std::set<long>& shards) {
  std::string out;
  for (auto it = shards.begin(); it != shards.end();) {
    const long b = *it;
    long e = b;
    for (++it; it != shards.end() && *it == e + 1; ++it) e = *it;
    out += (out.empty() ? "" : ",") + std::to_string(b) + (e > b ? "-" + std::to_string(e) : "");
  }
  return out;
}

}  // namespace opspace::sweep
