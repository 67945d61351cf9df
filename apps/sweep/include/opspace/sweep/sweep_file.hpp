// A sweep file (configs/sweeps/*.yaml, docs/sweeps.md): a base bench file (scenarios x
// controllers) and axes, each a scenario key path with a list of values or a range, over a grid
// or a seeded Latin hypercube; `repeats` seeds per point, the same at every point.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "opspace/config/yaml_node.hpp"
#include "opspace/runner/bench.hpp"

namespace opspace::sweep {

/// The SQLite type of an axis's values: all integers, numbers, booleans or texts.
enum class AxisType { kInteger, kReal, kBool, kText };
const char* axisTypeName(AxisType t);  ///< "INTEGER", "REAL", "INTEGER" (0/1), "TEXT".

struct Axis {
  std::string path;    ///< Scenario key path, e.g. "imperfections.model_mass_error_pct".
  std::string column;  ///< Its column in summary.csv and the runs table.
  YamlNode node;       ///< The axis's entry in the sweep file (for messages).
  std::vector<YAML::Node> values;  ///< A list, or a grid range's points.
  bool is_range = false;           ///< {from, to[, steps]}: random designs sample [from, to].
  double from = 0, to = 0;
  AxisType type = AxisType::kReal;
};

struct SweepConfig {
  std::string file;  ///< Absolute path of the sweep file.
  std::string name;
  std::string description;
  std::string bench_file;
  BenchConfig bench;  ///< Repeats and seed as the sweep sets them; scenarios/controllers chosen.
  std::string design = "grid";
  long samples = 0;  ///< Random design: the Latin hypercube's points.
  std::vector<Axis> axes;
};

/// Loads and checks a sweep file, its bench file and one run of every (scenario, controller,
/// axis value): errors are one line naming file, line and key. Throws ConfigError/PluginError.
SweepConfig loadSweep(const std::string& path);

/// The axis values of every point, in manifest order (grid: first axis outermost; random:
/// the Latin hypercube's samples in draw order), each the YAML scalar to write at the key path.
std::vector<std::vector<YAML::Node>> sweepPoints(const SweepConfig& s);

}  // namespace opspace::sweep
