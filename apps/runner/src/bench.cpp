#include "opspace/runner/bench.hpp"

#include <climits>
#include <filesystem>

#include "opspace/config/names.hpp"
#include "opspace/config/scenario.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/runner/validate.hpp"

namespace opspace {

namespace fs = std::filesystem;

namespace {

std::string absolute(const std::string& dir, const std::string& p) {
  return fs::absolute(fs::path(dir) / p).lexically_normal().string();  // `p` if absolute
}

// The first comment lines of a scenario file after "# Paper figures ...": what it reproduces.
std::string reproducesOf(const std::string& description) {
  const auto p = description.find("(paper ");
  if (p == std::string::npos) return "";
  const auto q = description.find(')', p);
  return description.substr(p + 7, q == std::string::npos ? std::string::npos : q - p - 7);
}

/// The scenario keys a controller entry sets, as a map of the bench file's own nodes (lines kept):
/// strategy, potentials (none: an empty list, as in the run's config) and control.
YamlNode controllerKeys(const BenchController& c, const std::string& file, std::size_t index) {
  YAML::Node m(YAML::NodeType::Map);
  m["strategy"] = c.strategy.raw();
  m["potentials"] = c.potentials ? c.potentials->raw() : YAML::Node(YAML::NodeType::Sequence);
  if (c.control) m["control"] = c.control->raw();
  return YamlNode(m, file, "controllers[" + std::to_string(index) + "]");
}

/// The overrides applied to a controller's runs: all, but its own `control` block replaces theirs.
YamlNode overridesFor(const YamlNode& overrides, const BenchController& c) {
  if (!c.control || !overrides.has("control")) return overrides;
  YAML::Node m(YAML::NodeType::Map);
  for (const auto& key : overrides.keys())
    if (key != "control") m[key] = overrides.at(key).raw();
  return YamlNode(m, overrides.file(), overrides.path());
}

/// `claims:` (here) or `claims_from:` (the `claims:` of another bench file, one frozen list for
/// several benches); a claim's twin draws its seeds by its scenario's name (paired repeats).
void loadClaims(const YamlNode& root, const std::string& dir, BenchConfig& b) {
  if (root.has("claims") && root.has("claims_from"))
    root.at("claims_from").failMessage("give either claims or claims_from, not both");
  std::optional<YamlNode> claims;
  if (root.has("claims")) claims = root.at("claims");
  if (root.has("claims_from")) {
    const YamlNode from = root.at("claims_from");
    const YamlNode other = YamlNode::loadFile(absolute(dir, from.asString()));
    if (!other.has("claims")) from.fail("a bench file with a claims block", from.describe());
    claims = other.at("claims");
  }
  if (!claims) return;
  b.claims = parseClaims(*claims);
  for (const BenchClaim& c : b.claims)
    for (auto& s : b.scenarios)
      if (s.name == c.twin) {
        if (s.seed_name != s.name && s.seed_name != c.scenario)
          claims->failMessage("twin '" + c.twin + "' is the twin of both '" + s.seed_name +
                              "' and '" + c.scenario + "'");
        s.seed_name = c.scenario;
      }
}

// `--engine`: as a plant.engine key over the scenario, refused where MuJoCo cannot follow.
void applyEngineOverride(const std::string& engine, Scenario& sc) {
  if (engine != "simbody" && engine != "mujoco")
    throw ConfigError("--engine: expected simbody or mujoco, got '" + engine + "'");
  if (engine == "mujoco" && sc.plant.rotor_mount == "parent")
    throw ConfigError(
        "--engine mujoco: expected plant.rotor_mount 'ground', got 'parent' (MuJoCo "
        "has no parent-mounted rotor)");
  sc.plant.engine = engine;
}

}  // namespace

unsigned long runSeed(const BenchConfig& bench, const BenchScenario& s, int repeat) {
  const std::string h = hashText(s.seed_name + "/" + std::to_string(repeat));
  return (bench.seed * 1000003ul + std::stoul(h.substr(0, 8), nullptr, 16)) % 2147483647ul;
}

Scenario benchRunScenario(const BenchConfig& bench, const BenchScenario& s, std::size_t ci,
                          const Scenario& base, int repeat) {
  const BenchController& c = bench.controllers.at(ci);
  const std::string dir = fs::path(bench.file).parent_path().string();
  Scenario sc = base;
  if (bench.overrides) applyScenarioKeys(overridesFor(*bench.overrides, c), dir, sc);
  if (!bench.engine_override.empty()) applyEngineOverride(bench.engine_override, sc);
  const YamlNode keys = controllerKeys(c, bench.file, ci);
  applyScenarioKeys(keys, dir, sc);
  sc.seed = runSeed(bench, s, repeat);
  checkMergedScenario(
      sc, bench.overrides && bench.overrides->has("duration_s") ? *bench.overrides : keys);
  return sc;
}

std::string runConfigText(const BenchConfig& bench, const BenchScenario& s,
                          const BenchController& c, int repeat) {
  std::size_t ci = 0;
  while (ci < bench.controllers.size() && bench.controllers[ci].label != c.label) ++ci;
  const Scenario run = benchRunScenario(bench, s, ci, s.base, repeat);
  return "# opspace bench " + bench.name + ": scenario " + s.name + ", controller " + c.label +
         ", repeat " + std::to_string(repeat) + " (the resolved scenario)\n" +
         writeScenarioYaml(run);
}

namespace {

/// `repeats:` and `seed:` of the bench file, into b.
void loadRepeatsAndSeed(const YamlNode& root, BenchConfig& b) {
  if (root.has("repeats")) {
    const YamlNode r = root.at("repeats");
    const long v = r.asInt();
    if (v < 1 || v > 1000) r.fail("an integer in [1, 1000]", r.describe());
    b.repeats = static_cast<int>(v);
  }
  if (root.has("seed")) b.seed = static_cast<unsigned long>(root.at("seed").asIntIn(0, LONG_MAX));
}

/// `scenarios:`, each file loaded (a bad one fails at its line here), names unique.
void loadScenarios(const YamlNode& root, const std::string& dir, BenchConfig& b) {
  const YamlNode scenarios = root.at("scenarios");
  if (!scenarios.isSequence() || scenarios.size() == 0)
    scenarios.fail("a non-empty sequence of scenario files", scenarios.describe());
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const YamlNode n = scenarios.at(i);
    BenchScenario s;
    s.file = absolute(dir, n.asString());
    try {
      s.base = loadScenario(s.file);
    } catch (const ConfigError& e) {
      n.failMessage(std::string("bad scenario: ") + e.what());
    }
    const Scenario& sc = s.base;
    s.name = sc.name;
    s.description = sc.description;
    s.reproduces = reproducesOf(sc.description);
    s.seed_name = s.name;
    for (const auto& other : b.scenarios)
      if (other.name == s.name) n.failMessage("duplicate scenario name '" + s.name + "'");
    b.scenarios.push_back(s);
  }
}

/// `controllers:`, labels unique.
void loadControllers(const YamlNode& root, BenchConfig& b) {
  const YamlNode controllers = root.at("controllers");
  if (!controllers.isSequence() || controllers.size() == 0)
    controllers.fail("a non-empty sequence of controllers", controllers.describe());
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const YamlNode n = controllers.at(i);
    n.requireOnlyKeys({"label", "description", "strategy", "potentials", "control"});
    BenchController c{checkedName(n.at("label")), "", n.at("strategy"), std::nullopt, std::nullopt};
    for (const auto& other : b.controllers)
      if (other.label == c.label) n.at("label").failMessage("duplicate controller label");
    if (n.has("description")) c.description = n.at("description").asString();
    if (n.has("potentials")) c.potentials = n.at("potentials");
    if (n.has("control")) c.control = n.at("control");
    b.controllers.push_back(c);
  }
}

/// One run checked as loadBench says (the engine of the bench noted in b.engine); the errors
/// name the scenario and the controller.
void validateRun(BenchConfig& b, const BenchScenario& s, std::size_t ci) {
  const BenchController& c = b.controllers[ci];
  const std::string context = " (scenario '" + s.name + "', controller '" + c.label + "')";
  try {
    const Scenario sc = benchRunScenario(b, s, ci, s.base, 0);
    b.engine = b.engine.empty() || b.engine == sc.plant.engine ? sc.plant.engine : "mixed";
    validateScenario(sc);
  } catch (const PluginError& e) {
    throw PluginError(e.what() + context);
  } catch (const ConfigError& e) {
    throw ConfigError(e.what() + context);
  }
}

}  // namespace

BenchConfig loadBench(const std::string& path, const std::string& engine) {
  const YamlNode root = YamlNode::loadFile(path);
  const std::string dir = fs::path(path).parent_path().string();
  root.requireOnlyKeys({"bench", "description", "conditions", "repeats", "seed", "scenarios",
                        "controllers", "overrides", "claims", "claims_from"});
  BenchConfig b;
  b.file = path;
  b.engine_override = engine;
  b.name = checkedName(root.at("bench"));
  if (root.has("conditions")) b.conditions = root.at("conditions").asString();
  loadRepeatsAndSeed(root, b);
  if (root.has("overrides")) {
    const YamlNode o = root.at("overrides");
    o.requireOnlyKeys({"duration_s", "imperfections", "control", "plant", "safety", "plugin_dirs"});
    b.overrides = o;
  }
  loadScenarios(root, dir, b);
  loadControllers(root, b);
  loadClaims(root, dir, b);
  // Validate every run before the first one starts, each key at its line in this file: the
  // scenario, then the overrides, then the controller's blocks over it (as the run's `base:`
  // does), then each plugin's parameters against its schema, through the plugin host.
  for (const BenchScenario& s : b.scenarios)
    for (std::size_t ci = 0; ci < b.controllers.size(); ++ci) validateRun(b, s, ci);
  return b;
}

}  // namespace opspace
