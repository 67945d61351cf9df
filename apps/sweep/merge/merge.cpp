// The sweep merge in its module, opspace_sweep_merge.so (with SQLite, which only it uses).
#include "opspace/sweep/merge.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <unordered_map>

#include <unistd.h>

#include <sqlite3.h>

#include "opspace/math/error.hpp"
#include "opspace/runner/closed_loop.hpp"
#include "opspace/runner/metrics.hpp"
#include "opspace/sweep/run_config.hpp"
#include "sweep_merge_entry.hpp"

namespace opspace::sweep {

namespace fs = std::filesystem;

namespace {

class Db {
 public:
  explicit Db(const std::string& path) : path_(path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) fail("cannot open");
  }
  ~Db() {
    for (auto* s : stmts_) sqlite3_finalize(s);
    sqlite3_close(db_);
  }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;
  void exec(const std::string& sql) {
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK)
      fail(sql.substr(0, 60));
  }
  sqlite3_stmt* prepare(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) fail(sql.substr(0, 60));
    stmts_.push_back(s);
    return s;
  }
  void step(sqlite3_stmt* s) {
    if (sqlite3_step(s) != SQLITE_DONE) fail("insert");
    sqlite3_reset(s);
    sqlite3_clear_bindings(s);
  }
  [[noreturn]] void fail(const std::string& what) {
    throw ConfigError(path_ + ": SQLite: " + what + ": " + sqlite3_errmsg(db_));
  }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  std::vector<sqlite3_stmt*> stmts_;
};

void bindText(sqlite3_stmt* s, int i, const std::string& v) {
  sqlite3_bind_text(s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
}

/// A JSON value into a column of SQLite type `type` (null stays null).
void bindJson(sqlite3_stmt* s, int i, const Json* v, const std::string& type) {
  if (!v || v->isNull()) {
    sqlite3_bind_null(s, i);
  } else if (v->kind == Json::Kind::kBool) {
    sqlite3_bind_int64(s, i, v->text == "true" ? 1 : 0);
  } else if (v->kind == Json::Kind::kNumber && type == "INTEGER") {
    sqlite3_bind_int64(s, i, std::stoll(v->text));
  } else if (v->kind == Json::Kind::kNumber) {
    sqlite3_bind_double(s, i, std::strtod(v->text.c_str(), nullptr));
  } else {
    bindText(s, i, v->text);
  }
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string csvJson(const Json* v) {
  if (!v || v->isNull()) return "";
  if (v->kind == Json::Kind::kBool) return v->text == "true" ? "1" : "0";
  return csvField(v->text);
}

/// The SQLite type of each summary column (its ColumnType).
std::vector<std::string> metricTypes() {
  std::vector<std::string> t;
  for (const SummaryField& f : summaryFields()) t.push_back(columnSqlType(f.type));
  return t;
}

/// The first complete, parseable record of each run, the results files read in name order.
std::unordered_map<std::string, Json> readRecords(const std::string& dir) {
  std::unordered_map<std::string, Json> out;
  const fs::path results = fs::path(dir) / "results";
  if (!fs::is_directory(results)) return out;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(results))
    if (e.path().extension() == ".jsonl") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      if (in.eof()) break;  // torn last line
      try {
        Json j = parseJson(line);
        const std::string id = j.str("run_id");
        out.emplace(id, std::move(j));
      } catch (const std::exception&) {
      }
    }
  }
  return out;
}

std::string utcNow() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string hostName() {
  char buf[256] = {};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

void createTables(Db& db, const SweepMeta& m, const std::vector<std::string>& types) {
  db.exec(
      "CREATE TABLE sweeps (name TEXT PRIMARY KEY, file TEXT, file_hash TEXT, manifest_hash "
      "TEXT, opspace_revision TEXT, host TEXT, date TEXT, runs INTEGER, done INTEGER, failed "
      "INTEGER, missing INTEGER, complete INTEGER)");
  db.exec(
      "CREATE TABLE controllers (label TEXT PRIMARY KEY, strategy TEXT, potentials TEXT, "
      "parameters TEXT, description TEXT)");
  db.exec("CREATE TABLE axes (name TEXT PRIMARY KEY, key_path TEXT, type TEXT, position INTEGER)");
  std::string runs =
      "CREATE TABLE runs (run_id TEXT PRIMARY KEY, idx INTEGER, point INTEGER, "
      "sweep TEXT, scenario TEXT, controller TEXT REFERENCES controllers(label), "
      "repeat INTEGER, seed INTEGER";
  for (const auto& a : m.axes) runs += ", \"" + a.column + "\" " + a.type;
  for (std::size_t i = 0; i < summaryFields().size(); ++i)
    runs += std::string(", \"") + summaryFields()[i].name + "\" " + types[i];
  db.exec(runs + ", failure TEXT, revision TEXT, wall_s REAL, trace TEXT)");
  sqlite3_stmt* c = db.prepare("INSERT INTO controllers VALUES (?, ?, ?, ?, ?)");
  for (const Json& j : m.json.find("controllers")->items) {
    int i = 1;
    for (const char* k : {"label", "strategy", "potentials", "parameters", "description"})
      bindText(c, i++, j.str(k));
    db.step(c);
  }
  sqlite3_stmt* a = db.prepare("INSERT INTO axes VALUES (?, ?, ?, ?)");
  for (std::size_t i = 0; i < m.axes.size(); ++i) {
    bindText(a, 1, m.axes[i].column);
    bindText(a, 2, m.axes[i].path);
    bindText(a, 3, m.axes[i].type);
    sqlite3_bind_int64(a, 4, static_cast<long long>(i));
    db.step(a);
  }
}

std::string csvHeader(const SweepMeta& m) {
  std::string h;
  for (const auto& c : fixedColumns()) h += (h.empty() ? "" : ",") + c;
  for (const auto& a : m.axes) h += "," + a.column;
  for (const SummaryField& f : summaryFields()) h += std::string(",") + f.name;
  return h + ",failure\n";
}

/// Binds one run's row of the runs table to `ins` and returns its summary.csv line; `rec` is its
/// result record (null: missing), `ctl` its controller.
std::string insertRun(sqlite3_stmt* ins, const SweepMeta& m, const Json& run, const Json* rec,
                      const Json* ctl, const std::vector<std::string>& types) {
  const Json* metrics = rec ? rec->find("metrics") : nullptr;
  const std::string status = rec ? rec->str("status") : "missing";
  int i = 1;
  for (const char* k : {"run_id", "idx", "point"})
    bindJson(ins, i++, run.find(k), k == std::string("run_id") ? "TEXT" : "INTEGER");
  bindText(ins, i++, m.name);
  for (const char* k : {"scenario", "controller", "repeat", "seed"})
    bindJson(ins, i++, run.find(k), "INTEGER");
  std::string csv = csvField(run.str("run_id")) + "," + run.str("idx") + "," + run.str("point") +
                    "," + csvField(run.str("scenario")) + "," + csvField(run.str("controller")) +
                    "," + csvField(ctl ? ctl->str("strategy") : "") + "," +
                    csvField(ctl ? ctl->str("potentials") : "") + "," + run.str("repeat") + "," +
                    run.str("seed");
  const Json* axes = run.find("axes");
  for (const auto& a : m.axes) {
    const Json* v = axes ? axes->find(a.column) : nullptr;
    bindJson(ins, i++, v, a.type);
    csv += "," + csvJson(v);
  }
  for (std::size_t f = 0; f < summaryFields().size(); ++f) {
    const std::string name = summaryFields()[f].name;
    const Json* v = metrics && !metrics->isNull() ? metrics->find(name) : nullptr;
    Json st;
    if (name == "status") st.kind = Json::Kind::kString, st.text = status, v = &st;
    bindJson(ins, i++, v, types[f]);
    csv += "," + csvJson(v);
  }
  bindText(ins, i++, rec ? rec->str("failure") : "");
  csv += "," + csvField(rec ? rec->str("failure") : "") + "\n";
  bindJson(ins, i++, rec ? rec->find("revision") : nullptr, "TEXT");
  bindJson(ins, i++, rec ? rec->find("wall_s") : nullptr, "REAL");
  bindJson(ins, i++, rec ? rec->find("trace") : nullptr, "TEXT");
  return csv;
}

}  // namespace

MergeSummary mergeSweep(const SweepMeta& m) {
  checkManifest(m);
  const std::unordered_map<std::string, Json> records = readRecords(m.dir);
  const std::vector<std::string> types = metricTypes();
  std::map<std::string, const Json*> controllers;
  for (const Json& c : m.json.find("controllers")->items) controllers[c.str("label")] = &c;
  const std::string db_path = m.dir + "/results.sqlite";
  const std::string db_tmp = db_path + ".tmp-" + std::to_string(::getpid());
  std::remove(db_tmp.c_str());
  MergeSummary sum;
  std::set<std::string> revisions;
  std::string csv = csvHeader(m);
  {
    Db db(db_tmp);
    db.exec("PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; BEGIN");
    createTables(db, m, types);
    const std::size_t ncol = 8 + m.axes.size() + summaryFields().size() + 4;
    std::string q = "INSERT INTO runs VALUES (?";
    for (std::size_t i = 1; i < ncol; ++i) q += ", ?";
    sqlite3_stmt* ins = db.prepare(q + ")");
    forEachRun(m, [&](const Json& run, long) {
      const auto it = records.find(run.str("run_id"));
      const Json* rec = it == records.end() ? nullptr : &it->second;
      const std::string status = rec ? rec->str("status") : "missing";
      (rec ? status == "failed" ? sum.failed : sum.done : sum.missing) += 1;
      if (rec) revisions.insert(rec->str("revision"));
      csv += insertRun(ins, m, run, rec, controllers[run.str("controller")], types);
      db.step(ins);
      return true;
    });
    std::string revs;
    for (const auto& r : revisions) revs += (revs.empty() ? "" : ",") + r;
    sqlite3_stmt* s = db.prepare("INSERT INTO sweeps VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    int i = 1;
    for (const std::string& v : {m.name, m.json.str("file"), m.json.str("file_hash"),
                                 m.manifest_hash, revs, hostName(), utcNow()})
      bindText(s, i++, v);
    for (const long v : {m.runs, sum.done, sum.failed, sum.missing, sum.missing == 0 ? 1L : 0L})
      sqlite3_bind_int64(s, i++, v);
    db.step(s);
    db.exec("CREATE INDEX runs_by_controller ON runs(controller, scenario); COMMIT");
  }
  if (std::rename(db_tmp.c_str(), db_path.c_str()) != 0) {
    std::remove(db_tmp.c_str());
    throw ConfigError(db_path + ": cannot rename the temporary file into place");
  }
  writeAtomically(m.dir + "/summary.csv", csv);
  return sum;
}

}  // namespace opspace::sweep

extern "C" __attribute__((visibility("default"))) void opspace_merge_sweep(
    const opspace::sweep::SweepMeta& m, opspace::sweep::MergeSummary& summary) {
  summary = opspace::sweep::mergeSweep(m);
}
