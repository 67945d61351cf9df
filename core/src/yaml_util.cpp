#include <cmath>
#include <fstream>
#include <sstream>

#include "opspace/error.hpp"
#include "opspace/yaml_node.hpp"

namespace opspace {

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

static YamlNode parse(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw ConfigError(file + ": empty document, expected a YAML map");
  if (!root.IsMap()) {
    YamlNode n(root, file, "");
    throw ConfigError(file + ":" + std::to_string(n.line()) +
                      ": expected a YAML map at the top level, got " + n.describe());
  }
  return YamlNode(root, file, "");
}

YamlNode YamlNode::loadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read file");
  const std::string s = text.str();
  if (s.find('\0') != std::string::npos)
    throw ConfigError(path + ": expected a YAML text file, got binary data (NUL byte)");
  return parse(s, path);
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

void YamlNode::failMessage(const std::string& message) const {
  std::string where = file_;
  if (line() > 0) where += ":" + std::to_string(line());
  if (!path_.empty()) where += ": key '" + path_ + "'";
  throw ConfigError(where + ": " + message);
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
    std::string where = file_ + ":" + std::to_string(line());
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
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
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

}  // namespace opspace
