// `opspace plugins`: the plugins in the search path (and the libraries refused, with why), or
// one plugin's parameter schema with --describe.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "commands.hpp"
#include "opspace/error.hpp"
#include "opspace/plugin/host.hpp"

namespace opspace::cli {

namespace {

namespace fs = std::filesystem;

struct PluginsOptions {
  std::string describe;
  std::vector<std::string> dirs;
};

bool isPath(const std::string& s) {
  return s.find('/') != std::string::npos ||
         (s.size() >= 3 && s.compare(s.size() - 3, 3, ".so") == 0);
}

/// Library files as the host sees them: opspace_*.so, the first of each file name in the path.
std::vector<std::string> pluginFiles(const std::vector<std::string>& dirs) {
  std::vector<std::string> out, seen;
  for (const auto& d : dirs) {
    std::error_code ec;
    std::vector<fs::path> here;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      const std::string f = e.path().filename().string();
      if (f.size() > 11 && f.compare(0, 8, "opspace_") == 0 &&
          f.compare(f.size() - 3, 3, ".so") == 0 && e.is_regular_file(ec))
        here.push_back(e.path());
    }
    std::sort(here.begin(), here.end());
    for (const auto& p : here) {
      if (std::find(seen.begin(), seen.end(), p.filename().string()) != seen.end()) continue;
      seen.push_back(p.filename().string());
      out.push_back(p.string());
    }
  }
  return out;
}

std::string nameOf(const std::string& file) {
  const std::string f = fs::path(file).filename().string();
  return f.substr(8, f.size() - 11);
}

/// The record of `name_or_path` whatever its kind; else throws the host's reason. The host
/// checks the kind first, so the library is tried by path as each kind, then by name (duplicate
/// and file-name checks) as the kind it has.
PluginRecord findAnyKind(const PluginHost& host, const std::string& name_or_path) {
  std::string file = name_or_path;
  if (!isPath(name_or_path)) {
    file.clear();
    for (const auto& f : pluginFiles(host.searchPath()))
      if (nameOf(f) == name_or_path) file = f;
    if (file.empty()) return host.find(name_or_path, PluginKind::kStrategy);  // "not found"
  }
  std::string first;
  for (const PluginKind kind : {PluginKind::kStrategy, PluginKind::kPotential}) {
    try {
      host.find(file, kind);
    } catch (const PluginError& e) {
      if (first.empty()) first = e.what();
      continue;
    }
    return host.find(name_or_path, kind);
  }
  throw PluginError(first);
}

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
  std::printf("search path:\n");
  for (const auto& d : host.searchPath())
    std::printf("  %s%s\n", d.c_str(), fs::is_directory(d) ? "" : " (missing)");

  const std::vector<PluginRecord> good = host.list(true);
  std::vector<std::vector<std::string>> rows{{"KIND", "NAME", "VERSION", "FILE", "DESCRIPTION"}};
  for (const auto& r : good)
    rows.push_back({pluginKindName(r.kind), r.name, r.version, r.file, r.description});
  std::printf("plugins:\n");
  if (good.empty())
    std::printf("  (none)\n");
  else
    printTable(rows);

  std::vector<std::string> refused;
  for (const auto& f : pluginFiles(host.searchPath())) {
    const bool listed =
        std::any_of(good.begin(), good.end(), [&](const PluginRecord& r) { return r.file == f; });
    if (listed) continue;
    try {
      findAnyKind(host, nameOf(f));
    } catch (const PluginError& e) {
      refused.push_back(e.what());
    }
  }
  if (!refused.empty()) {
    std::printf("refused:\n");
    for (const auto& why : refused) std::printf("  %s\n", why.c_str());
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
  const PluginRecord r = findAnyKind(host, name);
  const ParamSchema schema = host.schema(r);
  std::printf("%s %s %s\n  %s\n  file: %s\n", pluginKindName(r.kind), r.name.c_str(),
              r.version.c_str(), r.description.c_str(), r.file.c_str());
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
