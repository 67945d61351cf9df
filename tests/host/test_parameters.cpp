// Parameter schemas and their resolution from YAML: defaults, every type, and the one-line
// errors (file, line, key, plugin, expected and found).
#include <gtest/gtest.h>

#include <stdexcept>

#include "opspace/config/plugin_params.hpp"
#include "opspace/math/error.hpp"
#include "opspace/plugin/parameters.hpp"

namespace opspace {
namespace {

ParamSchema testSchema() {
  ParamSchema s;
  s.addDouble("gain", 1.0, "1/s", 0.0, 10.0, "Gain");
  s.addChoice("mode", "a", {"a", "b"}, "Mode");
  s.addVector("offset", {0.0, 0.0, 0.0}, 3, "N m", -5.0, 5.0, "Offset");
  s.addVector("free", {}, 0, "", -1e9, 1e9, "Any length");
  s.addInt("count", 2, 0, 100, "Count");
  s.addBool("verbose", false, "Flag");
  return s;
}

// Resolves the map under key "params" of `yaml`; returns the ConfigError message, or "".
std::string errorOf(const std::string& yaml) {
  const YamlNode root = YamlNode::loadString(yaml, "cfg.yaml");
  const YamlNode n = root.at("params");
  try {
    resolveParams(testSchema(), &n, "test_good");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

Params resolve(const std::string& yaml) {
  const YamlNode root = YamlNode::loadString(yaml, "cfg.yaml");
  const YamlNode n = root.at("params");
  return resolveParams(testSchema(), &n, "test_good");
}

#define EXPECT_HAS(text, fragment) EXPECT_NE((text).find(fragment), std::string::npos) << (text)

TEST(Params, NullNodeAndEmptyValueGiveDefaults) {
  for (const Params& p : {resolveParams(testSchema(), nullptr, "x"), resolve("params:\n"),
                          defaultParams(testSchema())}) {
    EXPECT_EQ(p.getDouble("gain"), 1.0);
    EXPECT_EQ(p.getString("mode"), "a");
    EXPECT_EQ(p.getVector("offset"), (std::vector<double>{0, 0, 0}));
    EXPECT_TRUE(p.getVector("free").empty());
    EXPECT_EQ(p.getInt("count"), 2);
    EXPECT_FALSE(p.getBool("verbose"));
    EXPECT_EQ(p.values().size(), 6u);
  }
}

TEST(Params, ValuesFromTheMapOthersDefault) {
  const Params p = resolve("params: {gain: 2.5, mode: b, offset: [1, -2, 3], free: [7], count: 5}");
  EXPECT_EQ(p.getDouble("gain"), 2.5);
  EXPECT_EQ(p.getString("mode"), "b");
  EXPECT_EQ(p.getVector("offset"), (std::vector<double>{1, -2, 3}));
  EXPECT_EQ(p.getVector("free"), (std::vector<double>{7}));
  EXPECT_EQ(p.getInt("count"), 5);
  EXPECT_FALSE(p.getBool("verbose"));
  // Schema order, not file order.
  EXPECT_EQ(p.values().front().first, "gain");
  EXPECT_EQ(p.values().back().first, "verbose");
}

TEST(Params, UnknownParameterNamesPluginAndChoices) {
  const std::string e = errorOf("params:\n  gain: 1\n  gian: 2\n");
  EXPECT_HAS(e,
             "cfg.yaml:3: key 'params.gian': unknown parameter of plugin 'test_good', "
             "expected one of: gain, mode, offset, free, count, verbose");
}

TEST(Params, OutOfRangeNamesRangeUnitAndValue) {
  EXPECT_HAS(errorOf("params:\n  gain: 12\n"),
             "cfg.yaml:2: key 'params.gain': expected a number in [0, 10] (1/s), got '12'");
  EXPECT_HAS(errorOf("params: {offset: [0, 6, 0]}"),
             "key 'params.offset[1]': expected a number in [-5, 5] (N m), got '6'");
  EXPECT_HAS(errorOf("params: {count: 101}"), "expected an integer in [0, 100], got '101'");
}

TEST(Params, WrongTypeNamesParameterAndPlugin) {
  EXPECT_HAS(errorOf("params:\n  gain: fast\n"),
             "cfg.yaml:2: key 'params.gain': expected a number for parameter 'gain' of plugin "
             "'test_good', got 'fast'");
  EXPECT_HAS(errorOf("params: {gain: [1]}"), "expected a number for parameter 'gain'");
  EXPECT_HAS(errorOf("params: {gain: .nan}"), "expected a finite number for parameter 'gain'");
  EXPECT_HAS(errorOf("params: {count: 1.5}"),
             "expected an integer for parameter 'count' of plugin 'test_good', got '1.5'");
  EXPECT_HAS(errorOf("params: {verbose: maybe}"), "expected true or false for parameter 'verbose'");
  EXPECT_HAS(errorOf("params: {mode: c}"),
             "expected one of a, b for parameter 'mode' of plugin 'test_good', got 'c'");
  EXPECT_HAS(errorOf("params: {offset: [1, 2]}"),
             "expected a sequence of 3 numbers for parameter 'offset' of plugin 'test_good', got "
             "a sequence of 2");
  EXPECT_HAS(errorOf("params: {offset: [1, x, 2]}"), "key 'params.offset[1]': expected a number");
  EXPECT_HAS(errorOf("params: {free: 3}"), "expected a sequence of numbers for parameter 'free'");
  EXPECT_HAS(errorOf("params: [1, 2]"), "expected a map of parameters of plugin 'test_good'");
}

TEST(Params, GettersRejectUnknownNamesAndWrongTypes) {
  const Params p = defaultParams(testSchema());
  EXPECT_THROW(p.getDouble("nope"), std::logic_error);
  EXPECT_THROW(p.getInt("gain"), std::logic_error);
  EXPECT_THROW(p.getVec6("offset"), std::logic_error);
}

TEST(Params, SchemaRejectsBadDeclarations) {
  ParamSchema s;
  s.addDouble("x", 0.0, "", 0.0, 1.0, "");
  EXPECT_THROW(s.addDouble("x", 0.0, "", 0.0, 1.0, ""), std::logic_error);
  EXPECT_THROW(s.addDouble("y", 2.0, "", 0.0, 1.0, ""), std::logic_error);
  EXPECT_THROW(s.addChoice("z", "c", {"a", "b"}, ""), std::logic_error);
  EXPECT_THROW(s.addVector("v", {1.0}, 2, "", 0.0, 1.0, ""), std::logic_error);
  EXPECT_EQ(s.specs().size(), 1u);
}

TEST(Params, TextIsDeterministic) {
  EXPECT_EQ(paramValueText(ParamValue{0.1}), "0.1");
  EXPECT_EQ(paramValueText(ParamValue{1e-12}), "1e-12");
  EXPECT_EQ(paramValueText(ParamValue{3L}), "3");
  EXPECT_EQ(paramValueText(ParamValue{true}), "true");
  EXPECT_EQ(paramValueText(ParamValue{std::string("a")}), "a");
  EXPECT_EQ(paramValueText(ParamValue{std::vector<double>{1, 2.5}}), "[1, 2.5]");
  EXPECT_STREQ(paramTypeName(ParamType::kVector), "vector");
}

}  // namespace
}  // namespace opspace
