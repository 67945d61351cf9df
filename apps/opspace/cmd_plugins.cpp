// `opspace plugins`: the plugins in the search path (and the libraries refused, with why), or
// one plugin's parameter schema with --describe.
#include <algorithm>
#include <cstdio>
#include <limits>

#include "commands.hpp"
#include "opspace/math/error.hpp"
#include "opspace/plugin/host.hpp"
#include "opspace/plugin/requirements.hpp"

namespace opspace::cli {

namespace {

struct PluginsOptions {
  std::string describe;
  std::vector<std::string> dirs;
};

/// Prints rows of cells with each column as wide as its widest cell (the last one unpadded).
void printTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) {
      if (width.size() <= c) width.push_back(0);
      width[c] = std::max(width[c], r[c].size());
    }
  for (const auto& r : rows) {
    std::string line = " ";
    for (std::size_t c = 0; c < r.size(); ++c) {
      line += " " + r[c];
      if (c + 1 < r.size()) line += std::string(width[c] - r[c].size(), ' ');
    }
    std::printf("%s\n", line.c_str());
  }
}

void listPlugins(const PluginHost& host) {
  const PluginIndex index = host.index();  // the host's own view: what find() accepts
  std::printf("search path:\n");
  for (const auto& d : index.search_path)
    std::printf("  %s%s\n", d.path.c_str(), d.exists ? "" : " (missing)");

  std::vector<std::vector<std::string>> rows{
      {"KIND", "NAME", "VERSION", "REQUIRES", "FILE", "DESCRIPTION"}};
  for (const auto& r : index.plugins) {
    std::string req;
    for (const std::string& q : r.requirements) req += (req.empty() ? "" : ",") + q;
    rows.push_back({pluginKindName(r.kind), r.name, r.version, req.empty() ? "-" : req, r.file,
                    r.description});
  }
  std::printf("plugins:\n");
  if (index.plugins.empty())
    std::printf("  (none)\n");
  else
    printTable(rows);
  if (!index.refused.empty()) {
    std::printf("refused:\n");
    for (const auto& r : index.refused) std::printf("  %s\n", r.reason.c_str());
  }
}

std::string rangeText(const ParamSpec& s) {
  if (s.type == ParamType::kString)
    return s.choices.empty() ? "" : "one of: " + [&] {
      std::string c;
      for (const auto& x : s.choices) c += (c.empty() ? "" : ", ") + x;
      return c;
    }();
  if (s.type == ParamType::kBool) return "";
  const double inf = std::numeric_limits<double>::infinity();
  if (s.min == -inf && s.max == inf) return "any";
  return "[" + paramValueText(s.min) + ", " + paramValueText(s.max) + "]";
}

void describePlugin(const PluginHost& host, const std::string& name) {
  const PluginRecord r = host.find(name);
  const ParamSchema schema = host.schema(r);
  std::printf("%s %s %s\n  %s\n  file: %s\n", pluginKindName(r.kind), r.name.c_str(),
              r.version.c_str(), r.description.c_str(), r.file.c_str());
  for (const std::string& q : r.requirements)
    std::printf("  requires: %s (%s)\n", q.c_str(), findRobotRequirement(q)->description);
  if (schema.specs().empty()) {
    std::printf("parameters: none\n");
    return;
  }
  std::printf("parameters:\n");
  std::vector<std::vector<std::string>> rows{
      {"NAME", "TYPE", "DEFAULT", "UNIT", "RANGE", "DESCRIPTION"}};
  for (const auto& s : schema.specs()) {
    std::string type = paramTypeName(s.type);
    if (s.type == ParamType::kVector && s.size > 0) type += "[" + std::to_string(s.size) + "]";
    rows.push_back({s.name, type, paramValueText(s.default_value), s.unit.empty() ? "-" : s.unit,
                    rangeText(s), s.description});
  }
  printTable(rows);
}

}  // namespace

void registerPluginsCommand(CLI::App& app) {
  auto opts = std::make_shared<PluginsOptions>();
  CLI::App* cmd = app.add_subcommand("plugins", "List the plugins found, or describe one");
  cmd->add_option("--describe", opts->describe,
                  "Print the parameter schema of this plugin (name or library path)");
  cmd->add_option("--dir", opts->dirs, "Folder searched before the default ones (repeatable)");
  cmd->callback([opts] {
    const PluginHost host(opts->dirs);
    if (opts->describe.empty())
      listPlugins(host);
    else
      describePlugin(host, opts->describe);
  });
}

}  // namespace opspace::cli
