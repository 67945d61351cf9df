#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "opspace/error.hpp"
#include "opspace/yaml_node.hpp"

namespace opspace {

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

namespace {

// Nodes of a document once its aliases are expanded: above this, a file is refused (an alias
// "bomb" of a few lines can stand for billions of nodes; a real config has a few hundred).
constexpr std::size_t kMaxExpandedNodes = 1000000;

std::string lineText(const YAML::Mark& m) {
  return m.line >= 0 ? ":" + std::to_string(m.line + 1) : std::string();
}

/// A first pass over the parser's events, before the node tree is built: refuses an alias to a
/// node that contains it (a cycle, which would make every later walk of the tree recurse
/// forever) and documents that expand to too many nodes through aliases.
class AliasGuard final : public YAML::EventHandler {
 public:
  explicit AliasGuard(std::string file) : file_(std::move(file)) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { leaf(m, a); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                const std::string&) override {
    leaf(m, a);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override {
    for (const Frame& f : open_)
      if (f.anchor == a && a != YAML::NullAnchor)
        throw ConfigError(file_ + lineText(m) +
                          ": expected an alias to a node defined before it, got an alias (*) "
                          "inside the node it refers to (a cycle)");
    add(m, a < sizes_.size() ? sizes_[a] : 1);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                       YAML::EmitterStyle::value) override {
    start(m, a);
  }
  void OnSequenceEnd() override { end(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                  YAML::EmitterStyle::value) override {
    start(m, a);
  }
  void OnMapEnd() override { end(); }

 private:
  struct Frame {
    YAML::anchor_t anchor;
    std::size_t count;  ///< Nodes inside this collection, aliases expanded.
  };
  void add(const YAML::Mark& m, std::size_t n) {
    total_ += n;
    if (total_ > kMaxExpandedNodes)
      throw ConfigError(file_ + lineText(m) + ": expected at most " +
                        std::to_string(kMaxExpandedNodes) +
                        " nodes with aliases expanded, got more (an alias bomb?)");
    if (!open_.empty()) open_.back().count += n;
  }
  void setSize(YAML::anchor_t a, std::size_t n) {
    if (a == YAML::NullAnchor) return;
    if (sizes_.size() <= a) sizes_.resize(a + 1, 1);
    sizes_[a] = n;
  }
  void leaf(const YAML::Mark& m, YAML::anchor_t a) {
    setSize(a, 1);
    add(m, 1);
  }
  void start(const YAML::Mark& m, YAML::anchor_t a) {
    add(m, 1);
    open_.push_back({a, 0});  // the 1 above is the collection itself, counted in its parent
  }
  void end() {
    if (open_.empty()) return;
    const Frame f = open_.back();
    open_.pop_back();
    setSize(f.anchor, f.count + 1);
    if (!open_.empty()) open_.back().count += f.count;  // its contents (total_ has them)
  }

  std::string file_;
  std::vector<Frame> open_;
  std::vector<std::size_t> sizes_;
  std::size_t total_ = 0;
};

YamlNode parse(const std::string& text, const std::string& file) {
  if (text.find('\0') != std::string::npos)
    throw ConfigError(file + ": expected a YAML text file, got binary data (NUL byte)");
  YAML::Node root;
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      AliasGuard guard(file);
      parser.HandleNextDocument(guard);
    }
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + lineText(e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw ConfigError(file + ": empty document, expected a YAML map");
  if (!root.IsMap()) {
    YamlNode n(root, file, "");
    n.fail("a YAML map at the top level", n.describe());
  }
  return YamlNode(root, file, "");
}

}  // namespace

YamlNode YamlNode::loadFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path + ": cannot open file: expected a YAML file, got a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read file");
  return parse(text.str(), path);
}

YamlNode YamlNode::loadString(const std::string& text, const std::string& file) {
  return parse(text, file);
}

int YamlNode::line() const {
  const YAML::Mark m = node_.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

std::string YamlNode::describe() const {
  if (!node_ || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a sequence of " + std::to_string(node_.size());
  std::string s = node_.Scalar();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return "'" + s + "'";
}

std::string YamlNode::location() const {
  std::string where = file_;
  if (line() > 0) where += ":" + std::to_string(line());
  if (!path_.empty()) where += ": key '" + path_ + "'";
  return where;
}

void YamlNode::failMessage(const std::string& message) const {
  throw ConfigError(location() + ": " + message);
}

void YamlNode::fail(const std::string& expected, const std::string& got) const {
  failMessage("expected " + expected + ", got " + got);
}

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

static std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

YamlNode YamlNode::at(const std::string& key) const {
  if (!node_.IsMap()) fail("a map with key '" + key + "'", describe());
  YAML::Node child = node_[key];
  if (!child) {
    std::string where = file_;
    if (line() > 0) where += ":" + std::to_string(line());
    throw ConfigError(where + ": missing key '" + join(path_, key) + "'");
  }
  return YamlNode(child, file_, join(path_, key));
}

YamlNode YamlNode::at(std::size_t i) const {
  if (!node_.IsSequence() || i >= node_.size())
    fail("a sequence with element " + std::to_string(i), describe());
  return YamlNode(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::size_t YamlNode::size() const { return node_.IsSequence() || node_.IsMap() ? node_.size() : 0; }

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      YamlNode(kv.first, file_, path_).fail("a name as key", YamlNode(kv.first, file_, "").describe());
    out.push_back(kv.first.Scalar());
  }
  return out;
}

void YamlNode::requireOnlyKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("a map", describe());
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    bool ok = false;
    for (const auto& a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      YamlNode k(kv.first, file_, join(path_, key));
      k.failMessage("unknown key, expected one of: " + list);
    }
  }
}

void YamlNode::requireOnlyKeys(std::initializer_list<const char*> allowed) const {
  requireOnlyKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

double YamlNode::asDouble() const {
  if (!node_.IsScalar()) fail("a number", describe());
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("a number", describe());
  }
  if (!std::isfinite(v)) fail("a finite number", describe());
  return v;
}

double YamlNode::asDoubleIn(double lo, double hi) const {
  const double v = asDouble();
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "a number in [" << lo << ", " << hi << "]";
    fail(os.str(), describe());
  }
  return v;
}

long YamlNode::asInt() const {
  if (!node_.IsScalar()) fail("an integer", describe());
  try {
    return node_.as<long>();
  } catch (const YAML::Exception&) {
    fail("an integer", describe());
  }
}

bool YamlNode::asBool() const {
  if (!node_.IsScalar()) fail("true or false", describe());
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("true or false", describe());
  }
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("a string", describe());
  return node_.Scalar();
}

std::vector<double> YamlNode::asDoubles() const {
  if (!node_.IsSequence()) fail("a sequence of numbers", describe());
  std::vector<double> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).asDouble());
  return out;
}

std::vector<double> YamlNode::asDoubles(std::size_t n) const {
  if (!node_.IsSequence() || node_.size() != n)
    fail("a sequence of " + std::to_string(n) + " numbers", describe());
  return asDoubles();
}

Vec3 YamlNode::asVec3() const {
  const auto v = asDoubles(3);
  return Vec3(v[0], v[1], v[2]);
}

Vec6 YamlNode::asVec6() const {
  const auto v = asDoubles(6);
  Vec6 out;
  for (int i = 0; i < 6; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

Vec3 YamlNode::asVec3In(double lo, double hi) const {
  Vec3 v = asVec3();
  for (int i = 0; i < 3; ++i) v[i] = at(static_cast<std::size_t>(i)).asDoubleIn(lo, hi);
  return v;
}

Vec6 YamlNode::asVec6In(double lo, double hi) const {
  Vec6 v = asVec6();
  for (int i = 0; i < 6; ++i) v[i] = at(static_cast<std::size_t>(i)).asDoubleIn(lo, hi);
  return v;
}

}  // namespace opspace
