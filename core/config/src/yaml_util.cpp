#include <climits>
#include <cmath>
#include <sstream>

#include "opspace/config/input_file.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/math/error.hpp"
#include "yaml_guard.hpp"

namespace opspace {

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

namespace {

YamlNode parse(const std::string& text, const std::string& file) {
  if (text.find('\0') != std::string::npos)
    throw ConfigError(file + ": expected a YAML text file, got binary data (NUL byte)");
  if (text.size() > kMaxInputBytes)
    throw ConfigError(file + ": expected an input of at most 16 MiB, got " +
                      std::to_string(text.size()) + " bytes");
  const YAML::Node root = yaml_guard::parse(text, file);  // bounded, checked as it is built
  if (!root || root.IsNull()) throw ConfigError(file + ": empty document, expected a YAML map");
  if (!root.IsMap()) {
    YamlNode n(root, file, "");
    n.fail("a YAML map at the top level", n.describe());
  }
  return YamlNode(root, file, "");
}

}  // namespace

YamlNode YamlNode::loadFile(const std::string& path) {
  return parse(readInputFile(path), inputName(path));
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

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key];
}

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

std::size_t YamlNode::size() const {
  return node_.IsSequence() || node_.IsMap() ? node_.size() : 0;
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      YamlNode(kv.first, file_, path_)
          .fail("a name as key", YamlNode(kv.first, file_, "").describe());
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

bool YamlNode::isQuoted() const {
  // yaml-cpp tags a quoted or block scalar "!" and a plain one "?".
  return node_.IsScalar() && (node_.Tag() == "!" || node_.Tag() == "tag:yaml.org,2002:str");
}

namespace {
/// "'0.1'" of a quoted scalar: the message says it is a string and how to write the number.
std::string quotedGot(const YamlNode& n) {
  return "a quoted string " + n.describe() + " (write it without quotes)";
}
bool looksInteger(const std::string& s) {
  std::size_t i = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}
}  // namespace

double YamlNode::asDouble() const {
  if (!node_.IsScalar()) fail("a number", describe());
  if (isQuoted()) fail("a number", quotedGot(*this));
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
  if (isQuoted()) fail("an integer", quotedGot(*this));
  try {
    return node_.as<long>();
  } catch (const YAML::Exception&) {
    // Digits that do not fit: say which integers do.
    if (looksInteger(node_.Scalar()))
      fail("an integer in [" + std::to_string(LONG_MIN) + ", " + std::to_string(LONG_MAX) + "]",
           describe());
    fail("an integer", describe());
  }
}

long YamlNode::asIntIn(long lo, long hi) const {
  const std::string range =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!node_.IsScalar()) fail(range, describe());
  if (isQuoted()) fail(range, quotedGot(*this));
  long v = 0;
  try {
    v = node_.as<long>();
  } catch (const YAML::Exception&) {
    fail(range, describe());
  }
  if (v < lo || v > hi) fail(range, describe());
  return v;
}

bool YamlNode::asBool() const {
  if (!node_.IsScalar()) fail("true or false", describe());
  if (isQuoted()) fail("true or false", quotedGot(*this));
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
