#include "opspace/runner/bench.hpp"

#include <cctype>
#include <sstream>

#include <boost/filesystem.hpp>

#include "opspace/error.hpp"
#include "opspace/json_writer.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/robot_model.hpp"
#include "opspace/scenario.hpp"

namespace opspace {

namespace fs = boost::filesystem;

namespace {

std::string absolute(const std::string& dir, const std::string& p) {
  return fs::absolute(fs::path(p), dir.empty() ? fs::current_path() : fs::path(dir))
      .lexically_normal()
      .string();
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// The first comment lines of a scenario file after "# Paper figures ...": what it reproduces.
std::string reproducesOf(const std::string& description) {
  const auto p = description.find("(paper ");
  if (p == std::string::npos) return "";
  const auto q = description.find(')', p);
  return description.substr(p + 7, q == std::string::npos ? std::string::npos : q - p - 7);
}

}  // namespace

unsigned long runSeed(const BenchConfig& bench, const BenchScenario& s, int repeat) {
  const std::string h = hashText(s.name + "/" + std::to_string(repeat));
  return (bench.seed * 1000003ul + std::stoul(h.substr(0, 8), nullptr, 16)) % 2147483647ul;
}

std::string runConfigText(const BenchConfig& bench, const BenchScenario& s,
                          const BenchController& c, int repeat) {
  std::ostringstream os;
  os << "# opspace bench " << bench.name << ": scenario " << s.name << ", controller " << c.label
     << ", repeat " << repeat << "\n";
  os << "base: " << JsonWriter::escape(s.file) << "\n";
  if (bench.overrides)
    for (const auto& key : bench.overrides->keys())
      os << key << ": " << emit(bench.overrides->at(key).raw()) << "\n";
  os << "strategy: " << emit(c.strategy.raw()) << "\n";
  os << "potentials: " << (c.potentials ? emit(c.potentials->raw()) : std::string("[]")) << "\n";
  if (c.control) os << "control: " << emit(c.control->raw()) << "\n";
  os << "seed: " << runSeed(bench, s, repeat) << "\n";
  return os.str();
}

BenchConfig loadBench(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  const std::string dir = fs::path(path).parent_path().string();
  root.requireOnlyKeys({"bench", "description", "conditions", "repeats", "seed", "scenarios",
                        "controllers", "overrides"});
  BenchConfig b;
  b.file = path;
  b.name = root.at("bench").asString();
  if (root.has("conditions")) b.conditions = root.at("conditions").asString();
  if (root.has("repeats")) {
    const YamlNode r = root.at("repeats");
    const long v = r.asInt();
    if (v < 1 || v > 1000) r.fail("an integer in [1, 1000]", r.describe());
    b.repeats = static_cast<int>(v);
  }
  if (root.has("seed")) {
    const YamlNode s = root.at("seed");
    if (s.asInt() < 0) s.fail("an integer >= 0", s.describe());
    b.seed = static_cast<unsigned long>(s.asInt());
  }
  if (root.has("overrides")) {
    const YamlNode o = root.at("overrides");
    o.requireOnlyKeys({"duration_s", "imperfections", "control", "plant", "safety",
                       "plugin_dirs"});
    b.overrides = o;
  }
  const YamlNode scenarios = root.at("scenarios");
  if (!scenarios.isSequence() || scenarios.size() == 0)
    scenarios.fail("a non-empty sequence of scenario files", scenarios.describe());
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const YamlNode n = scenarios.at(i);
    BenchScenario s;
    s.file = absolute(dir, n.asString());
    Scenario sc;
    try {
      sc = loadScenario(s.file);
    } catch (const ConfigError& e) {
      n.failMessage(std::string("bad scenario: ") + e.what());
    }
    s.name = sc.name;
    s.description = sc.description;
    s.reproduces = reproducesOf(sc.description);
    for (const auto& other : b.scenarios)
      if (other.name == s.name) n.failMessage("duplicate scenario name '" + s.name + "'");
    b.scenarios.push_back(s);
  }
  const YamlNode controllers = root.at("controllers");
  if (!controllers.isSequence() || controllers.size() == 0)
    controllers.fail("a non-empty sequence of controllers", controllers.describe());
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const YamlNode n = controllers.at(i);
    n.requireOnlyKeys({"label", "description", "strategy", "potentials", "control"});
    BenchController c{n.at("label").asString(), "", n.at("strategy"), std::nullopt, std::nullopt};
    for (const char ch : c.label)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
        n.at("label").fail("a label of letters, digits, '_' and '-'", n.at("label").describe());
    for (const auto& other : b.controllers)
      if (other.label == c.label) n.at("label").failMessage("duplicate controller label");
    if (n.has("description")) c.description = n.at("description").asString();
    if (n.has("potentials")) c.potentials = n.at("potentials");
    if (n.has("control")) c.control = n.at("control");
    b.controllers.push_back(c);
  }

  // Validate every run before the first one starts: the merged scenario keys, and each
  // plugin's parameters against its schema (errors carry this file's lines).
  std::vector<std::string> plugin_dirs;
  for (const BenchScenario& s : b.scenarios) {
    for (const BenchController& c : b.controllers) {
      const std::string text = runConfigText(b, s, c, 0);
      const Scenario sc = parseScenario(
          YamlNode::loadString(text, b.file + " [scenario " + s.name + ", controller " + c.label + "]"),
          dir);
      plugin_dirs = sc.plugin_dirs;
      const Model model(sc.robot);
      const PluginHost host(plugin_dirs);
      const YamlNode strat = c.strategy;
      strat.requireOnlyKeys({"name", "params"});
      const std::optional<YamlNode> params =
          strat.has("params") ? std::optional<YamlNode>(strat.at("params")) : std::nullopt;
      host.createStrategy(strat.at("name").asString(), params ? &*params : nullptr, model);
      if (c.potentials) {
        for (std::size_t k = 0; k < c.potentials->size(); ++k) {
          const YamlNode p = c.potentials->at(k);
          p.requireOnlyKeys({"name", "params"});
          const std::optional<YamlNode> pp =
              p.has("params") ? std::optional<YamlNode>(p.at("params")) : std::nullopt;
          host.createPotential(p.at("name").asString(), pp ? &*pp : nullptr, model);
        }
      }
    }
  }
  return b;
}

}  // namespace opspace
