#include "opspace/runner/bench_claims.hpp"

#include <algorithm>
#include <cctype>

#include "opspace/config/json_writer.hpp"

namespace opspace {

namespace {

bool isName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}

std::string nameOf(const YamlNode& n, const char* what) {
  const std::string s = n.asString();
  if (!isName(s))
    n.fail(std::string("a ") + what + " (letters, digits, '_' and '-')", n.describe());
  return s;
}

/// The metrics of a claim: {name, floor} (twin, exceeds_twin, goal) or {name, max} (bound).
void parseMetrics(const YamlNode& metrics, bool bound, BenchClaim& c) {
  const char* limit = bound ? "max" : "floor";
  if (!metrics.isSequence() || metrics.size() == 0)
    metrics.fail(std::string("a non-empty sequence of {name, ") + limit + "}", metrics.describe());
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const YamlNode m = metrics.at(i);
    m.requireOnlyKeys({"name", limit});
    const std::string name = m.at("name").asString();
    if (!isName(name)) m.at("name").fail("a summary column name", m.at("name").describe());
    c.metrics.emplace_back(name, m.at(limit).asDoubleIn(0.0, 1e6));
  }
}

/// A non-empty sequence of names (scenarios or controller labels).
std::vector<std::string> parseNames(const YamlNode& seq, const char* what) {
  if (!seq.isSequence() || seq.size() == 0)
    seq.fail(std::string("a non-empty sequence of ") + what + "s", seq.describe());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < seq.size(); ++i) out.push_back(nameOf(seq.at(i), what));
  return out;
}

BenchClaim parseClaim(const YamlNode& n) {
  BenchClaim c;
  const YamlNode kind = n.at("kind");
  c.kind = kind.asString();
  if (c.kind != "twin" && c.kind != "exceeds_twin" && c.kind != "goal" && c.kind != "bound")
    kind.fail("twin, exceeds_twin, goal or bound", kind.describe());
  const bool bound = c.kind == "bound";
  if (bound)
    n.requireOnlyKeys({"id", "label", "kind", "scenarios", "metrics", "controllers"});
  else
    n.requireOnlyKeys(
        {"id", "label", "kind", "scenario", "twin", "metrics", "factor", "controllers"});
  c.id = n.at("id").asString();
  if (!isName(c.id))
    n.at("id").fail("an id of letters, digits, '_' and '-'", n.at("id").describe());
  c.label = n.at("label").asString();
  if (bound) {
    c.scenarios = parseNames(n.at("scenarios"), "scenario name");
  } else {
    c.scenario = nameOf(n.at("scenario"), "scenario name");
    c.twin = nameOf(n.at("twin"), "scenario name");
    if (c.twin == c.scenario) n.at("twin").failMessage("the twin must be another scenario");
    if (n.has("factor")) c.factor = n.at("factor").asDoubleIn(1.0, 1e3);
  }
  parseMetrics(n.at("metrics"), bound, c);
  c.controllers = parseNames(n.at("controllers"), "controller label");
  return c;
}

}  // namespace

std::vector<BenchClaim> parseClaims(const YamlNode& claims) {
  if (!claims.isSequence() || claims.size() == 0)
    claims.fail("a non-empty sequence of claims", claims.describe());
  std::vector<BenchClaim> out;
  for (std::size_t i = 0; i < claims.size(); ++i) {
    BenchClaim c = parseClaim(claims.at(i));
    for (const BenchClaim& other : out)
      if (other.id == c.id) claims.at(i).at("id").failMessage("duplicate claim id '" + c.id + "'");
    out.push_back(std::move(c));
  }
  return out;
}

void writeClaimsJson(JsonWriter& w, const std::vector<BenchClaim>& claims) {
  w.beginArray();
  for (const BenchClaim& c : claims) {
    const bool bound = c.kind == "bound";
    w.beginObject();
    w.key("id").value(c.id);
    w.key("label").value(c.label);
    w.key("kind").value(c.kind);
    if (bound) {
      w.key("scenarios").beginArray();
      for (const std::string& s : c.scenarios) w.value(s);
      w.endArray();
    } else {
      w.key("scenario").value(c.scenario);
      w.key("twin").value(c.twin);
    }
    w.key("metrics").beginArray();
    for (const auto& [name, limit] : c.metrics) {
      w.beginObject();
      w.key("name").value(name);
      w.key(bound ? "max" : "floor").value(limit);
      w.endObject();
    }
    w.endArray();
    if (!bound) w.key("factor").value(c.factor);
    w.key("controllers").beginArray();
    for (const std::string& l : c.controllers) w.value(l);
    w.endArray();
    w.endObject();
  }
  w.endArray();
}

}  // namespace opspace
