// The node tree of the checked parse (core/config yaml_guard.cpp, yaml_tree.cpp: the checks and
// the tree from one pass over the parser's events) against yaml-cpp's own YAML::Load of the same
// text: the same nodes, scalars, tags, styles and marks (line and column), aliases included.
#include <gtest/gtest.h>

#include <string>

#include <yaml-cpp/yaml.h>

#include "opspace/config/yaml_node.hpp"

namespace opspace {
namespace {

void expectSame(const YAML::Node& a, const YAML::Node& b, const std::string& where) {
  ASSERT_EQ(a.Type(), b.Type()) << where;
  EXPECT_EQ(a.Tag(), b.Tag()) << where;
  EXPECT_EQ(a.Style(), b.Style()) << where;
  EXPECT_EQ(a.Mark().line, b.Mark().line) << where;
  EXPECT_EQ(a.Mark().column, b.Mark().column) << where;
  EXPECT_EQ(a.Mark().pos, b.Mark().pos) << where;
  if (a.IsScalar()) {
    EXPECT_EQ(a.Scalar(), b.Scalar()) << where;
  }
  if (!a.IsMap() && !a.IsSequence()) return;
  ASSERT_EQ(a.size(), b.size()) << where;
  auto ia = a.begin();
  auto ib = b.begin();
  for (std::size_t i = 0; ia != a.end(); ++ia, ++ib, ++i) {
    const std::string at = where + "/" + std::to_string(i);
    if (a.IsMap()) {
      expectSame(ia->first, ib->first, at + ":key");
      expectSame(ia->second, ib->second, at);
    } else {
      expectSame(*ia, *ib, at);
    }
  }
}

TEST(YamlTree, IsTheTreeYamlCppBuildsItself) {
  const char* const texts[] = {
      "a: 1\nb: [1, 2.5, -3e-2]\nc: {d: x, e: 'q', f: \"w\"}\n",
      "base: &b {x: 1, y: [1, 2]}\nuse: *b\nlist: [*b, *b]\nn: ~\nm:\nt: !!str 5\n",
      "seq:\n  - &one 1\n  - *one\n  - {k: *one}\nblock: |\n  two\n  lines\nfold: >\n  f\n",
      "# comment\nk: v  # trailing\n? complex\n: value\nempty: {}\nnone: []\n",
  };
  for (const char* t : texts) {
    const YAML::Node ours = YamlNode::loadString(t, "t.yaml").raw();
    const YAML::Node theirs = YAML::Load(t);
    expectSame(ours, theirs, "");
    EXPECT_EQ(YAML::Dump(ours), YAML::Dump(theirs)) << t;
  }
}

TEST(YamlTree, AnAliasIsTheNodeItNames) {
  const YAML::Node n = YamlNode::loadString("a: &x [1, 2]\nb: *x\n", "t.yaml").raw();
  EXPECT_TRUE(n["a"].is(n["b"]));
  EXPECT_EQ(n["b"][1].as<int>(), 2);
  EXPECT_EQ(YamlNode::loadString("a: &x [1, 2]\nb: *x\n", "t.yaml").at("b").line(), 1);
}

}  // namespace
}  // namespace opspace
