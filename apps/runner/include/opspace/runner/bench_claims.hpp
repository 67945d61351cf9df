// The `claims:` block of a bench file: per paper claim, what scripts/report.py judges and how
// (kind, scenario and its nonsingular twin, metrics with floors, factor, controllers; or, kind
// bound, scenarios and metrics with their maxima). Read and
// checked here, written to bench.json as given; the criteria themselves are in scripts/report.py
// and docs/benchmark-claims.md.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "opspace/config/yaml_node.hpp"

namespace opspace {

class JsonWriter;

struct BenchClaim {
  std::string id;                      ///< Short name (letters, digits, '_', '-').
  std::string label;                   ///< What the claim says, with its place in the paper.
  std::string kind;                    ///< "twin", "exceeds_twin", "goal" or "bound".
  std::string scenario;                ///< Not for kind bound.
  std::string twin;                    ///< Not for kind bound.
  std::vector<std::string> scenarios;  ///< Kind bound only.
  /// Summary column and its floor (kind bound: its maximum).
  std::vector<std::pair<std::string, double>> metrics;
  double factor = 1.5;
  std::vector<std::string> controllers;
};

/// Reads `claims` (a sequence) of a bench file. Throws ConfigError naming the line and key at
/// fault. A scenario or controller the bench does not run is allowed (a bench may run part of
/// the claims of `claims_from:`): the report names what each claim is missing.
std::vector<BenchClaim> parseClaims(const YamlNode& claims);

/// The claims as a JSON array (the bench.json key "claims").
void writeClaimsJson(JsonWriter& w, const std::vector<BenchClaim>& claims);

}  // namespace opspace
