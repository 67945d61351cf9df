#include "opspace/runner/bench_claims.hpp"

#include <algorithm>
#include <cctype>

#include "opspace/json_writer.hpp"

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

BenchClaim parseClaim(const YamlNode& n) {
  n.requireOnlyKeys(
      {"id", "label", "kind", "scenario", "twin", "metrics", "factor", "controllers"});
  BenchClaim c;
  c.id = n.at("id").asString();
  if (!isName(c.id))
    n.at("id").fail("an id of letters, digits, '_' and '-'", n.at("id").describe());
  c.label = n.at("label").asString();
  const YamlNode kind = n.at("kind");
  c.kind = kind.asString();
  if (c.kind != "twin" && c.kind != "exceeds_twin" && c.kind != "goal")
    kind.fail("twin, exceeds_twin or goal", kind.describe());
  c.scenario = nameOf(n.at("scenario"), "scenario name");
  c.twin = nameOf(n.at("twin"), "scenario name");
  if (c.twin == c.scenario) n.at("twin").failMessage("the twin must be another scenario");
  const YamlNode metrics = n.at("metrics");
  if (!metrics.isSequence() || metrics.size() == 0)
    metrics.fail("a non-empty sequence of {name, floor}", metrics.describe());
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    const YamlNode m = metrics.at(i);
    m.requireOnlyKeys({"name", "floor"});
    const std::string name = m.at("name").asString();
    if (!isName(name)) m.at("name").fail("a summary column name", m.at("name").describe());
    c.metrics.emplace_back(name, m.at("floor").asDoubleIn(0.0, 1e6));
  }
  if (n.has("factor")) c.factor = n.at("factor").asDoubleIn(1.0, 1e3);
  const YamlNode ctrls = n.at("controllers");
  if (!ctrls.isSequence() || ctrls.size() == 0)
    ctrls.fail("a non-empty sequence of controller labels", ctrls.describe());
  for (std::size_t i = 0; i < ctrls.size(); ++i)
    c.controllers.push_back(nameOf(ctrls.at(i), "controller label"));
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
    w.beginObject();
    w.key("id").value(c.id);
    w.key("label").value(c.label);
    w.key("kind").value(c.kind);
    w.key("scenario").value(c.scenario);
    w.key("twin").value(c.twin);
    w.key("metrics").beginArray();
    for (const auto& [name, floor] : c.metrics) {
      w.beginObject();
      w.key("name").value(name);
      w.key("floor").value(floor);
      w.endObject();
    }
    w.endArray();
    w.key("factor").value(c.factor);
    w.key("controllers").beginArray();
    for (const std::string& l : c.controllers) w.value(l);
    w.endArray();
    w.endObject();
  }
  w.endArray();
}

}  // namespace opspace
