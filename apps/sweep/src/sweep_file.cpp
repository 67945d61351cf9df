#include "opspace/sweep/sweep_file.hpp"

#include <climits>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "opspace/config/names.hpp"
#include "opspace/math/error.hpp"
#include "opspace/sweep/run_config.hpp"

namespace opspace::sweep {

namespace fs = std::filesystem;

const char* axisTypeName(AxisType t) {
  switch (t) {
    case AxisType::kInteger:
    case AxisType::kBool:
      return "INTEGER";
    case AxisType::kReal:
      return "REAL";
    case AxisType::kText:
      return "TEXT";
  }
  return "TEXT";
}

namespace {

// Keys that are not conditions of a run: seeds are replicates (`repeats`), names and files are
// the bench's, and a path value would be read against another file's folder.
const std::set<std::string> kNotAnAxis = {"base",  "scenario",    "description", "seed",
                                          "robot", "plugin_dirs", "metrics"};

AxisType scalarType(const YAML::Node& v) {
  const std::string s = v.Scalar();
  if (v.Tag() == "!") return AxisType::kText;  // quoted
  if (s == "true" || s == "false") return AxisType::kBool;
  char* end = nullptr;
  (void)std::strtol(s.c_str(), &end, 10);
  if (!s.empty() && *end == '\0') return AxisType::kInteger;
  (void)std::strtod(s.c_str(), &end);
  if (!s.empty() && *end == '\0') return AxisType::kReal;
  return AxisType::kText;
}

AxisType joinTypes(AxisType a, AxisType b) {
  if (a == b) return a;
  const bool na = a == AxisType::kInteger || a == AxisType::kReal;
  const bool nb = b == AxisType::kInteger || b == AxisType::kReal;
  return na && nb ? AxisType::kReal : AxisType::kText;
}

YAML::Node number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return YAML::Node(std::string(buf));
}

/// {from, to[, steps]}: a grid takes `steps` evenly spaced values (both ends included); a random
/// design samples [from, to] and takes no steps.
void readRange(const YamlNode& n, const std::string& design, Axis& a) {
  n.requireOnlyKeys({"from", "to", "steps"});
  a.is_range = true;
  a.from = n.at("from").asDouble();
  a.to = n.at("to").asDouble();
  a.type = AxisType::kReal;
  if (design == "random") {
    if (n.has("steps")) n.at("steps").failMessage("a random design samples the range: no steps");
    a.values = {number(a.from), number(a.to)};  // both ends are checked against the key
    return;
  }
  if (!n.has("steps")) n.fail("a range with steps (a grid takes evenly spaced values)", "none");
  const long steps = n.at("steps").asIntIn(1, 100000);
  for (long i = 0; i < steps; ++i)
    a.values.push_back(number(steps == 1 ? a.from
                                         : a.from + (a.to - a.from) * static_cast<double>(i) /
                                                        static_cast<double>(steps - 1)));
}

Axis readAxis(const YamlNode& axes, const std::string& key, const std::string& design) {
  const YamlNode n = axes.at(key);
  Axis a{key, "", n, {}, false, 0, 0, AxisType::kReal};
  const std::string top = key.substr(0, key.find('.'));
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos)
    n.fail("a scenario key path such as imperfections.model_mass_error_pct", "'" + key + "'");
  if (kNotAnAxis.count(top))
    n.fail(
        "a scenario key path of a run condition (not base, scenario, description, seed, "
        "robot, plugin_dirs or metrics; seeds are `repeats`)",
        "'" + key + "'");
  if (n.isMap()) {
    readRange(n, design, a);
    return a;
  }
  if (!n.isSequence() || n.size() == 0)
    n.fail("a non-empty list of values or a range {from, to, steps}", n.describe());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YamlNode v = n.at(i);
    if (!v.isScalar()) v.fail("a scalar value", v.describe());
    a.values.push_back(v.raw());
    a.type = i == 0 ? scalarType(v.raw()) : joinTypes(a.type, scalarType(v.raw()));
  }
  return a;
}

/// The last key of each path, or the whole path with '_' where two axes share a last key.
void nameColumns(std::vector<Axis>& axes) {
  for (auto& a : axes) a.column = a.path.substr(a.path.rfind('.') + 1);
  for (auto& a : axes) {
    int same = 0;
    for (const auto& b : axes) same += b.column == a.column ? 1 : 0;
    if (same > 1 || isReservedColumn(a.column)) {
      a.column = a.path;
      for (char& c : a.column) c = c == '.' ? '_' : c;
    }
  }
}

template <class T, class Name>
std::vector<T> choose(const YamlNode& root, const char* key, const std::vector<T>& all, Name name) {
  if (!root.has(key)) return all;
  const YamlNode list = root.at(key);
  if (!list.isSequence() || list.size() == 0)
    list.fail("a non-empty list of names", list.describe());
  std::vector<T> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string want = list.at(i).asString();
    std::string known;
    bool found = false;
    for (const T& t : all) {
      known += (known.empty() ? "" : ", ") + name(t);
      if (name(t) == want) out.push_back(t), found = true;
    }
    if (!found) list.at(i).fail("one of the bench's: " + known, "'" + want + "'");
  }
  return out;
}

void readBench(const YamlNode& root, SweepConfig& s) {
  const YamlNode b = root.at("bench");
  s.bench_file =
      fs::absolute(fs::path(s.file).parent_path() / b.asString()).lexically_normal().string();
  try {
    s.bench = loadBench(s.bench_file);
  } catch (const ConfigError& e) {
    b.failMessage(std::string("bad bench file: ") + e.what());
  }
  s.bench.scenarios =
      choose(root, "scenarios", s.bench.scenarios, [](const BenchScenario& x) { return x.name; });
  s.bench.controllers = choose(root, "controllers", s.bench.controllers,
                               [](const BenchController& x) { return x.label; });
  if (root.has("repeats"))
    s.bench.repeats = static_cast<int>(root.at("repeats").asIntIn(1, 100000));
  if (root.has("seed"))
    s.bench.seed = static_cast<unsigned long>(root.at("seed").asIntIn(0, LONG_MAX));
}

}  // namespace

SweepConfig loadSweep(const std::string& path) {
  SweepConfig s;
  s.file = fs::absolute(path).lexically_normal().string();
  const YamlNode root = YamlNode::loadFile(path);
  root.requireOnlyKeys({"sweep", "description", "bench", "scenarios", "controllers", "repeats",
                        "seed", "design", "samples", "axes"});
  s.name = checkedName(root.at("sweep"));
  if (root.has("description")) s.description = root.at("description").asString();
  if (root.has("design")) {
    const YamlNode d = root.at("design");
    s.design = d.asString();
    if (s.design != "grid" && s.design != "random") d.fail("'grid' or 'random'", d.describe());
  }
  if (s.design == "random") {
    if (!root.has("samples"))
      root.at("design").fail("a random design with `samples: N` (the Latin hypercube's points)",
                             "no samples");
    s.samples = root.at("samples").asIntIn(1, 10000000);
  } else if (root.has("samples")) {
    root.at("samples").failMessage("samples are for design: random (a grid takes every value)");
  }
  const YamlNode axes = root.at("axes");
  if (!axes.isMap() || axes.size() == 0)
    axes.fail("a map of scenario key paths to values", axes.describe());
  for (const std::string& key : axes.keys()) s.axes.push_back(readAxis(axes, key, s.design));
  nameColumns(s.axes);
  readBench(root, s);
  checkAxisValues(s);  // every value against its key, on every scenario x controller
  return s;
}

std::vector<std::vector<YAML::Node>> sweepPoints(const SweepConfig& s) {
  std::vector<std::vector<YAML::Node>> points;
  if (s.design == "grid") {
    std::vector<std::size_t> idx(s.axes.size(), 0);
    for (;;) {
      std::vector<YAML::Node> p;
      for (std::size_t a = 0; a < s.axes.size(); ++a) p.push_back(s.axes[a].values[idx[a]]);
      points.push_back(p);
      std::size_t a = s.axes.size();  // odometer, last axis fastest
      while (a > 0 && ++idx[a - 1] == s.axes[a - 1].values.size()) idx[--a] = 0;
      if (a == 0) return points;
    }
  }
  // Latin hypercube: per axis a seeded permutation of the N strata and a uniform draw in each.
  // mt19937_64's sequence is fixed by the standard; the maps to [0, 1) and to an index are ours.
  const auto n = static_cast<std::size_t>(s.samples);
  std::vector<std::vector<double>> u(s.axes.size(), std::vector<double>(n));
  for (std::size_t a = 0; a < s.axes.size(); ++a) {
    std::mt19937_64 rng(s.bench.seed * 7919ull + a);
    std::vector<std::size_t> perm(n);
    for (std::size_t i = 0; i < n; ++i) perm[i] = i;
    for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[rng() % i]);
    for (std::size_t i = 0; i < n; ++i)
      u[a][i] = (static_cast<double>(perm[i]) + static_cast<double>(rng() >> 11) * 0x1p-53) /
                static_cast<double>(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<YAML::Node> p;
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
      const Axis& ax = s.axes[a];
      if (ax.is_range) {
        p.push_back(number(ax.from + (ax.to - ax.from) * u[a][i]));
      } else {
        const auto k =
            std::min(ax.values.size() - 1,
                     static_cast<std::size_t>(u[a][i] * static_cast<double>(ax.values.size())));
        p.push_back(ax.values[k]);
      }
    }
    points.push_back(p);
  }
  return points;
}

}  // namespace opspace::sweep
